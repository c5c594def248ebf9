#!/usr/bin/env bash
# Table 7.17 (Zhang 2012, Sec. 7.5.2): ten random configurations of 4 followers and 8 leaders.
#  1. robot_agent/tools/table7_17_configs.py writes the (seeded) worlds and scenarios;
#  2. iq_feasible: feasible coalitions from capabilities alone (the same for every configuration);
#  3. per configuration: perception_probe renders each robot's first camera frame and runs the
#     fiducial EPS (who sees whom at the start), iq_feasible --sightings counts every coalition
#     executable with those sightings, and iq_run runs the scenario with real processes (9 s);
#  4. iq_table7_17_summary writes docs/results/execution/table7_17{.csv,_table.md,.png}.
# Usage: scripts/table7_17.sh [BUILD_DIR] [OUT_DIR]   (defaults: build, /tmp/t717)
# With SIGHTINGS=docs/results/execution/table7_17_sightings.json step 3 reuses those first-frame
# sightings instead of rendering them again with perception_probe (the long part).
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD=${1:-build}
OUT=${2:-/tmp/t717}
for t in iq_run iq_feasible iq_table7_17_summary perception_probe; do
  [ -x "$BUILD/bin/$t" ] || { echo "table7_17.sh: $BUILD/bin/$t not built" >&2; exit 2; }
done
mkdir -p "$OUT"
python3 robot_agent/tools/table7_17_configs.py
"$BUILD/bin/iq_feasible" config/scenarios/table7_17_1.yaml --out "$OUT/feasible.json"
runs=(); sights=()
for n in $(seq 1 10); do
  world=config/worlds/table7_17_$n.yaml
  if [ -n "${SIGHTINGS:-}" ]; then
    python3 -c 'import json,sys; print(json.dumps(json.load(open(sys.argv[1]))[sys.argv[2]]))' \
        "$SIGHTINGS" "$n" > "$OUT/sightings_$n.json"
  else
    for k in $(seq 1 12); do
      "$BUILD/bin/perception_probe" --world "$world" --robot r$k --json > "$OUT/probe_${n}_r$k.json"
    done
    python3 - "$OUT" "$n" > "$OUT/sightings_$n.json" <<'PY'
import json, sys
out, n = sys.argv[1], sys.argv[2]
s = {}
for k in range(1, 13):
    j = json.load(open("%s/probe_%s_r%d.json" % (out, n, k)))
    s["r%d" % k] = sorted({d["entity"] for d in j["fiducials"]})
print(json.dumps(s))
PY
  fi
  "$BUILD/bin/iq_feasible" config/scenarios/table7_17_$n.yaml --sightings "$OUT/sightings_$n.json" \
      --out "$OUT/sighted_$n.json"
  # iq_run exits 1 when not every task is done (expected: 9 s runs); anything else is an error.
  rc=0
  PATH=/usr/bin:$PATH ROS_PACKAGE_PATH=$PWD "$BUILD/bin/iq_run" config/scenarios/table7_17_$n.yaml \
      --out "$OUT/$n" > "$OUT/$n.log" 2>&1 || rc=$?
  [ $rc -le 1 ] || { echo "table7_17.sh: iq_run failed for configuration $n (see $OUT/$n.log)" >&2; exit 2; }
  runs+=("$OUT/$n"); sights+=("$OUT/sighted_$n.json")
done
"$BUILD/bin/iq_table7_17_summary" "${runs[@]}" --feasible "$OUT/feasible.json" --sighted "${sights[@]}" \
    --out docs/results/execution
