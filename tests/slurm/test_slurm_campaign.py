#!/usr/bin/python3
"""The Slurm path end to end, on a real (private, one-node) Slurm cluster.

Usage: test_slurm_campaign.py RMPCATCH_EXE SOURCE_DIR   (ctest: slurm_campaign)

1. installs slurm-wlm and munge when missing (scripts/slurm/install.sh) and
   starts munged + slurmctld + slurmd of its own on localhost, 2 CPUs, free
   ports, everything in a temporary folder (scripts/slurm/local_cluster.sh);
2. flies tests/slurm/slurm_test.yaml (80 flights) on this machine, --jobs 2:
   the reference;
3. runs scripts/slurm/submit.sh: an array of 4 one-CPU shards, time limit
   1 minute, and while it runs
   - stops task 1 between its third and last row (SIGSTOP to its rmpcatch, so
     the rows recorded so far are known) and requeues it (`scontrol requeue`):
     it starts again, resumes its shard and completes it;
   - stops task 2 the same way and leaves it stopped, so it hits its time
     limit (Slurm's SIGTERM, then SIGKILL after KillWait): the job ends as
     TIMEOUT, and submit.sh resubmits it, resuming the shard;
4. checks that submit.sh merged the shards, that the merged results.csv equals
   the reference row for row (every column but wall_time_s, both ways:
   scripts/compare_results.py), with every flight exactly once, and that the
   rows each stopped shard held before its kill are still there, unchanged.
The daemons are stopped at the end, on failure too, and by a watchdog process
if this test itself is killed (a ctest timeout). Exit 77 (SKIP) only when
Slurm cannot be installed or its daemons cannot run here, with the reason.
"""
import csv
import json
import os
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import time

SKIP = 77
SHARDS = 4
FLIGHTS = 80  # tests/slurm/slurm_test.yaml: 2 cells x 40 seeds


def log(msg):
    print(f"slurm test: {msg}", flush=True)


class Failure(Exception):
    pass


def check(cond, msg):
    if not cond:
        raise Failure(msg)


