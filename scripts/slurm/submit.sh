#!/usr/bin/env bash
# Runs a campaign on a Slurm cluster and merges it: submits one array task per
# shard (scripts/slurm/campaign.sbatch), waits for the array, resubmits the tasks
# that did not finish their shard (time limit, requeue gone wrong, node failure,
# flights ended in error: each resubmitted task resumes its shard), then merges
# the shard folders with `rmpcatch merge` (docs/CAMPAIGNS.md, "Running under Slurm").
#
# Usage: scripts/slurm/submit.sh [options] CAMPAIGN.yaml [-- campaign options, e.g. --set k=v]
#   --out DIR            shards in DIR/shard-K, merged results in DIR/merged
#                        (default results/<campaign file stem>)
#   --tasks N            array tasks = shards, 1 ... 10000 (default 4)
#   --cpus-per-task C    CPUs per task = the task's --jobs (default 2)
#   --time T             per-task time limit, sbatch's format (default 01:00:00)
#   --retries R          resubmit unfinished tasks up to R times (default 2)
#   --poll S             seconds between squeue polls (default 10)
#   --sbatch ARG         one more sbatch argument, e.g. --sbatch=--partition=short (repeatable)
#   --rmpcatch EXE       the binary (default build/rmpcatch of this repository)
#   --no-plots, --no-html  passed to the merge
# Run from anywhere; the cluster must see the repository at the same path.
# Exit codes: 0 every shard flown and merged into DIR/merged; 1 a task still
# unfinished after the retries (named, with its last exit code), sbatch failed,
# or merge failed (flights missing or ended in error); 2 bad usage.
# Submitted job ids are appended to DIR/tasks/jobs, one per line.
set -euo pipefail

die() { echo "submit: $1" >&2; exit "${2:-1}"; }
usage() { sed -n '8,23p' "$0" | sed 's/^# \{0,1\}//' >&2; exit 2; }
repo="$(cd "$(dirname "$0")/../.." && pwd)"

out="" tasks=4 cpus=2 limit=01:00:00 retries=2 poll=10 exe="$repo/build/rmpcatch"
sbatch_args=() merge_args=() campaign="" extra=()
need() { [ $# -ge 2 ] && [ -n "$2" ] || die "$1 needs a value" 2; }
while [ $# -gt 0 ]; do
  case "$1" in
    --out) need "$@"; out="$2"; shift 2;;
    --out=*) out="${1#*=}"; shift;;
    --tasks) need "$@"; tasks="$2"; shift 2;;
    --tasks=*) tasks="${1#*=}"; shift;;
    --cpus-per-task) need "$@"; cpus="$2"; shift 2;;
    --cpus-per-task=*) cpus="${1#*=}"; shift;;
    --time) need "$@"; limit="$2"; shift 2;;
    --time=*) limit="${1#*=}"; shift;;
    --retries) need "$@"; retries="$2"; shift 2;;
    --retries=*) retries="${1#*=}"; shift;;
    --poll) need "$@"; poll="$2"; shift 2;;
    --poll=*) poll="${1#*=}"; shift;;
    --sbatch) need "$@"; sbatch_args+=("$2"); shift 2;;
    --sbatch=*) sbatch_args+=("${1#*=}"); shift;;
    --rmpcatch) need "$@"; exe="$2"; shift 2;;
    --rmpcatch=*) exe="${1#*=}"; shift;;
    --no-plots|--no-html) merge_args+=("$1"); shift;;
    -h|--help) usage;;
    --) shift; extra=("$@"); break;;
    -*) die "unknown option '$1' (see --help)" 2;;
    *) [ -z "$campaign" ] || die "one campaign file only (got '$campaign' and '$1')" 2; campaign="$1"; shift;;
  esac
done
[ -n "$campaign" ] || usage
[ -f "$campaign" ] || die "$campaign: no such campaign file" 2
whole() {  # whole NAME VALUE MIN MAX
  case "$2" in ''|*[!0-9]*) die "--$1 must be a whole number $3 ... $4, got '$2'" 2;; esac
  [ "${#2}" -le 6 ] && [ "$2" -ge "$3" ] && [ "$2" -le "$4" ] || die "--$1 must be a whole number $3 ... $4, got '$2'" 2
}
whole tasks "$tasks" 1 10000
whole cpus-per-task "$cpus" 1 4096
whole retries "$retries" 0 100
whole poll "$poll" 1 3600
[ -x "$exe" ] || die "$exe: not an executable (build first: scripts/setup.sh, or give --rmpcatch)" 2
for c in sbatch squeue; do command -v "$c" >/dev/null || die "$c not found: this needs a Slurm client (Debian: slurm-client)" 2; done

