#!/usr/bin/env bash
# ctest deploy.install_downstream: installs the build tree into a fresh prefix
# (cmake --install), configures and builds test/deploy/downstream against it with
# find_package(iq_coalition), runs it on the installed default config and compares its answers
# with the installed tools' (iq_reason, iq_alloc) and the tag file.
#   install_downstream.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build=$1
src=$2
tmp=$(mktemp -d /tmp/iq_deploy_ds.XXXXXX)
trap 'rm -rf "$tmp"' EXIT
prefix=$tmp/prefix

cmake --install "$build" --prefix "$prefix" >"$tmp/install.log"
for f in lib/cmake/iq_coalition/iq_coalitionConfig.cmake lib/cmake/iq_coalition/iq_coalitionConfigVersion.cmake \
         include/iq/core/config.hpp include/iq/yaml/error.hpp bin/robot_agent bin/iq_reason \
         share/iq_coalition/config/experiments/table7_2.yaml share/iq_coalition/package.xml \
         share/iq_coalition/launch/robot.launch share/iq_coalition/launch/sim.launch; do
  [ -e "$prefix/$f" ] || { echo "FAIL: not installed: $f" >&2; exit 1; }
done
# The distributed layer (LCM) is not part of the exported headers.
[ ! -e "$prefix/include/iq/agent" ] || { echo "FAIL: include/iq/agent installed" >&2; exit 1; }
# iq::core's link interface: Eigen public, the YAML reader and yaml-cpp link-only.
core_targets=$prefix/lib/cmake/iq_coalition/iq_coalition-core-targets.cmake
grep -qF 'INTERFACE_LINK_LIBRARIES "Eigen3::Eigen;\$<LINK_ONLY:iq::yaml>;\$<LINK_ONLY:yaml-cpp::yaml-cpp>' "$core_targets" ||
  { echo "FAIL: iq::core's link interface is not Eigen + link-only yaml:" >&2; grep INTERFACE_LINK "$core_targets" >&2; exit 1; }

cmake -S "$src/test/deploy/downstream" -B "$tmp/ds" -G Ninja -DCMAKE_PREFIX_PATH="$prefix" >"$tmp/configure.log" ||
  { cat "$tmp/configure.log" >&2; exit 1; }
cmake --build "$tmp/ds" >"$tmp/build.log" || { cat "$tmp/build.log" >&2; exit 1; }

cfg=$prefix/share/iq_coalition/config
exp=$cfg/experiments/table7_2.yaml
inst=$cfg/alloc/motivating_example.json
tags=$cfg/tags/default.yaml
out=$("$tmp/ds/iq_downstream" "$exp" "$inst" "$tags")
echo "$out"
got_pot=$(awk '/^potential_solutions/{print $2}' <<<"$out")
got_n=$(awk '/^rc_assignments/{print $2}' <<<"$out")
got_u=$(awk '/^rc_utility/{print $2}' <<<"$out")
got_tags=$(awk '/^tags/{print $2}' <<<"$out")
want_pot=$("$prefix/bin/iq_reason" "$exp" --json | /usr/bin/python3 -c 'import json,sys; print(json.load(sys.stdin)["num_potential_solutions"])')
rc_line=$("$prefix/bin/iq_alloc" --method rc --instance "$inst" | head -n 1)
want_u=$(sed -n 's/.*total utility \([0-9.]*\),.*/\1/p' <<<"$rc_line")
want_n=$(sed -n 's/.*, \([0-9]*\) assignments.*/\1/p' <<<"$rc_line")
want_tags=$(/usr/bin/python3 -c 'import sys,yaml; print(len(yaml.safe_load(open(sys.argv[1]))["tags"]))' "$tags")
fail=0
[ "$got_pot" = "$want_pot" ] || { echo "FAIL: potential solutions $got_pot, iq_reason says $want_pot" >&2; fail=1; }
[ "$got_n" = "$want_n" ] || { echo "FAIL: rc assignments $got_n, iq_alloc says $want_n" >&2; fail=1; }
[ "$got_u" = "$want_u" ] || { echo "FAIL: rc utility $got_u, iq_alloc says $want_u" >&2; fail=1; }
[ "$got_tags" = "$want_tags" ] || { echo "FAIL: tags $got_tags, the file has $want_tags" >&2; fail=1; }
# A bad file: the reader's error, caught as iq::ConfigError through the installed headers.
set +e
err=$("$tmp/ds/iq_downstream" "$tmp/none.yaml" "$inst" "$tags" 2>&1)
rc=$?
set -e
[ "$rc" = 2 ] && grep -q "none.yaml" <<<"$err" || { echo "FAIL: a missing experiment gave rc=$rc: $err" >&2; fail=1; }
[ $fail = 0 ] && echo "install_downstream: ok"
exit $fail
