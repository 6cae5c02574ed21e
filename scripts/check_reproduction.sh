#!/usr/bin/env bash
# Re-flies every campaign of docs/results/ and checks that each gives the same
# results.csv rows as the committed folder (wall-clock columns aside; a folder
# with the five old mode columns is compared through each row's pilot's own
# mode columns; see scripts/compare_results.py). The gate for any change under the thesis profile.
# Usage: scripts/check_reproduction.sh [OUT_DIR] [JOBS] [CAMPAIGN...]
#   OUT_DIR  where the campaigns are flown (default: a new temporary folder)
#   JOBS     parallel flights (default 2)
#   CAMPAIGN names under docs/results/ (default: all of them; `engagement`, 760 flights from the
#            pad, alone took 3-14 min of wall at JOBS 2, quiet or shared machine)
set -euo pipefail
cd "$(dirname "$0")/.."
OUT="${1:-$(mktemp -d /tmp/rmpcatch-repro.XXXXXX)}"
JOBS="${2:-2}"
shift 2 2>/dev/null || shift $# || true
[ -x build/rmpcatch ] || scripts/setup.sh build
if [ $# -gt 0 ]; then names=("$@"); else names=(); for d in docs/results/*/; do names+=("$(basename "$d")"); done; fi

status=0
for c in "${names[@]}"; do
  ref="docs/results/$c"
  file="config/campaigns/$c.yaml"
  sets=()
  if [ "$c" = thesis_catch_rendered ]; then file=config/campaigns/thesis_catch.yaml; sets=(--set detector.kind=rendered); fi
  if [ "$c" = learned_bc_only ]; then  # the learned campaign with the imitation-only policy
    file=config/campaigns/learned.yaml; sets=(--set pilot.learned.weights=data/policies/catch_linear_2ms.bc_only.json)
  fi
  if [ "$c" = interceptor_field ]; then
    file=config/campaigns/interceptor.yaml; sets=(--set outcome.catch_rule=net --set vehicle.aerodynamics=on)
  fi
  start=$(date +%s.%N)
  build/rmpcatch campaign "$file" "${sets[@]}" --jobs "$JOBS" --out "$OUT/$c" --resume -q --no-plots --replay-failures 0
  end=$(date +%s.%N)
  printf '== %s (%.1f s wall)\n' "$c" "$(echo "$end - $start" | bc)"
  /usr/bin/python3 scripts/compare_results.py "$ref" "$OUT/$c" || status=1
done
[ $status -eq 0 ] && echo "all campaigns reproduce their committed rows" || echo "REPRODUCTION FAILED"
exit $status
