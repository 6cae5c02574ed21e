"""examples/python/random_rollout.py and compare_campaigns.py run as scripts (small sizes)."""

import os
import re
import subprocess
import sys

from conftest import SOURCE_DIR, example_path, import_example


def test_random_rollout_prints_reproducible_episode_returns():
    cmd = [sys.executable, example_path("random_rollout.py"), "--episodes", "2", "--steps", "40", "--seed", "3"]
    r = subprocess.run(cmd, capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    lines = r.stdout.splitlines()
    assert len(lines) == 2 and all(re.match(r"episode \d \(seed \d+\): return -?\d+\.\d+ after \d+ steps, outcome \w+", l)
                                   for l in lines), r.stdout
    mod = import_example("random_rollout.py")
    again = mod.rollout(episodes=2, steps=40, seed=3)
    assert [f"{ret:.3f}" for ret, *_ in again] == [re.search(r"return (\S+)", l).group(1) for l in lines]
    assert again[0][3] == 3 and again[1][3] == 4


def test_random_rollout_with_body_rate_actions():
    cmd = [sys.executable, example_path("random_rollout.py"), "--episodes", "1", "--steps", "30", "--action", "body_rate"]
    r = subprocess.run(cmd, capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    assert re.match(r"episode 0 \(seed 1\): return -?\d+\.\d+ after \d+ steps, outcome \w+", r.stdout), r.stdout


def test_compare_campaigns_runs_as_a_script(tmp_path):
    a, b = (os.path.join(SOURCE_DIR, "docs", "results", d) for d in ("thesis_follow", "ours_follow"))
    out = tmp_path / "fig.png"
    r = subprocess.run([sys.executable, example_path("compare_campaigns.py"), a, b, "--out", str(out)],
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    assert f"wrote {out}" in r.stdout and out.stat().st_size > 1000
    assert re.search(r"^\S+ +\d+/\d+ \[0\.\d\d, [01]\.\d\d\]", r.stdout, re.M), r.stdout
