#!/usr/bin/env bash
# The whole test suite: installs what is missing, builds, and runs every test with CTest.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
export PATH=/usr/bin:$PATH
export ROS_PACKAGE_PATH="$PWD${ROS_PACKAGE_PATH:+:$ROS_PACKAGE_PATH}"
cd build
ctest --output-on-failure -j"$(nproc)" --timeout 600
