#!/usr/bin/env bash
# Runs a scenario with every robot on its own host: one network namespace per robot and one for
# the "sim host" (roscore, sim_ode, lcm-logger, the auctioneer if any, and iq_run itself), joined by
# veth pairs on a bridge that floods multicast. LCM crosses the hosts as udpm with ttl=1; each
# host's ROS nodes have ROS_IP set to the host's address and ROS_MASTER_URI to the sim host's.
# iq_run does the run and writes the same DIR/report.json (and run.lcm, pictures) as on one host;
# each robot's agent is started through `ip netns exec HOST env ROS_IP=ADDR` (iq_run --robot-prefix).
#
#   scripts/netns_hosts.sh SCENARIO.yaml [--partition ROBOT:AT_S:FOR_S] --out DIR
#                          [--lcm-port P] [--ros-port P] [--timeout S] [--build DIR]
#
# --partition takes ROBOT's link down at simulated time AT_S for FOR_S simulated seconds
# (iq_run --at runs `ip link set eth0 down` inside ROBOT's host, then up). Needs root (ip netns).
# Every address is inside the namespaces (10.231.79.0/24 on a bridge without an address of
# its own). Everything is removed on exit, also on failure or a signal; the run is bounded
# (iq_run's own limits, and `timeout` around it).
set -euo pipefail
cd "$(dirname "$0")/.."
root_dir=$PWD

usage() { awk 'NR > 1 && /^#/ {sub(/^# ?/, ""); print; next} NR > 1 {exit}' "$0"; }
scenario="" out="" partition="" lcm_port=7920 ros_port=11420 timeout_s="" build=build
while [ $# -gt 0 ]; do
  case $1 in
    -h|--help) usage; exit 0;;
    --out) out=$2; shift 2;;
    --partition) partition=$2; shift 2;;
    --lcm-port) lcm_port=$2; shift 2;;
    --ros-port) ros_port=$2; shift 2;;
    --timeout) timeout_s=$2; shift 2;;
    --build) build=$2; shift 2;;
    -*) echo "netns_hosts: unknown option $1" >&2; usage >&2; exit 2;;
    *) [ -z "$scenario" ] || { echo "netns_hosts: one scenario only" >&2; exit 2; }; scenario=$1; shift;;
  esac
done
[ -n "$scenario" ] && [ -n "$out" ] || { usage >&2; exit 2; }
[ -f "$scenario" ] || { echo "netns_hosts: $scenario: no such file" >&2; exit 2; }
[ "$(id -u)" = 0 ] || { echo "netns_hosts: needs root (ip netns)" >&2; exit 2; }
bin=$(cd "$build/bin" && pwd)
[ -x "$bin/iq_run" ] || { echo "netns_hosts: no $build/bin/iq_run (build first)" >&2; exit 2; }
export PATH=/usr/bin:/bin:/usr/sbin:/sbin

