#!/usr/bin/env bash
# Prints, as a markdown table, the counts (potential / distinct / searched with independence)
# that each reading of the Generality Imposition and Localness constraints gives for the
# experiments of Tables 7.2 and 7.5. Used for docs/solution_counts.md. Needs a build.
set -euo pipefail
cd "$(dirname "$0")/.."
bin=build/bin/iq_reason
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
files=(table7_2 table7_5_goto_relative_ms table7_5_goto_relative_miniis table7_5_push_box_ms table7_5_push_box_miniis)
printf '| generality | GI scope | GI compares | localness |'
for f in "${files[@]}"; do printf ' %s |' "$f"; done
printf '\n|---|---|---|---|'; for f in "${files[@]}"; do printf -- '---|'; done; printf '\n'
for gen in positional instantiated_count; do
  for scope in same_rps any_rps; do
    for target in inputs output; do
      for lr in all_referents instantiated_referents; do
        printf '| %s | %s | %s | %s |' "$gen" "$scope" "$target" "$lr"
        for f in "${files[@]}"; do
          src=config/experiments/$f.yaml
          sed -e '/^reasoning:/d' -e "s#\.\./#$PWD/config/#g" "$src" > "$tmp/e.yaml"
          echo "reasoning: {generality: $gen, gi_scope: $scope, gi_target: $target, localness: $lr}" >> "$tmp/e.yaml"
          if out=$(timeout 120 "$bin" "$tmp/e.yaml" --json --limit 0 2>/dev/null); then
            printf ' %s |' "$(echo "$out" | /usr/bin/python3 -c 'import json,sys; j=json.load(sys.stdin); print("%d / %d / %d" % (j["num_potential_solutions"], j["num_distinct"], j["num_searched_with_independence"]))')"
          else
            printf ' (over 120 s) |'
          fi
        done
        printf '\n'
      done
    done
  done
done
