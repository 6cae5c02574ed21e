#!/usr/bin/env bash
# Campaign wall time against the number of flights (1 to 4 000) and --jobs (1, 2),
# in one run (docs/PERFORMANCE.md, "Campaign scaling against flights and jobs").
# The flights are shards of one campaign (--shard 1/N takes every N-th flight, so
# every subset mixes the campaign's cells alike); each size is flown with --jobs 1
# and --jobs 2 back to back, and the whole set ROUNDS times, so that both see the
# same load. Per size it prints the median wall time, the wall per flight, the
# campaign's cost over its flights' own time (wall / Σ wall_time_s of results.csv
# at --jobs 1: what the campaign adds to flying) and the --jobs 2 speed-up.
# Every --jobs 2 results.csv must equal its --jobs 1 twin (scripts/compare_results.py).
# Usage: scripts/bench_scaling.sh [BUILD_DIR] [OUT_DIR] [CAMPAIGN.yaml] [ROUNDS] [SIZES]
#   defaults: build, a new temporary folder, config/campaigns/interceptor.yaml, 1,
#   "4000 1000 100 10 1" (the flight counts; each must divide the campaign's flights)
set -euo pipefail
cd "$(dirname "$0")/.."
build="${1:-build}"
out="${2:-$(mktemp -d /tmp/rmpcatch-scaling.XXXXXX)}"
campaign="${3:-config/campaigns/interceptor.yaml}"
rounds="${4:-1}"
sizes="${5:-4000 1000 100 10 1}"
exe="$build/rmpcatch"
[ -x "$exe" ] || { echo "bench_scaling: $exe not built (scripts/setup.sh $build)" >&2; exit 2; }
[ -f "$campaign" ] || { echo "bench_scaling: $campaign: no such campaign file" >&2; exit 2; }
case "$rounds" in ''|*[!0-9]*|0) echo "bench_scaling: ROUNDS must be 1 ... 100, got '$rounds'" >&2; exit 2;; esac
[ ! -e "$out/times" ] || { echo "bench_scaling: $out already holds a measurement; give a new OUT_DIR" >&2; exit 2; }
mkdir -p "$out"

# The campaign's flight count: a one-flight shard of a huge N reports it in its summary.
total=$("$exe" campaign "$campaign" --shard 1/1000000 --out "$out/count" -q --no-plots --no-html \
  >/dev/null 2>&1; /usr/bin/python3 -c '
import json, sys
print(json.load(open(sys.argv[1]))["campaign"]["flights"])' "$out/count/campaign.json" 2>/dev/null || true)
for n in $sizes; do
  case "$n" in ''|*[!0-9]*|0) echo "bench_scaling: SIZES must be positive integers, got '$n'" >&2; exit 2;; esac
  if [ -n "$total" ] && [ $((total % n)) -ne 0 ]; then
    echo "bench_scaling: $n does not divide the campaign's $total flights" >&2; exit 2
  fi
done
rm -rf "$out/count"

now() { date +%s.%N; }
: > "$out/times"
echo "load average before: $(cut -d' ' -f1-3 /proc/loadavg)" | tee "$out/load"
for r in $(seq 1 "$rounds"); do
  for n in $sizes; do
    shard="1/$(( ${total:-$n} / n ))"
    for j in 1 2; do
      d="$out/r$r-n$n-jobs$j"; t=$(now)
      "$exe" campaign "$campaign" --shard "$shard" --jobs "$j" --out "$d" -q --no-plots --no-html
      echo "$n $j $(echo "$(now) - $t" | bc) $d" >> "$out/times"
    done
    /usr/bin/python3 scripts/compare_results.py "$out/r$r-n$n-jobs1" "$out/r$r-n$n-jobs2" > /dev/null \
      || { echo "bench_scaling: --jobs 2 differs from --jobs 1 at $n flights" >&2; exit 1; }
    echo "round $r: $n flights done"
  done
done
echo "load average after: $(cut -d' ' -f1-3 /proc/loadavg)" | tee -a "$out/load"

/usr/bin/python3 - "$out/times" "$campaign" "$rounds" <<'PY'
import csv, statistics, sys
runs = {}
for line in open(sys.argv[1]):
    n, j, wall, d = line.split()
    rows = list(csv.DictReader(open(f"{d}/results.csv")))
    own = sum(float(x["wall_time_s"]) for x in rows)
    runs.setdefault((int(n), int(j)), []).append((float(wall), own, len(rows)))
print(f"\n{sys.argv[2]}, medians of {sys.argv[3]} round(s):\n")
print("| flights | --jobs 1 wall | per flight | wall / flights' own time | --jobs 2 wall | per flight | jobs 2 speed-up | per core |")
print("|---|---|---|---|---|---|---|---|")
for n in sorted({k[0] for k in runs}):
    w1 = statistics.median(x[0] for x in runs[(n, 1)])
    own1 = statistics.median(x[1] for x in runs[(n, 1)])
    w2 = statistics.median(x[0] for x in runs[(n, 2)])
    got = runs[(n, 1)][0][2]
    assert got == n, f"{n} flights asked, {got} flown"
    s = w1 / w2
    print(f"| {n} | {w1:.2f} s | {w1 / n * 1000:.1f} ms | {w1 / own1:.2f} | {w2:.2f} s | "
          f"{w2 / n * 1000:.1f} ms | {s:.2f}x | {s / 2:.2f} |")
PY
echo "every --jobs 2 results.csv equals its --jobs 1 twin (scripts/compare_results.py); folders in $out"
