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
  live task) fails at once on the folder's lock and records nothing;
- submit.sh against stand-in sbatch and squeue (FAKE_SBATCH below: each task run
  at once, task 2 of the first submission stopped by SIGTERM after its third
  row, as at a time limit): with --retries 1 it resubmits task 2 alone and
  merges every flight once (exit 0); with --retries 0 it names task 2, exits 1
  and merges nothing.
"""
import os
import signal
import subprocess
import sys
import tempfile
import time
import shutil

PER_SHARD = 40  # tests/slurm/slurm_test.yaml: 80 flights, 2 shards

# A stand-in for sbatch: runs every task of --array at once, in order, as Slurm
# would (SLURM_ARRAY_TASK_ID, SLURM_CPUS_PER_TASK, SLURM_SUBMIT_DIR, the output
# file); task $FAKE_KILL_TASK of the first submission gets SIGTERM on its
# process group after its third row. Prints the job id (--parsable).
FAKE_SBATCH = r"""#!/usr/bin/python3
import os, signal, subprocess, sys, time
args = sys.argv[1:]
opts = {}
while args and args[0].startswith("--"):
    k, _, v = args.pop(0)[2:].partition("=")
    opts[k] = v
script, script_args = args[0], args[1:]
counter = os.path.join(os.environ["FAKE_STATE"], "jobs")
jid = (int(open(counter).read()) if os.path.exists(counter) else 0) + 1
open(counter, "w").write(str(jid))
spec = opts["array"]
tasks = []
for part in spec.split(","):
    a, _, b = part.partition("-")
    tasks += list(range(int(a), int(b or a) + 1))
kill = int(os.environ.get("FAKE_KILL_TASK", "0"))
out_root = script_args[2]
for k in tasks:
    env = dict(os.environ, SLURM_ARRAY_TASK_ID=str(k), SLURM_CPUS_PER_TASK=opts.get("cpus-per-task", "1"),
               SLURM_JOB_ID=str(jid), SLURM_SUBMIT_DIR=os.getcwd())
    log = open(opts["output"].replace("%A", str(jid)).replace("%a", str(k)), "a")
    p = subprocess.Popen([script] + script_args, env=env, stdout=log, stderr=log, start_new_session=True)
    if jid == 1 and k == kill:
        res = os.path.join(out_root, f"shard-{k}", "results.csv")
        while p.poll() is None:
            try:
                n = open(res).read().count("\n") - 1
            except FileNotFoundError:
                n = 0
            if n >= 3:
                os.killpg(p.pid, signal.SIGTERM)
                break
            time.sleep(0.005)
    p.wait()
print(jid)
"""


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
    # submit.sh's resubmission and its failure path, against the stand-ins.
    fake = os.path.join(tmp, "fakebin")
    os.makedirs(fake)
    with open(os.path.join(fake, "sbatch"), "w") as f:
        f.write(FAKE_SBATCH)
    with open(os.path.join(fake, "squeue"), "w") as f:
        f.write("#!/bin/sh\nexit 0\n")  # every job already ended
    for name in ("sbatch", "squeue"):
        os.chmod(os.path.join(fake, name), 0o755)
    for retries, want_rc in (("1", 0), ("0", 1)):
        state = os.path.join(tmp, f"fake-state-{retries}")
        os.makedirs(state)
        fenv = dict(env, PATH=fake + os.pathsep + env.get("PATH", ""), FAKE_STATE=state, FAKE_KILL_TASK="2")
        sout = os.path.join(tmp, f"submit-{retries}")
        p = subprocess.run([submit, "--tasks", "2", "--cpus-per-task", "1", "--retries", retries, "--poll", "1",
                            "--rmpcatch", exe, "--no-plots", "--no-html", "--out", sout, campaign],
                           env=fenv, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, timeout=300)
        merged = os.path.join(sout, "merged", "results.csv")
        if p.returncode != want_rc:
            fail(f"submit.sh --retries {retries}: exit {p.returncode} (want {want_rc})\n{p.stdout}")
        if "task 2 did not finish its shard: stopped by SIGTERM" not in p.stdout:
            fail(f"submit.sh --retries {retries} did not name the stopped task 2:\n{p.stdout}")
        if want_rc == 0:
            got = rows(merged)
            keys = {tuple(r.split(",")[:2]) for r in got}
            if "resubmitting task(s) 2 " not in p.stdout or len(got) != 2 * PER_SHARD or len(keys) != 2 * PER_SHARD:
                fail(f"submit.sh --retries 1: {len(got)} merged rows, {len(keys)} distinct (want {2 * PER_SHARD})\n"
                     f"{p.stdout}")
        else:
            if "task(s) 2 still unfinished after 0 resubmission(s)" not in p.stdout or os.path.exists(merged):
                fail(f"submit.sh --retries 0: want 'task(s) 2 still unfinished' and no merged folder\n{p.stdout}")

    print(f"slurm scripts test: PASSED (SIGTERM at {len(before)} of {PER_SHARD} rows: exit 130; resumed to "
          f"{PER_SHARD}, every flight once; a second run beside a live one refused; submit.sh resubmits a stopped task, or fails naming it)")
    shutil.rmtree(tmp, ignore_errors=True)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
