#!/usr/bin/env bash
# The main job: installs what is missing, builds, and runs the default experiment. For now that is
# the reasoning of the navigation robot of Table 7.2 (Zhang 2012): its solution space and its
# potential solutions, also written as out/table7_2.{txt,json,dot}.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
mkdir -p out
./build/bin/iq_reason config/experiments/table7_2.yaml --dot out/table7_2.dot | tee out/table7_2.txt
./build/bin/iq_reason config/experiments/table7_2.yaml --json > out/table7_2.json
echo "wrote out/table7_2.txt, out/table7_2.json and out/table7_2.dot"
