#!/bin/bash
# The message-loss experiment of docs/results/reliability.md: each scenario at each injected loss
# (on receive, in every robot and the auctioneer), RUNS runs with seeds 1..RUNS, then
# iq_loss_summary's table (stdout), loss.csv and loss.png in OUT.
#
#   bash scripts/loss_experiment.sh [OUT] [RUNS] [SCENARIO ...]
#
# Defaults: OUT=out/loss, RUNS=3, scenarios fig7_1 fig7_1_auction fig7_3_column_10; losses
# LOSSES="0 0.1 0.2 0.3" (environment); IQ_LOCK=FILE runs each iq_run under flock FILE. Each run is an iq_run of its own (real processes, LCM).
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/loss}
runs=${2:-3}
shift $(( $# > 2 ? 2 : $# ))
scenarios=("$@")
[ ${#scenarios[@]} -gt 0 ] || scenarios=(fig7_1 fig7_1_auction fig7_3_column_10)
losses=${LOSSES:-0 0.1 0.2 0.3}
bin=${IQ_BIN:-build/bin}
export PATH=/usr/bin:$PATH ROS_PACKAGE_PATH=${ROS_PACKAGE_PATH:-$PWD}
dirs=()
total=$(( ${#scenarios[@]} * $(echo $losses | wc -w) * runs )); n=0
# Loss-major, then seed, then scenario: stopped early, what is there covers every scenario.
for loss in $losses; do
  for seed in $(seq 1 "$runs"); do
    for s in "${scenarios[@]}"; do
      n=$((n + 1))
      d=$out/$s/loss$loss/run$seed
      rm -rf "$d"; mkdir -p "$d"
      rc=0
      ${IQ_LOCK:+flock $IQ_LOCK} $bin/iq_run config/scenarios/$s.yaml --out "$d" --net-loss "$loss" --net-seed "$seed" \
        ${IQ_LCM_PORT:+--lcm-port $IQ_LCM_PORT} > "$d.log" 2>&1 || rc=$?
      echo "[$n/$total] $s loss $loss seed $seed: rc $rc, $(tail -1 "$d.log")" >&2
      dirs+=("$d")
    done
  done
done
$bin/iq_loss_summary --out "$out" "${dirs[@]}"