# The robots of the scenario, in order (iq_run checks the rest of the file).
mapfile -t robots < <(/usr/bin/python3 - "$scenario" <<'PY'
import sys, yaml
s = yaml.safe_load(open(sys.argv[1]))
for r in (s or {}).get("robots") or []:
    print(r["id"])
PY
)
[ ${#robots[@]} -gt 0 ] || { echo "netns_hosts: $scenario: no robots" >&2; exit 2; }
[ ${#robots[@]} -le 200 ] || { echo "netns_hosts: at most 200 robots" >&2; exit 2; }
if [ -n "$partition" ]; then
  IFS=: read -r p_robot p_at p_for <<<"$partition"
  printf '%s\n' "${robots[@]}" | grep -qx "$p_robot" || { echo "netns_hosts: --partition: no robot '$p_robot' in $scenario" >&2; exit 2; }
  awk -v a="$p_at" -v f="$p_for" 'BEGIN{exit !(a ~ /^[0-9.]+$/ && f ~ /^[0-9.]+$/ && f > 0)}' ||
    { echo "netns_hosts: --partition ROBOT:AT_S:FOR_S with AT_S >= 0, FOR_S > 0 (got '$partition')" >&2; exit 2; }
fi

# Names: a tag per run (interface names have at most 15 characters).
tag=iq$(( $$ % 100000 ))
bridge=${tag}br
subnet=10.231.79
sim_ns=${tag}sim
sim_ip=$subnet.1
declare -a hosts=() veths=()

cleanup() {
  set +e
  for ns in "$sim_ns" "${hosts[@]}"; do
    [ -e "/var/run/netns/$ns" ] || continue
    pids=$(ip netns pids "$ns" 2>/dev/null)
    [ -z "$pids" ] || kill -9 $pids 2>/dev/null
    ip netns del "$ns" 2>/dev/null
  done
  for v in "${veths[@]}"; do ip link del "$v" 2>/dev/null; done
  ip link del "$bridge" 2>/dev/null
}
trap cleanup EXIT
trap 'exit 130' INT TERM

ip link add "$bridge" type bridge
ip link set "$bridge" type bridge mcast_snooping 0   # flood multicast to every port
ip link set "$bridge" up

add_host() {  # NS ADDR: a namespace with eth0 on the bridge, loopback, and the multicast route
  local ns=$1 addr=$2 vh=${1}h
  ip netns add "$ns"
  ip link add "$vh" type veth peer name "${1}n"
  veths+=("$vh")
  ip link set "${1}n" netns "$ns"
  ip link set "$vh" master "$bridge" up
  ip -n "$ns" link set "${1}n" name eth0
  ip -n "$ns" addr add "$addr/24" dev eth0
  ip -n "$ns" link set eth0 up
  ip -n "$ns" link set lo up
  ip -n "$ns" route add 224.0.0.0/4 dev eth0
}
add_host "$sim_ns" "$sim_ip"
prefix_args=()
declare -A host_of=()
i=0
for r in "${robots[@]}"; do
  i=$((i + 1))
  ns=${tag}h$i
  hosts+=("$ns")
  host_of[$r]=$ns
  add_host "$ns" "$subnet.$((10 + i))"
  prefix_args+=(--robot-prefix "$r=ip netns exec $ns env ROS_IP=$subnet.$((10 + i))")
done

at_args=()
if [ -n "$partition" ]; then
  ns=${host_of[$p_robot]}
  up_at=$(awk -v a="$p_at" -v f="$p_for" 'BEGIN{print a + f}')
  at_args+=(--at "$p_at=ip netns exec $ns ip link set eth0 down"
            --at "$up_at=ip netns exec $ns ip link set eth0 up && ip netns exec $ns ip route replace 224.0.0.0/4 dev eth0")
fi
run_args=(--out "$out" --lcm-url "udpm://239.255.76.67:$lcm_port?ttl=1" --ros-ip "$sim_ip" --ros-port "$ros_port")
[ -z "$timeout_s" ] || run_args+=(--timeout "$timeout_s")
# The wall-clock bound: iq_run stops itself at 4 x its timeout + 60 s; this is the backstop.
scenario_timeout=$(/usr/bin/python3 -c 'import sys,yaml; print(int(float(yaml.safe_load(open(sys.argv[1])).get("timeout_s", 120))))' "$scenario")
t=${timeout_s:-$scenario_timeout}
bound=$(( 4 * ${t%.*} + 180 ))
mkdir -p "$out"
echo "netns_hosts: ${#robots[@]} robot hosts + sim host $sim_ip on bridge $bridge; LCM udpm ttl=1 port $lcm_port;" \
     "master http://$sim_ip:$ros_port${partition:+; partition $partition}" >&2
set +e
ip netns exec "$sim_ns" timeout --kill-after=15 "$bound" \
  "$bin/iq_run" "$scenario" "${run_args[@]}" "${prefix_args[@]}" "${at_args[@]}"
rc=$?
set -e
# Where each robot ran, for the record.
{
  echo "{"
  echo "  \"sim_host\": {\"netns\": \"$sim_ns\", \"address\": \"$sim_ip\"},"
  echo "  \"lcm_url\": \"udpm://239.255.76.67:$lcm_port?ttl=1\","
  echo "  \"partition\": \"$partition\","
  echo "  \"robots\": {"
  i=0
  for r in "${robots[@]}"; do
    i=$((i + 1))
    sep=,; [ $i = ${#robots[@]} ] && sep=
    echo "    \"$r\": {\"netns\": \"${host_of[$r]}\", \"address\": \"$subnet.$((10 + i))\"}$sep"
  done
  echo "  }"
  echo "}"
} >"$out/hosts.json"
exit $rc
