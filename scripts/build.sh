#!/usr/bin/env bash
# Installs what is missing, then configures and builds everything into build/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install_deps.sh
export PATH=/usr/bin:$PATH   # Debian's python3 for ROS tools, not a pyenv one
# ccache keys on paths relative to the checkout, so fresh clones reuse earlier compilations.
export CCACHE_BASEDIR="$PWD"
export CCACHE_NOHASHDIR=1
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
      -DIQ_BUILD_ALLOCATION=ON -DIQ_BUILD_SIMULATION=ON -DPYTHON_EXECUTABLE=/usr/bin/python3
ninja -C build -j"$(nproc)"
