#!/bin/bash
# One shard of an rmpcatch campaign per Slurm array task (docs/CAMPAIGNS.md,
# "Running under Slurm"). Task K of an N-shard campaign flies `--shard K/N` into
# OUT/shard-K with `--resume`, so a requeued, re-submitted or timed-out task
# continues its shard where it stopped and never records a flight twice (a
# requeued task that starts while the old one still runs fails at once on the
# folder's lock and records nothing).
#
#   sbatch --array=1-N scripts/slurm/campaign.sbatch CAMPAIGN.yaml N OUT [campaign options...]
#
# e.g. sbatch --array=1-8 --cpus-per-task=2 --time=00:30:00 \
#        scripts/slurm/campaign.sbatch config/campaigns/thesis_follow.yaml 8 results/thesis_follow
# then  build/rmpcatch merge results/thesis_follow/merged results/thesis_follow/shard-*
# (scripts/slurm/submit.sh does both, waits, and resubmits failed tasks).
#
# Flights in parallel per task: --jobs $SLURM_CPUS_PER_TASK (1 when unset).
# No plots or HTML report per shard (even a 1/1 shard): merge writes them.
# Binary: $RMPCATCH, else build/rmpcatch under the folder sbatch was run from
# (sbatch copies this script into its spool, so it cannot find the repository
# by its own path). Relative CAMPAIGN and OUT are relative to that folder too.
# Each run writes its exit code to OUT/tasks/shard-K.rc (rmpcatch's: 0 done,
# 1 failed flights or a busy folder, 2 bad input, 130 stopped by SIGTERM, e.g.
# the time limit); a run killed outright writes none.
#SBATCH --job-name=rmpcatch
#SBATCH --cpus-per-task=2
#SBATCH --time=01:00:00
#SBATCH --requeue
#SBATCH --open-mode=append
set -uo pipefail

if [ $# -lt 3 ]; then
  echo "campaign.sbatch: usage: sbatch --array=1-N campaign.sbatch CAMPAIGN.yaml N OUT [campaign options...]" >&2
  exit 2
fi
campaign="$1"; shards="$2"; out="$3"; shift 3
task="${SLURM_ARRAY_TASK_ID:-}"
case "$shards" in ''|*[!0-9]*|0*) echo "campaign.sbatch: N must be a whole number >= 1, got '$shards'" >&2; exit 2;; esac
case "$task" in
  ''|*[!0-9]*) echo "campaign.sbatch: SLURM_ARRAY_TASK_ID unset or not a number ('$task'): submit with sbatch --array=1-$shards" >&2; exit 2;;
esac
if [ "$task" -lt 1 ] || [ "$task" -gt "$shards" ]; then
  echo "campaign.sbatch: array task $task outside 1 ... $shards (submit with --array=1-$shards)" >&2
  exit 2
fi

[ -n "${SLURM_SUBMIT_DIR:-}" ] && cd "$SLURM_SUBMIT_DIR"
exe="${RMPCATCH:-build/rmpcatch}"
[ -x "$exe" ] || { echo "campaign.sbatch: $exe: not an executable (set RMPCATCH or submit from the repository)" >&2; exit 2; }

mkdir -p "$out/tasks"
# Slurm's SIGTERM (time limit, scancel, requeue, preemption) reaches every
# process of the job; rmpcatch finishes its flights in the air, records them and
# exits 130. The shell only waits for it and records the exit code.
trap 'echo "campaign.sbatch: shard $task/$shards: SIGTERM (time limit, requeue or cancel): rmpcatch records its flights in the air and stops" >&2' TERM
echo "campaign.sbatch: shard $task/$shards of $campaign into $out/shard-$task on $(hostname), job ${SLURM_JOB_ID:-?}, restart ${SLURM_RESTART_COUNT:-0}, $(date -u +%FT%TZ)"
"$exe" campaign "$campaign" --jobs "${SLURM_CPUS_PER_TASK:-1}" --shard "$task/$shards" \
  --out "$out/shard-$task" --resume -q --no-plots --no-html "$@" &
child=$!
# `wait` returns early when the trap runs; wait again until rmpcatch has ended.
while :; do
  wait "$child"; rc=$?
  kill -0 "$child" 2>/dev/null || break
done
printf '%s\n' "$rc" > "$out/tasks/.shard-$task.rc.$$" && mv -f "$out/tasks/.shard-$task.rc.$$" "$out/tasks/shard-$task.rc"
echo "campaign.sbatch: shard $task/$shards: rmpcatch exit $rc, $(date -u +%FT%TZ)"
exit "$rc"