stem="$(basename "$campaign")"; stem="${stem%.yaml}"; stem="${stem%.yml}"
out="${out:-results/$stem}"
mkdir -p "$out/tasks" "$out/logs"
# Absolute paths: the tasks run from the submit folder, but say so plainly.
abs() { case "$1" in /*) echo "$1";; *) echo "$PWD/$1";; esac; }
out="$(abs "$out")"; campaign="$(abs "$campaign")"; exe="$(abs "$exe")"
merged="$out/merged"
if [ -d "$merged" ] && [ -n "$(ls -A "$merged" 2>/dev/null)" ]; then
  die "$merged: already holds merged results (never overwritten): choose another --out or move it away" 2
fi

# Wait until no task of job $1 is pending, running or completing.
wait_job() {
  local jid="$1" fails=0 err
  while :; do
    if states="$(squeue -h -j "$jid" -o '%T' 2>"$out/tasks/.squeue.err")"; then
      fails=0
      [ -z "$states" ] && return 0
    else
      err="$(cat "$out/tasks/.squeue.err")"
      case "$err" in *"Invalid job id"*) return 0;; esac   # finished and purged
      fails=$((fails + 1))
      echo "submit: squeue failed ($err), retrying" >&2
      [ "$fails" -lt 60 ] || die "squeue kept failing for job $jid; the tasks may still run: resubmit later with the same command"
    fi
    sleep "$poll"
  done
}

# The tasks whose last run did not end with exit 0 (none recorded: killed outright).
unfinished() {
  local k rc
  for k in $(seq 1 "$tasks"); do
    rc="$(cat "$out/tasks/shard-$k.rc" 2>/dev/null || echo none)"
    [ "$rc" = 0 ] || echo "$k:$rc"
  done
}

todo="1-$tasks"
rm -f "$out"/tasks/shard-*.rc   # this run's results only
for attempt in $(seq 0 "$retries"); do
  jid="$(RMPCATCH="$exe" sbatch --parsable --array="$todo" --cpus-per-task="$cpus" --time="$limit" \
           --job-name="rmpcatch-$stem" --output="$out/logs/%A_%a.out" --open-mode=append \
           "${sbatch_args[@]}" "$repo/scripts/slurm/campaign.sbatch" "$campaign" "$tasks" "$out" "${extra[@]}")" \
    || die "sbatch failed (see its message above)"
  jid="${jid%%;*}"
  echo "$jid" >> "$out/tasks/jobs"
  echo "submit: job $jid: tasks $todo of $tasks (${cpus} CPUs each, time limit $limit), logs $out/logs/${jid}_K.out"
  wait_job "$jid"
  left="$(unfinished)"
  if [ -z "$left" ]; then break; fi
  bad="" retry=""
  for e in $left; do
    k="${e%%:*}" rc="${e#*:}"
    case "$rc" in
      none) why="ended without an exit code (time limit or node failure: killed)";;
      130) why="stopped by SIGTERM (time limit, cancel or preemption), exit 130";;
      2) why="bad input, exit 2 (see $out/logs/${jid}_$k.out)"; bad="$bad $k";;
      *) why="exit $rc (see $out/logs/${jid}_$k.out)";;
    esac
    echo "submit: task $k did not finish its shard: $why"
    retry="${retry:+$retry,}$k"
  done
  [ -z "$bad" ] || die "task(s)$bad: bad input; fix it and run the same command again (the finished shards are kept)"
  if [ "$attempt" -eq "$retries" ]; then
    die "task(s) $retry still unfinished after $retries resubmission(s); run the same command again to resume them"
  fi
  todo="$retry"
  echo "submit: resubmitting task(s) $todo (they resume their shards; retry $((attempt + 1)) of $retries)"
done

dirs=()
for k in $(seq 1 "$tasks"); do dirs+=("$out/shard-$k"); done
"$exe" merge "$merged" "${dirs[@]}" "${merge_args[@]}" || die "merge failed (exit $?): see its message above"
echo "submit: $tasks shards merged into $merged"
