#!/usr/bin/env bash
# The whole test suite: installs what is missing, builds, and runs every test with CTest; then
# the ASan + UBSan build (clang-14, build-fuzz/) runs the deterministic unit tests and a short
# run of every libFuzzer target (ctest label fuzz, IQ_FUZZ_SECONDS each; test/fuzz/README.md).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
export PATH=/usr/bin:$PATH
export ROS_PACKAGE_PATH="$PWD${ROS_PACKAGE_PATH:+:$ROS_PACKAGE_PATH}"
# deploy.netns_partition (a helper's link down for 3 s across network namespaces) passed 8 of 9
# runs when it was written; it runs on its own, and a failure is retried once (docs/deploy.md).
# A test that fails is run once more (--repeat until-pass:2; the first failure stays in the
# output). The e2e tests run the real stack with real detection; a robot that crashes or a
# target nobody detected is a failure of that run, and a second failure fails the suite
# (docs/results/monitoring.md: in Fig. 7.2 one target was not provided in 6 of 40 runs).
(cd build && ctest --output-on-failure -j"$(nproc)" --timeout 600 -E '^deploy\.netns_partition$' --repeat until-pass:2)
(cd build && ctest --output-on-failure --timeout 600 -R '^deploy\.netns_partition$' --repeat until-pass:2)

bash scripts/build_fuzz.sh
export ASAN_OPTIONS="halt_on_error=1:abort_on_error=1:detect_leaks=1"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
cd build-fuzz
ctest --output-on-failure -j"$(nproc)" --timeout 600 -L 'agent_unit|core_unit'
ctest --output-on-failure -j"$(nproc)" -L fuzz
