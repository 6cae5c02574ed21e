#!/usr/bin/python3
"""scripts/slurm/ without a cluster: what the array script and the helper do
with their arguments and with the signals Slurm sends (ctest slurm_scripts;
the real cluster is test_slurm_campaign.py).

Usage: test_slurm_scripts.py RMPCATCH_EXE SOURCE_DIR

- submit.sh and campaign.sbatch reject bad arguments with exit 2 and one line
  naming the option and the allowed range;
- campaign.sbatch, run as Slurm runs it (SLURM_ARRAY_TASK_ID, ...), flies its
  shard; SIGTERM to its whole process group mid-shard (what slurmd sends at a
  time limit, requeue or scancel) ends it with exit 130, recorded in
  OUT/tasks/shard-K.rc, the rows so far complete; run again, it resumes the
  shard and completes it, every flight once, the earlier rows unchanged;
- a second run of the same task while the first still runs (a requeue beside a
  live task) fails at once on the folder's lock and records nothing.
"""
import os
import signal
import subprocess
import sys
import tempfile
import time
import shutil

PER_SHARD = 40  # tests/slurm/slurm_test.yaml: 80 flights, 2 shards


def fail(msg):
    print(f"slurm scripts test: FAILED: {msg}", file=sys.stderr)
    sys.exit(1)


def rows(path):
    try:
        with open(path) as f:
            lines = f.read().split("\n")
    except FileNotFoundError:
        return []
    return [ln for ln in lines[1:-1] if ln]


def wait_rows(path, n, proc, timeout=120):
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        if len(rows(path)) >= n:
            return
        if proc.poll() is not None:
            fail(f"the task ended (exit {proc.returncode}) before {path} had {n} rows")
        time.sleep(0.005)
    fail(f"{path}: fewer than {n} rows after {timeout} s")


def main(argv):
    if len(argv) != 3:
        print(__doc__.strip().splitlines()[4], file=sys.stderr)
        return 2
    exe, src = os.path.abspath(argv[1]), os.path.abspath(argv[2])
    submit = os.path.join(src, "scripts", "slurm", "submit.sh")
    sbatch_script = os.path.join(src, "scripts", "slurm", "campaign.sbatch")
    campaign = os.path.join(src, "tests", "slurm", "slurm_test.yaml")
    tmp = tempfile.mkdtemp(prefix="rmpcatch-slurm-scripts-")
    env = {k: v for k, v in os.environ.items() if not k.startswith("SLURM_") and k != "RMPCATCH_FAULT_INJECT"}

    # Bad arguments: exit 2, one line naming the option and what is allowed.
    bad = [
        ([submit, "--tasks", "0", campaign], "--tasks must be a whole number 1 ... 10000, got '0'"),
        ([submit, "--cpus-per-task", "x", campaign], "--cpus-per-task must be a whole number 1 ... 4096, got 'x'"),
        ([submit, "--retries", "-1", campaign], "--retries must be a whole number 0 ... 100, got '-1'"),
        ([submit, "--poll", "0", campaign], "--poll must be a whole number 1 ... 3600, got '0'"),
        ([submit, "--frobnicate", campaign], "unknown option '--frobnicate'"),
        ([submit, os.path.join(tmp, "none.yaml")], "none.yaml: no such campaign file"),
        ([submit, "--rmpcatch", os.path.join(tmp, "nothing"), campaign], "nothing: not an executable"),
        ([sbatch_script, campaign, "2", tmp], "SLURM_ARRAY_TASK_ID unset"),
        ([sbatch_script, campaign, "0", tmp], "N must be a whole number >= 1, got '0'"),
        ([sbatch_script, campaign, "2"], "usage: sbatch --array=1-N"),
    ]
    for cmd, want in bad:
        p = subprocess.run(cmd, env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, timeout=30)
        lines = p.stderr.strip().splitlines()
        if p.returncode != 2 or len(lines) != 1 or want not in lines[0]:
            fail(f"{' '.join(cmd[1:])}: exit {p.returncode}, stderr {p.stderr!r} (want exit 2 and one line with {want!r})")
    p = subprocess.run([sbatch_script, campaign, "2", tmp], env=dict(env, SLURM_ARRAY_TASK_ID="3"),
                       stderr=subprocess.PIPE, text=True, timeout=30)
    if p.returncode != 2 or "array task 3 outside 1 ... 2" not in p.stderr:
        fail(f"task 3 of 2: exit {p.returncode}, {p.stderr!r}")

    # The array script as Slurm runs it: SIGTERM mid-shard, then a resume.
    out = os.path.join(tmp, "run")
    task_env = dict(env, SLURM_ARRAY_TASK_ID="1", SLURM_CPUS_PER_TASK="1", RMPCATCH=exe, SLURM_SUBMIT_DIR=src)
    res = os.path.join(out, "shard-1", "results.csv")
    rcfile = os.path.join(out, "tasks", "shard-1.rc")
    task = subprocess.Popen([sbatch_script, campaign, "2", out], env=task_env, start_new_session=True,
                            stdout=subprocess.DEVNULL)
    wait_rows(res, 3, task)
    os.killpg(task.pid, signal.SIGTERM)  # slurmd signals every process of the job
    rc = task.wait(timeout=120)
    before = rows(res)
    with open(rcfile) as f:
        recorded = f.read().strip()
    if rc != 130 or recorded != "130":
        fail(f"SIGTERM mid-shard: exit {rc}, {rcfile} says {recorded!r} (want 130 and 130)")
    if not 3 <= len(before) < PER_SHARD:
        fail(f"SIGTERM mid-shard: {len(before)} rows recorded (want 3 ... {PER_SHARD - 1})")

    # A second run beside a live one (the first stopped: SIGSTOP to the whole
    # task) fails at once on the lock, records nothing; the first completes.
    first = subprocess.Popen([sbatch_script, campaign, "2", out], env=task_env, start_new_session=True,
                             stdout=subprocess.DEVNULL)
    wait_rows(res, len(before) + 1, first)
    os.killpg(first.pid, signal.SIGSTOP)
    n_stopped = len(rows(res))
    second = subprocess.run([sbatch_script, campaign, "2", out], env=task_env, stdout=subprocess.DEVNULL,
                            stderr=subprocess.PIPE, text=True, timeout=60)
    if second.returncode != 1 or "in use by another rmpcatch process" not in second.stderr:
        fail(f"second run beside a live one: exit {second.returncode}, {second.stderr!r} (want 1, 'in use by ...')")
    if len(rows(res)) != n_stopped:
        fail("the second run recorded rows beside the live one")
    os.killpg(first.pid, signal.SIGCONT)
    rc = first.wait(timeout=300)
    with open(rcfile) as f:
        recorded = f.read().strip()
    after = rows(res)
    keys = {tuple(r.split(",")[:2]) for r in after}
    if rc != 0 or recorded != "0":
        fail(f"resumed task: exit {rc}, {rcfile} says {recorded!r} (want 0)")
    if len(after) != PER_SHARD or len(keys) != PER_SHARD:
        fail(f"resumed shard: {len(after)} rows, {len(keys)} distinct flights (want {PER_SHARD})")
    lost = [r for r in before if r not in after]
    if lost:
        fail(f"{len(lost)} rows recorded before the SIGTERM are gone or changed")
    print(f"slurm scripts test: PASSED (SIGTERM at {len(before)} of {PER_SHARD} rows: exit 130; resumed to "
          f"{PER_SHARD}, every flight once; a second run beside a live one refused)")
    shutil.rmtree(tmp, ignore_errors=True)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
