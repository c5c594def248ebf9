#!/usr/bin/env bash
# Builds the Debian packages (cpack -G DEB in the build directory), unpacks them into a clean root
# (dpkg -x, no chroot) and runs the installed programs from there with no library path set
# (the libraries of the stack are static; the system's come from the packages' Depends):
# robot_agent --help, one iq_reason experiment from the installed config, and roslaunch's view of
# the installed launch files. Checks that every package has its Depends and that each one is a
# package this machine has. ctest deploy.package_check runs it.
#   scripts/package_check.sh [BUILD_DIR]     (default: build)
set -euo pipefail
case ${1:-} in -h|--help) awk 'NR > 1 && /^#/ {sub(/^# ?/, ""); print; next} NR > 1 {exit}' "$0"; exit 0;; esac
cd "$(dirname "$0")/.."
src=$PWD
build=$(cd "${1:-build}" && pwd)
export PATH=/usr/bin:/bin:$PATH
tmp=$(mktemp -d /tmp/iq_pkgcheck.XXXXXX)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "package_check: FAIL: $*" >&2; exit 1; }

command -v dpkg-shlibdeps >/dev/null || fail "dpkg-shlibdeps missing (dpkg-dev; scripts/install_deps.sh)"
# A copy of the packages directory per run, so that two runs never share cpack's output.
pkgdir=$tmp/packages
(cd "$build" && cpack -G DEB -B "$pkgdir" >"$tmp/cpack.log" 2>&1) || { cat "$tmp/cpack.log" >&2; fail "cpack"; }
version=$(sed -n 's/^CMAKE_PROJECT_VERSION:STATIC=//p' "$build/CMakeCache.txt")
root=$tmp/root
# The installed packages and what they provide (a Depends may name a virtual package).
dpkg-query -W -f='${db:Status-Abbrev} ${Package} ${Provides}\n' | awk '$1 == "ii" {print $2; for (i = 3; i <= NF; i++) {gsub(/[,]/, "", $i); if ($i !~ /^[(=<>]/ && $i !~ /[)]$/) print $i}}' |
  sort -u >"$tmp/have.txt"
mkdir -p "$root"
for p in config robot auctioneer sim dev; do
  deb=$(ls "$pkgdir"/iq-coalition-${p}_"${version}"_*.deb 2>/dev/null | head -n 1)
  [ -n "$deb" ] || fail "no iq-coalition-$p package in $pkgdir (see $tmp/cpack.log)"
  echo "== $(basename "$deb") ($(du -k "$deb" | cut -f1) KiB)"
  deps=$(dpkg-deb -f "$deb" Depends)
  echo "   Depends: $deps"
  [ "$p" = config ] || [ -n "$deps" ] || fail "$p has no Depends"
  # Every dependency names a package: of this set, or one installed here (built from it).
  IFS=',' read -ra items <<<"$deps"
  for it in "${items[@]}"; do
    name=$(sed -E 's/^ *//; s/[ (|].*//' <<<"$it")
    [ -n "$name" ] || continue
    case $name in iq-coalition-*) [ -e "$(ls "$pkgdir"/"$name"_*.deb 2>/dev/null | head -n 1)" ] || fail "$p depends on unbuilt $name"; continue;; esac
    grep -qx "$name" "$tmp/have.txt" ||
      fail "$p depends on $name, which no installed package here is or provides"
  done
  dpkg -x "$deb" "$root"
done
# The robot package holds the agent and its launch file; the sim package the simulator and tools.
for p in robot sim auctioneer; do dpkg-deb -c "$pkgdir"/iq-coalition-${p}_*.deb >"$tmp/$p.contents"; done
for f in usr/bin/robot_agent usr/lib/iq_coalition/robot_agent usr/share/iq_coalition/launch/robot.launch; do
  grep -q "\./$f\b" "$tmp/robot.contents" || fail "iq-coalition-robot lacks $f"
done
for f in usr/bin/sim_ode usr/bin/iq_run usr/bin/iq_reason usr/share/iq_coalition/launch/sim.launch; do
  grep -q "\./$f\b" "$tmp/sim.contents" || fail "iq-coalition-sim lacks $f"
done
grep -q "\./usr/bin/auctioneer\b" "$tmp/auctioneer.contents" || fail "iq-coalition-auctioneer lacks auctioneer"

