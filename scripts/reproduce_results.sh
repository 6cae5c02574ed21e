#!/usr/bin/env bash
# Re-runs every thesis campaign and regenerates docs/RESULTS.md and docs/results/
# (plots) from their outputs. Usage: scripts/reproduce_results.sh [OUT_DIR] [JOBS]
# An interrupted run continues where it stopped (--resume).
set -euo pipefail
cd "$(dirname "$0")/.."
OUT="${1:-renders/results}"
JOBS="${2:-2}"
[ -x build/rmpcatch ] || scripts/setup.sh build

for c in thesis_follow thesis_follow_rd ours_follow thesis_catch ours_catch thesis_safety thesis_recover mountain_compare; do
  echo "== $c"
  build/rmpcatch campaign "config/campaigns/$c.yaml" --jobs "$JOBS" --out "$OUT/$c" --resume -q
done
echo "== thesis_catch with the rendered detector"
build/rmpcatch campaign config/campaigns/thesis_catch.yaml --jobs "$JOBS" --set detector.kind=rendered \
  --out "$OUT/thesis_catch_rendered" --resume -q

dirs=()
for c in thesis_follow thesis_follow_rd ours_follow thesis_catch thesis_catch_rendered ours_catch thesis_safety thesis_recover mountain_compare; do
  dirs+=("$OUT/$c")
done
build/rmpcatch report "${dirs[@]}" --out docs/RESULTS.md --notes docs/RESULTS_discussion.md

# The plots next to RESULTS.md, one folder per campaign.
rm -rf docs/results
for c in thesis_follow thesis_follow_rd ours_follow thesis_catch thesis_catch_rendered ours_catch thesis_safety thesis_recover mountain_compare; do
  if [ -d "$OUT/$c/plots" ]; then
    mkdir -p "docs/results/$c"
    cp "$OUT/$c"/plots/*.png "docs/results/$c/"
    cp "$OUT/$c/summary.md" "docs/results/$c/summary.md"
  fi
done
echo "wrote docs/RESULTS.md and docs/results/"
