#!/usr/bin/env bash
# The ASan + UBSan build (clang-14) of the libFuzzer targets (test/fuzz) and of the deterministic
# unit tests, into build-fuzz/. scripts/test.sh runs it after the main suite.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install_deps.sh
export PATH=/usr/bin:$PATH
export CCACHE_BASEDIR="$PWD"
export CCACHE_NOHASHDIR=1
cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
      -DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14 -DIQ_FUZZ=ON \
      -DIQ_BUILD_ALLOCATION=ON -DIQ_BUILD_SIMULATION=ON -DPYTHON_EXECUTABLE=/usr/bin/python3
ninja -C build-fuzz -j"$(nproc)" iq_fuzz_all iq_sanitized_unit_tests
