#!/usr/bin/env bash
# Simulator density (issue 18, docs/benchmarks.md "Simulator density"): sim_ode with every robot's
# camera and laser on, and a C++ subscriber (sim_topic_sink) on every image and scan topic, as real
# processes under their own roscore. Prints sim_ode's real-time factor and what the subscriber
# received; exits non-zero when a process fails or the subscriber did not get every topic.
#
#   scripts/sim_density.sh [--world W] [--sim-seconds S] [--rate-factor F] [--port P]
#                          [--build DIR] [--out DIR] [--no-sink]
#
# --rate-factor 0 (the default) runs the simulator as fast as it can: its real-time factor is
# the capacity. --rate-factor 1 paces it at real time: it must keep 1.0 and every topic its rate.
set -euo pipefail
cd "$(dirname "$0")/.."
WORLD=config/worlds/twenty_robots.yaml
SIM_SECONDS=20
RATE=0
PORT=11571
BUILD=build
OUT=""
SINK=1
usage() { sed -n '2,11p' "$0" | sed 's/^# \{0,1\}//'; }
while [ $# -gt 0 ]; do
  case "$1" in
    --world) WORLD=$2; shift 2 ;;
    --sim-seconds) SIM_SECONDS=$2; shift 2 ;;
    --rate-factor) RATE=$2; shift 2 ;;
    --port) PORT=$2; shift 2 ;;
    --build) BUILD=$2; shift 2 ;;
    --out) OUT=$2; shift 2 ;;
    --no-sink) SINK=0; shift ;;
    -h|--help) usage; exit 0 ;;
    *) echo "sim_density.sh: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done
for t in sim_ode sim_topic_sink; do
  [ -x "$BUILD/bin/$t" ] || { echo "sim_density.sh: $BUILD/bin/$t not built" >&2; exit 2; }
done
[ -f "$WORLD" ] || { echo "sim_density.sh: no world file $WORLD" >&2; exit 2; }
ROBOTS=$("$BUILD/bin/sim_ode" --world "$WORLD" --check | sed -n 's/.*(\([0-9]*\) robots).*/\1/p')
[ -n "$ROBOTS" ] || { echo "sim_density.sh: $WORLD did not load" >&2; exit 2; }
[ -n "$OUT" ] || OUT=$(mktemp -d /tmp/sim_density.XXXXXX)
mkdir -p "$OUT"
export PATH=/usr/bin:$PATH   # Debian's python3 for roscore
export ROS_MASTER_URI=http://127.0.0.1:$PORT ROS_HOME="$OUT/ros_home"
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill -INT "$p" 2>/dev/null || true; done
  sleep 0.5
  for p in "${pids[@]}"; do kill -KILL "$p" 2>/dev/null || true; done
}
trap cleanup EXIT
roscore -p "$PORT" > "$OUT/roscore.log" 2>&1 &
pids+=($!)
for _ in $(seq 1 100); do
  if python3 -c "import xmlrpc.client,sys; xmlrpc.client.ServerProxy('$ROS_MASTER_URI').getPid('/x')" 2>/dev/null; then break; fi
  sleep 0.1
done
if [ "$SINK" = 1 ]; then
  "$BUILD/bin/sim_topic_sink" --expect "$ROBOTS" --json "$OUT/sink.json" > "$OUT/sink.log" 2>&1 &
  sink=$!
  pids+=($sink)
fi
echo "sim_density: $WORLD ($ROBOTS robots), $SIM_SECONDS simulated s, rate factor $RATE, subscriber $([ "$SINK" = 1 ] && echo on || echo off)"
# The subscriber finds the topics within 0.25 s of sim_ode advertising them (frames before that
# go to nobody); its rates come from the messages' stamps, its totals from what it got.
"$BUILD/bin/sim_ode" --world "$WORLD" --rate-factor "$RATE" --duration "$SIM_SECONDS" --no-lcm \
    > "$OUT/sim_ode.log" 2>&1
grep "real-time factor" "$OUT/sim_ode.log"
if [ "$SINK" = 1 ]; then
  sleep 0.5
  kill -INT "$sink" 2>/dev/null || true
  rc=0
  wait "$sink" || rc=$?
  cat "$OUT/sink.log"
  [ $rc -eq 0 ] || { echo "sim_density.sh: the subscriber failed (exit $rc, $OUT/sink.log)" >&2; exit 1; }
  python3 - "$OUT/sink.json" "$ROBOTS" <<'PY'
import json, sys
s, n = json.load(open(sys.argv[1])), int(sys.argv[2])
bad = [t for t in ("image", "scan") if s[t]["topics"] < n or s[t]["messages"] == 0]
if bad:
    sys.exit("sim_density.sh: the subscriber did not get every %s topic (%s)" % (" and ".join(bad), sys.argv[1]))
PY
fi
echo "sim_density: logs and sink.json in $OUT"
