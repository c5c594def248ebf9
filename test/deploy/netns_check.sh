#!/usr/bin/env bash
# ctest deploy.netns_*: scripts/netns_hosts.sh runs SCENARIO with each robot on its own network
# namespace; checks that every task is done, that each robot had its own host (hosts.json) and
# that no namespace, veth or bridge of the run is left afterwards. With a PARTITION
# (ROBOT:AT_S:FOR_S) it also checks that the follower of TASK relaxed while the link was down and
# formed a coalition with ROBOT again after it came back.
#   netns_check.sh SOURCE_DIR BUILD_DIR SCENARIO LCM_PORT ROS_PORT [PARTITION TASK]
# Exits 77 (skipped) where network namespaces cannot be made (not root, no CAP_SYS_ADMIN).
set -euo pipefail
src=$1 build=$2 scenario=$3 lcm_port=$4 ros_port=$5 partition=${6:-} task=${7:-}
export PATH=/usr/bin:/bin:/usr/sbin:/sbin
probe=iqprobe$$
if ! ip netns add "$probe" 2>/dev/null; then echo "netns_check: cannot create network namespaces: skipped"; exit 77; fi
ip netns del "$probe"
out=$(mktemp -d /tmp/iq_netns_check.XXXXXX)
# Kept on failure, for its logs.
trap 'if [ "${ok:-0}" = 1 ]; then rm -rf "$out"; else echo "netns_check: the run is kept in $out" >&2; fi' EXIT
args=()
[ -z "$partition" ] || args=(--partition "$partition")
set +e
bash "$src/scripts/netns_hosts.sh" "$scenario" --out "$out/run" --build "$build" --lcm-port "$lcm_port" \
  --ros-port "$ros_port" "${args[@]}" >"$out/log" 2>&1
rc=$?
set -e
tail -n 15 "$out/log"
[ $rc = 0 ] || { echo "FAIL: netns_hosts.sh exited $rc" >&2; exit 1; }
set +e
/usr/bin/python3 - "$out/run" "$partition" "$task" <<'PY'
import json, os, subprocess, sys
run, partition, task = sys.argv[1], sys.argv[2], sys.argv[3]
report = json.load(open(os.path.join(run, "report.json")))
hosts = json.load(open(os.path.join(run, "hosts.json")))
fail = []
tasks = report["tasks"]
if not tasks or any(t["outcome"] != "done" for t in tasks):
    fail.append("not every task done: %s" % [(t["task_id"], t["outcome"]) for t in tasks])
names = [h["netns"] for h in hosts["robots"].values()] + [hosts["sim_host"]["netns"]]
addrs = [h["address"] for h in hosts["robots"].values()] + [hosts["sim_host"]["address"]]
if len(set(names)) != len(names) or len(set(addrs)) != len(addrs):
    fail.append("robots share a host: %s" % hosts)
if "ttl=1" not in hosts["lcm_url"]:
    fail.append("LCM URL without ttl=1: " + hosts["lcm_url"])
left = subprocess.run(["ip", "netns", "list"], capture_output=True, text=True).stdout.split()
if any(n in left for n in names):
    fail.append("namespaces left behind: %s" % [n for n in names if n in left])
links = subprocess.run(["ip", "-o", "link", "show"], capture_output=True, text=True).stdout
tag = hosts["sim_host"]["netns"][:-3]
if tag + "br" in links or tag + "sim" in links:
    fail.append("links of the run left behind (%s*)" % tag)
if partition:
    robot, at, dur = partition.split(":")
    at, up = float(at), float(at) + float(dur)
    t = next(t for t in tasks if t["task_id"] == task)
    if t["relaxations"] < 1:
        fail.append("%s did not relax while %s's link was down" % (task, robot))
    again = [c["formed_at_s"] for c in t["coalitions"] if robot in c["members"] and c["formed_at_s"] > up]
    if not again:
        fail.append("%s formed no coalition with %s after the link came back at %.1f s: %s"
                    % (task, robot, up, [(c["members"], c["formed_at_s"]) for c in t["coalitions"]]))
    else:
        print("partition %s: %s relaxed; coalition with %s again at %.3f s (link up at %.1f s); done at %.3f s"
              % (partition, task, robot, again[0], up, t["done_s"]))
for f in fail:
    print("FAIL:", f, file=sys.stderr)
print("netns_check: %d tasks done across %d hosts" % (len(tasks), len(names)))
sys.exit(1 if fail else 0)
PY
rc=$?
[ $rc = 0 ] && ok=1
exit $rc
