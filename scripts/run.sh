#!/usr/bin/env bash
# The main job: installs what is missing, builds, and runs the default scenario end to end, like
# Fig. 7.1 / Table 7.4 of Zhang 2012 (three followers without localisation, six GPS leaders in
# three clusters; roscore, sim_ode, one robot_agent per robot and lcm-logger, started and stopped
# by iq_run), writing out/fig7_1/{run.lcm, report.json, trajectories.png, timeline.png}. Then the
# reasoning of the navigation robot of Table 7.2: its solution space and its potential solutions,
# also written as out/table7_2.{txt,json,dot}.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
export PATH=/usr/bin:$PATH   # Debian's python3 for the ROS tools
export ROS_PACKAGE_PATH="$PWD${ROS_PACKAGE_PATH:+:$ROS_PACKAGE_PATH}"
mkdir -p out
scenario_rc=0
./build/bin/iq_run config/scenarios/fig7_1.yaml --out out/fig7_1 || scenario_rc=$?
echo "wrote out/fig7_1/report.json, out/fig7_1/trajectories.png and out/fig7_1/timeline.png (iq_run exit $scenario_rc)"
./build/bin/iq_reason config/experiments/table7_2.yaml --dot out/table7_2.dot | tee out/table7_2.txt
./build/bin/iq_reason config/experiments/table7_2.yaml --json > out/table7_2.json
echo "wrote out/table7_2.txt, out/table7_2.json and out/table7_2.dot"
exit "$scenario_rc"
