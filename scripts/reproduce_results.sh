#!/usr/bin/env bash
# Re-runs every thesis campaign and regenerates docs/RESULTS.md and docs/results/
# (plots) from their outputs. Usage: scripts/reproduce_results.sh [OUT_DIR] [JOBS]
# An interrupted run continues where it stopped (--resume).
set -euo pipefail
cd "$(dirname "$0")/.."
OUT="${1:-renders/results}"  # relative paths keep the report readable
JOBS="${2:-2}"
[ -x build/rmpcatch ] || scripts/setup.sh build

for c in thesis_follow thesis_follow_rd ours_follow thesis_catch ours_catch thesis_safety thesis_recover mountain_compare interceptor robustness decoys decoys_rendered exposure evasive_bounded evasive recorded_ambush sharp_corners; do
  echo "== $c"
  build/rmpcatch campaign "config/campaigns/$c.yaml" --jobs "$JOBS" --out "$OUT/$c" --resume -q
done
echo "== thesis_catch with the rendered detector"
build/rmpcatch campaign config/campaigns/thesis_catch.yaml --jobs "$JOBS" --set detector.kind=rendered \
  --out "$OUT/thesis_catch_rendered" --resume -q
echo "== interceptor in the field world (net rule, drag), the same seeds"
build/rmpcatch campaign config/campaigns/interceptor.yaml --jobs "$JOBS" --set outcome.catch_rule=net \
  --set vehicle.aerodynamics=on --out "$OUT/interceptor_field" --resume -q
echo "== recorded real flights"
build/rmpcatch campaign config/campaigns/recorded.yaml --jobs "$JOBS" --out "$OUT/recorded" --resume -q

# Keep what the report needs (definition, per-flight rows, summary, plots) in
# docs/results/<campaign>/ — not series.csv, which stays in OUT — and write the
# report from there so that its links and folders are inside the repository.
CAMPAIGNS=(thesis_follow thesis_follow_rd ours_follow thesis_catch thesis_catch_rendered ours_catch
           thesis_safety thesis_recover mountain_compare interceptor interceptor_field robustness decoys decoys_rendered
           exposure evasive_bounded evasive recorded recorded_ambush sharp_corners)
dirs=()
for c in "${CAMPAIGNS[@]}"; do
  rm -rf "docs/results/$c"  # only the campaign folders: docs/results/python_speed.md stays
  mkdir -p "docs/results/$c"
  cp "$OUT/$c/campaign.json" "$OUT/$c/results.csv" "$OUT/$c/summary.md" "docs/results/$c/"
  if [ -d "$OUT/$c/plots" ]; then cp -r "$OUT/$c/plots" "docs/results/$c/"; fi
  dirs+=("docs/results/$c")
done
build/rmpcatch report "${dirs[@]}" --out docs/RESULTS.md --notes docs/RESULTS_discussion.md
echo "wrote docs/RESULTS.md and docs/results/"