def run(cmd, env=None, timeout=120, check_rc=True):
    p = subprocess.run(cmd, env=env, timeout=timeout, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    if check_rc and p.returncode != 0:
        raise Failure(f"{' '.join(cmd)}: exit {p.returncode}\n{p.stdout}")
    return p


def rows(path):
    """Complete data lines of a results.csv (rows are written whole: O_APPEND)."""
    try:
        with open(path) as f:
            text = f.read()
    except FileNotFoundError:
        return []
    lines = text.split("\n")
    return [ln for ln in lines[1:-1] if ln]  # header first; the last piece is "" or a partial line


def job_fields(env, job):
    p = run(["scontrol", "show", "job", "-o", job], env=env, check_rc=False)
    out = {}
    for line in p.stdout.splitlines():
        for m in re.finditer(r"(\w+)=(\S*)", line):
            out.setdefault(m.group(1), m.group(2))
    return out


def wait_for(what, pred, timeout, step=0.2):
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        v = pred()
        if v:
            return v
        time.sleep(step)
    raise Failure(f"timed out after {timeout} s waiting for {what}")


def main(argv):
    if len(argv) != 3:
        print(__doc__.strip().splitlines()[2], file=sys.stderr)
        return 2
    exe, src = os.path.abspath(argv[1]), os.path.abspath(argv[2])
    scripts = os.path.join(src, "scripts", "slurm")
    campaign = os.path.join(src, "tests", "slurm", "slurm_test.yaml")

    p = subprocess.run([os.path.join(scripts, "install.sh")])
    if p.returncode == SKIP:
        log("SKIPPED: Slurm and munge cannot be installed here (see the line above)")
        return SKIP
    check(p.returncode == 0, f"scripts/slurm/install.sh: exit {p.returncode}")

    tmp = tempfile.mkdtemp(prefix="rmpcatch-slurm-")
    cluster = os.path.join(tmp, "cluster")
    stop_cmd = [os.path.join(scripts, "local_cluster.sh"), "stop", cluster]
    # The watchdog stops the daemons if this process dies without its finally
    # (SIGKILL from a ctest timeout); it is in a session of its own.
    watchdog = subprocess.Popen(
        ["/bin/sh", "-c", 'while kill -0 "$0" 2>/dev/null; do sleep 1; done; exec "$@" >/dev/null 2>&1',
         str(os.getpid())] + stop_cmd, start_new_session=True)
    ok = False
    try:
        status = test(exe, src, scripts, campaign, tmp, cluster)
        ok = status == 0
        return status
    except Failure as e:
        print(f"slurm test: FAILED: {e}", file=sys.stderr)
        for name in ("slurmctld.log", "slurmd.log", "munged.log"):
            path = os.path.join(cluster, "log", name)
            if os.path.exists(path):
                with open(path) as f:
                    tail = f.readlines()[-15:]
                print(f"--- {path} (last lines)\n{''.join(tail)}", file=sys.stderr)
        logs = os.path.join(tmp, "run", "logs")
        for name in sorted(os.listdir(logs)) if os.path.isdir(logs) else []:
            with open(os.path.join(logs, name)) as f:
                print(f"--- {name}\n{f.read()}", file=sys.stderr)
        print(f"slurm test: kept {tmp}", file=sys.stderr)
        return 1
    finally:
        subprocess.run(stop_cmd)
        watchdog.kill()
        watchdog.wait()
        if ok:
            shutil.rmtree(tmp, ignore_errors=True)


def test(exe, src, scripts, campaign, tmp, cluster):
    t0 = time.monotonic()
    # The reference: the same campaign on this machine.
    single = os.path.join(tmp, "single")
    run([exe, "campaign", campaign, "--jobs", "2", "--out", single, "-q", "--no-plots", "--no-html"], timeout=300)
    check(len(rows(os.path.join(single, "results.csv"))) == FLIGHTS, "the reference run did not fly every flight")
    log(f"reference: {FLIGHTS} flights on this machine in {time.monotonic() - t0:.1f} s")

    # The cluster (a second try on a fresh folder: the free ports it picks
    # could be taken in the instant before its daemons bind them).
    for attempt in (1, 2):
        p = subprocess.run([os.path.join(scripts, "local_cluster.sh"), "start", cluster, "2"])
        if p.returncode == 0:
            break
        if p.returncode == SKIP:
            log("SKIPPED: the Slurm daemons cannot run here (see the line above)")
            return SKIP
        subprocess.run([os.path.join(scripts, "local_cluster.sh"), "stop", cluster])
        check(attempt == 1, "the local cluster did not start twice")
        os.rename(cluster, cluster + ".failed")
    env = dict(os.environ, SLURM_CONF=os.path.join(cluster, "slurm.conf"))
    env.pop("RMPCATCH_FAULT_INJECT", None)

    out = os.path.join(tmp, "run")
    submit_log = open(os.path.join(tmp, "submit.log"), "w")
    submit = subprocess.Popen(
        [os.path.join(scripts, "submit.sh"), "--out", out, "--tasks", str(SHARDS), "--cpus-per-task", "1",
         "--time", "1", "--retries", "2", "--poll", "1", "--rmpcatch", exe, "--no-plots", "--no-html", campaign],
        env=env, cwd=src, stdout=submit_log, stderr=subprocess.STDOUT)
    try:
        jobs_file = os.path.join(out, "tasks", "jobs")
        jid = wait_for("the array's job id", lambda: os.path.exists(jobs_file) and open(jobs_file).read().split(), 60)[0]
        log(f"array job {jid} submitted")

        # Stop tasks 1 and 2 between their third and last rows (whichever starts first).
        kept = {}
        pids = {}

        def stop_if_started(k):
            res = os.path.join(out, f"shard-{k}", "results.csv")
            if len(rows(res)) < 3:
                return False
            try:
                with open(os.path.join(out, f"shard-{k}", ".rmpcatch.lock")) as f:
                    pid = int(f.read().split()[0])
            except (OSError, ValueError, IndexError) as e:
                raise Failure(f"task {k}: no rmpcatch pid in its shard's lock file ({e}): finished before it was stopped?")
            os.kill(pid, signal.SIGSTOP)
            kept[k] = rows(res)  # after the stop: nothing more is recorded
            pids[k] = pid
            return True

        def both_stopped():
            for k in (1, 2):
                if k not in kept:
                    stop_if_started(k)
            return len(kept) == 2

        wait_for("tasks 1 and 2 to record their third rows", both_stopped, 120, step=0.005)
        per_shard = FLIGHTS // SHARDS
        for k in (1, 2):
            check(3 <= len(kept[k]) < per_shard,
                  f"task {k} held {len(kept[k])} of {per_shard} rows when stopped: not mid-run")
        log(f"task 1 stopped at {len(kept[1])} of {per_shard} rows, task 2 at {len(kept[2])}")

        # Task 1: requeue it mid-run. Slurm holds a requeued job back (BeginTime,
        # about 2 minutes); the test makes it eligible at once.
        run(["scontrol", "requeue", f"{jid}_1"], env=env)
        wait_for("task 1 to be pending again after its requeue",
                 lambda: job_fields(env, f"{jid}_1").get("JobState") == "PENDING", 60)
        run(["scontrol", "update", f"JobId={jid}_1", "StartTime=now"], env=env)
        log("task 1 requeued")

        # Task 2: stays stopped until its 1-minute limit (Slurm's SIGCONT + SIGTERM).
        wait_for("task 2 to hit its time limit",
                 lambda: job_fields(env, f"{jid}_2").get("JobState") == "TIMEOUT", 180, step=1)
        log(f"task 2 ended at its time limit (TIMEOUT), {time.monotonic() - t0:.0f} s into the test")

        rc = submit.wait(timeout=300)
    finally:
        if submit.poll() is None:
            submit.kill()
            submit.wait()
        submit_log.close()
    with open(os.path.join(tmp, "submit.log")) as f:
        text = f.read()
    print(text, end="")
    check(rc == 0, f"submit.sh exit {rc}")
    check("task 2 did not finish its shard" in text and "resubmitting task(s) 2 " in text,
          "submit.sh did not resubmit the timed-out task 2")

    # What Slurm recorded: task 1 ran twice and completed; task 2 timed out,
    # and its resubmission completed.
    f1 = job_fields(env, f"{jid}_1")
    check(f1.get("JobState") == "COMPLETED" and f1.get("Restarts") == "1",
          f"task 1: JobState={f1.get('JobState')} Restarts={f1.get('Restarts')} (want COMPLETED, 1)")
    with open(os.path.join(out, "tasks", "jobs")) as f:
        jobs = f.read().split()
    check(len(jobs) == 2, f"submit.sh submitted {len(jobs)} jobs (want the array and one resubmission)")
    f2 = job_fields(env, f"{jobs[1]}_2")
    check(f2.get("JobState") == "COMPLETED", f"resubmitted task 2: JobState={f2.get('JobState')}")

    # Each stopped shard: resumed (two runs recorded), its earlier rows kept unchanged, every flight once.
    for k in range(1, SHARDS + 1):
        shard = os.path.join(out, f"shard-{k}")
        got = rows(os.path.join(shard, "results.csv"))
        keys = [tuple(r.split(",")[:2]) for r in got]
        check(len(got) == per_shard and len(set(keys)) == per_shard,
              f"shard {k}: {len(got)} rows, {len(set(keys))} distinct flights (want {per_shard})")
        with open(os.path.join(shard, "campaign.json")) as f:
            runs = len(json.load(f)["runs"])
        if k in kept:
            check(runs == 2, f"shard {k}: {runs} runs recorded in campaign.json (want 2: the first and its resume)")
            missing = [r for r in kept[k] if r not in got]
            check(not missing, f"shard {k}: {len(missing)} rows recorded before the kill are gone or changed")
        else:
            check(runs == 1, f"shard {k}: {runs} runs recorded (want 1)")

    # The merged results equal the single-machine run, row for row, both ways.
    merged = os.path.join(out, "merged")
    got = rows(os.path.join(merged, "results.csv"))
    keys = [tuple(r.split(",")[:2]) for r in got]
    check(len(got) == FLIGHTS and len(set(keys)) == FLIGHTS,
          f"merged: {len(got)} rows, {len(set(keys))} distinct flights (want {FLIGHTS})")
    compare = os.path.join(src, "scripts", "compare_results.py")
    run(["/usr/bin/python3", compare, single, merged])
    run(["/usr/bin/python3", compare, merged, single])
    with open(os.path.join(single, "results.csv")) as f:
        ref_header = next(csv.reader(f))
    with open(os.path.join(merged, "results.csv")) as f:
        check(next(csv.reader(f)) == ref_header, "merged results.csv has other columns than the reference")
    log(f"PASSED: {FLIGHTS} flights through 4 Slurm shards (one requeued, one timed out and resubmitted) "
        f"equal the single-machine run row for row; {time.monotonic() - t0:.0f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
