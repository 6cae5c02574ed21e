#!/usr/bin/env bash
# Campaign wall time against Slurm array tasks on the private local cluster
# (docs/PERFORMANCE.md, "Campaigns under Slurm"), in one run: the campaign on
# this machine with --jobs 1 and 2, then through scripts/slurm/submit.sh as 1,
# 2 and 4 one-CPU tasks on a 2-CPU cluster (submit to merged, --poll 1), in
# ROUNDS interleaved rounds; prints a markdown table of the medians and their
# ratios to the 1-task run, and checks that every merged results.csv equals
# the --jobs 1 run (scripts/compare_results.py).
# Usage: scripts/slurm/bench_tasks.sh [BUILD_DIR] [OUT_DIR] [CAMPAIGN.yaml] [ROUNDS]
#   defaults: build, a new temporary folder, config/campaigns/thesis_follow.yaml, 3
set -euo pipefail
cd "$(dirname "$0")/../.."
build="${1:-build}"
out="${2:-$(mktemp -d /tmp/rmpcatch-slurm-bench.XXXXXX)}"
campaign="${3:-config/campaigns/thesis_follow.yaml}"
rounds="${4:-3}"
exe="$(cd "$build" && pwd)/rmpcatch"
[ -x "$exe" ] || { echo "bench_tasks: $exe not built (scripts/setup.sh $build)" >&2; exit 2; }
[ -f "$campaign" ] || { echo "bench_tasks: $campaign: no such campaign file" >&2; exit 2; }
case "$rounds" in ''|*[!0-9]*|0) echo "bench_tasks: ROUNDS must be 1 ... 100, got '$rounds'" >&2; exit 2;; esac
[ ! -e "$out/times" ] || { echo "bench_tasks: $out already holds a measurement; give a new OUT_DIR" >&2; exit 2; }
mkdir -p "$out"
out="$(cd "$out" && pwd)"

scripts/slurm/install.sh
cluster="$out/cluster"
trap 'scripts/slurm/local_cluster.sh stop "$cluster"' EXIT
scripts/slurm/local_cluster.sh start "$cluster" 2
export SLURM_CONF="$cluster/slurm.conf"

now() { date +%s.%N; }
: > "$out/times"
echo "load average before: $(cut -d' ' -f1-3 /proc/loadavg)" | tee "$out/load"
for r in $(seq 1 "$rounds"); do
  for j in 1 2; do
    d="$out/r$r-jobs$j"; t=$(now)
    "$exe" campaign "$campaign" --jobs "$j" --out "$d" -q --no-plots --no-html
    echo "jobs$j $(echo "$(now) - $t" | bc)" >> "$out/times"
  done
  for k in 1 2 4; do
    d="$out/r$r-tasks$k"; t=$(now)
    scripts/slurm/submit.sh --tasks "$k" --cpus-per-task 1 --time 30 --poll 1 --retries 0 \
      --rmpcatch "$exe" --no-plots --no-html --out "$d" "$campaign" > "$d.log" 2>&1 \
      || { cat "$d.log" >&2; echo "bench_tasks: submit.sh failed" >&2; exit 1; }
    echo "tasks$k $(echo "$(now) - $t" | bc)" >> "$out/times"
    /usr/bin/python3 scripts/compare_results.py "$out/r1-jobs1" "$d/merged" > /dev/null \
      || { echo "bench_tasks: $d/merged differs from the --jobs 1 run" >&2; exit 1; }
  done
  echo "round $r of $rounds done"
done
echo "load average after: $(cut -d' ' -f1-3 /proc/loadavg)" | tee -a "$out/load"

/usr/bin/python3 - "$out/times" "$campaign" "$rounds" <<'PY'
import statistics, sys, csv, os
times = {}
for line in open(sys.argv[1]):
    k, v = line.split()
    times.setdefault(k, []).append(float(v))
med = {k: statistics.median(v) for k, v in times.items()}
base = med["tasks1"]
print(f"\n{sys.argv[2]}, medians of {sys.argv[3]} interleaved rounds (each: wall s, slowest..fastest):\n")
print("| run | CPUs used | wall (median) | rounds | speed-up vs 1 task | per CPU |")
print("|---|---|---|---|---|---|")
rows = [("this machine, `--jobs 1`", "jobs1", 1), ("this machine, `--jobs 2`", "jobs2", 2),
        ("Slurm, 1 task", "tasks1", 1), ("Slurm, 2 tasks", "tasks2", 2), ("Slurm, 4 tasks (2 at a time)", "tasks4", 2)]
for name, k, cpus in rows:
    s = base / med[k]
    each = ", ".join(f"{x:.1f}" for x in sorted(times[k], reverse=True))
    print(f"| {name} | {cpus} | {med[k]:.1f} s | {each} | {s:.2f}x | {s / cpus:.2f} |")
print(f"\nSlurm overhead, 1 task against --jobs 1 on this machine: {med['tasks1'] / med['jobs1']:.2f}x the wall time")
PY
echo "every merged results.csv equals the --jobs 1 run (scripts/compare_results.py); folders in $out"
