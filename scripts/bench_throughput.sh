#!/usr/bin/env bash
# Throughput of the 255 analytic thesis flights (thesis_follow + thesis_catch)
# against their physics-only CPU time, in one run (docs/PERFORMANCE.md):
#   1. bare mj_step of the flight physics model and of the minimal reference
#      model (bench_flight's BM_PhysicsVsRenderModelStep), before and after;
#   2. both campaigns, --jobs 2, --no-plots, timed with /usr/bin/time;
#   3. physics-only CPU = Σ physics_steps (results.csv) × bare µs/step.
# Usage: scripts/bench_throughput.sh [BUILD_DIR] [OUT_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
build="${1:-build}"
out="${2:-$(mktemp -d /tmp/rmpcatch-throughput.XXXXXX)}"
exe="$build/rmpcatch"
bench="$build/bench_flight"
for f in "$exe" "$bench"; do
  [ -x "$f" ] || { echo "bench_throughput: $f not built (scripts/setup.sh $build)" >&2; exit 2; }
done
if [ -e "$out/thesis_follow" ] || [ -e "$out/thesis_catch" ]; then
  echo "bench_throughput: $out already holds campaign folders; give a new OUT_DIR" >&2
  exit 2
fi
mkdir -p "$out"

step_bench() {  # → physics_us ref_us (medians of 3)
  "$bench" --benchmark_filter=BM_PhysicsVsRenderModelStep --benchmark_repetitions=3 \
    --benchmark_report_aggregates_only=true --benchmark_format=json 2>/dev/null |
    python3 -c '
import json, sys
b = [x for x in json.load(sys.stdin)["benchmarks"] if x.get("aggregate_name") == "median"][0]
print(b["physics_us"], b["ref_us"])'
}

read -r phys_a ref_a < <(step_bench)
for c in thesis_follow thesis_catch; do
  /usr/bin/time -f "%e %U %S" -o "$out/$c.time" \
    "$exe" campaign "config/campaigns/$c.yaml" --out "$out/$c" --jobs 2 --no-plots > "$out/$c.log" 2>&1
done
read -r phys_b ref_b < <(step_bench)

python3 - "$out" "$phys_a" "$phys_b" "$ref_a" "$ref_b" <<'EOF'
import csv, sys
out, pa, pb, ra, rb = sys.argv[1], *map(float, sys.argv[2:])
phys_us = 0.5 * (pa + pb)
ref_us = 0.5 * (ra + rb)
rows, total = [], {"flights": 0, "steps": 0, "wall": 0.0, "cpu": 0.0}
for c in ("thesis_follow", "thesis_catch"):
    wall, user, sys_ = map(float, open(f"{out}/{c}.time").read().split()[-3:])
    res = list(csv.DictReader(open(f"{out}/{c}/results.csv")))
    steps = sum(int(r["physics_steps"]) for r in res)
    rows.append((c, len(res), steps, wall, user + sys_))
    for k, v in zip(("flights", "steps", "wall", "cpu"), (len(res), steps, wall, user + sys_)):
        total[k] += v
rows.append(("both", total["flights"], total["steps"], total["wall"], total["cpu"]))
print(f"bare mj_step: physics model {phys_us:.3f} us (runs {pa:.3f}, {pb:.3f}), "
      f"reference {ref_us:.3f} us -> physics / reference {phys_us / ref_us:.3f}")
print()
print("| campaign | flights | physics steps | wall (--jobs 2) | CPU (user+sys) | physics-only CPU | CPU / physics-only |")
print("|---|---|---|---|---|---|---|")
for c, n, steps, wall, cpu in rows:
    p = steps * phys_us * 1e-6
    print(f"| {c} | {n} | {steps:,} | {wall:.2f} s | {cpu:.2f} s | {p:.2f} s | {cpu / p:.2f} |")
EOF
echo "(campaign folders and logs in $out)"