# Run from the unpacked root, with nothing of the build on any path.
unset LD_LIBRARY_PATH
cd "$tmp"
"$root/usr/bin/robot_agent" --help >"$tmp/help.txt" || fail "robot_agent --help exited $?"
grep -q -- "--config" "$tmp/help.txt" || fail "robot_agent --help does not list --config"
ldd "$root/usr/bin/robot_agent" | grep -q "not found" && fail "robot_agent: a library is not found: $(ldd "$root/usr/bin/robot_agent" | grep 'not found')"
for b in auctioneer sim_ode iq_run iq_reason; do "$root/usr/bin/$b" --help >/dev/null || fail "$b --help"; done
exp=$root/usr/share/iq_coalition/config/experiments/table7_2.yaml
"$root/usr/bin/iq_reason" "$exp" >"$tmp/reason.txt" || fail "iq_reason $exp exited $?"
"$root/usr/bin/iq_reason" "$exp" --json >"$tmp/reason.json" || fail "iq_reason --json"
# The same answer as the build tree's iq_reason on the source config.
"$build/bin/iq_reason" "$src/config/experiments/table7_2.yaml" --json >"$tmp/reason_build.json"
/usr/bin/python3 - "$tmp/reason.json" "$tmp/reason_build.json" <<'PY' || fail "installed iq_reason differs from the build's"
import json, sys
a, b = (json.load(open(p)) for p in sys.argv[1:3])
keys = ["num_potential_solutions", "num_distinct", "potential_solutions"]
bad = [k for k in keys if a.get(k) != b.get(k)]
print("   iq_reason table7_2 (installed): %d potential solutions, %d distinct" % (a["num_potential_solutions"], a["num_distinct"]))
sys.exit(1 if bad or a["num_potential_solutions"] <= 0 else 0)
PY
# A scenario validates from the installed files alone (iq_run runs robot_agent/sim_ode --check).
"$root/usr/bin/iq_run" --check "$root/usr/share/iq_coalition/config/scenarios/fig7_1.yaml" >"$tmp/check.txt" 2>&1 ||
  { cat "$tmp/check.txt" >&2; fail "iq_run --check fig7_1 from the installed files"; }

# roslaunch resolves the installed launch files: the package from share/, the nodes from lib/.
# Installed in /usr, Debian's catkin always searches /usr/lib/iq_coalition; for the unpacked root,
# a prefix on CMAKE_PREFIX_PATH is searched when it holds catkin's marker file.
touch "$root/usr/.catkin"
export ROS_PACKAGE_PATH=$root/usr/share CMAKE_PREFIX_PATH=$root/usr ROS_HOME=$tmp/ros_home
nodes=$(roslaunch --nodes "$root/usr/share/iq_coalition/launch/robot.launch" robot:=r1 2>&1) || fail "roslaunch --nodes robot.launch: $nodes"
[ "$nodes" = "/r1/robot_agent" ] || fail "robot.launch nodes: $nodes"
cmd=$(roslaunch --args /r1/robot_agent "$root/usr/share/iq_coalition/launch/robot.launch" robot:=r1 \
        task_args:="--task-id t1 --ms-class goto-global --goal 1 2" 2>&1) || fail "roslaunch --args robot.launch: $cmd"
grep -q "ROS_NAMESPACE=\"/r1\" $root/usr/lib/iq_coalition/robot_agent --config $root/usr/share/iq_coalition/config/robots/follower.yaml --id r1 " <<<"$cmd" ||
  fail "robot.launch command line: $cmd"
grep -q -- "--ms-class goto-global --goal 1 2" <<<"$cmd" || fail "robot.launch task args: $cmd"
cmd=$(roslaunch --args /sim_ode "$root/usr/share/iq_coalition/launch/sim.launch" 2>&1) || fail "roslaunch --args sim.launch: $cmd"
grep -q " $root/usr/lib/iq_coalition/sim_ode --world $root/usr/share/iq_coalition/config/worlds/navigation_clusters.yaml" <<<"$cmd" ||
  fail "sim.launch command line: $cmd"
# The command roslaunch would run is a working node: sim_ode checks its world through it.
"$root/usr/lib/iq_coalition/sim_ode" --world "$root/usr/share/iq_coalition/config/worlds/navigation_clusters.yaml" --check >/dev/null ||
  fail "sim_ode --check through the lib/iq_coalition link"
echo "package_check: ok (5 packages; robot_agent --help, iq_reason table7_2, iq_run --check fig7_1, roslaunch robot/sim from $root)"
