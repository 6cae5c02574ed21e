"""rmpcatch.campaign and rmpcatch.report against the CLI (docs/PYTHON.md "Campaigns")."""

import os
import re
import threading

import numpy as np
import pytest

import rmpcatch

from conftest import SOURCE_DIR, run_cli, scenario

CAMPAIGN = """\
name: tiny
description: "2 cells x 2 seeds of 1 s follow flights, analytic detector (tests/python/test_campaign.py)."
scenario: {scenario}
seed: 5
seeds_per_cell: 2
success: followed
set:
  planner.profile: thesis
  world.profile: thesis
  scenario.duration_s: 1.0
  detector.kind: analytic
axes:
  target.path: [linear, random]
"""


@pytest.fixture
def tiny(tmp_path):
    path = tmp_path / "tiny.yaml"
    path.write_text(CAMPAIGN.format(scenario=scenario("follow_linear_2ms")))
    return str(path)


def table(folder):
    """results.csv rows without the wall-clock column, as text."""
    lines = open(os.path.join(folder, "results.csv")).read().splitlines()
    header = lines[0].split(",")
    wall = header.index("wall_time_s")
    return [",".join(f for j, f in enumerate(l.split(",")) if j != wall) for l in lines]


def test_campaign_calls_progress_and_matches_the_cli(tiny, tmp_path, rmpcatch_exe):
    calls, threads = [], set()

    def progress(p, final):
        calls.append((dict(p), final))
        threads.add(threading.get_ident())

    out = str(tmp_path / "py")
    r = rmpcatch.campaign(tiny, out, jobs=2, progress=progress, plots=False, progress_period_s=0.05)
    assert threads == {threading.get_ident()}  # on the calling thread
    assert (r["total"], r["done"], r["failed"], r["cancelled"]) == (4, 4, 0, False)
    # the CLI's command line, as the CLI records it: what decides the results (not --no-plots)
    assert r["command"] == f"rmpcatch campaign {tiny} --out {out} --jobs 2"
    assert calls and calls[-1][1] is True and calls[-1][0]["done"] == 4 and calls[-1][0]["total"] == 4
    assert all(not final for _, final in calls[:-1])
    assert [p["done"] for p, _ in calls] == sorted(p["done"] for p, _ in calls)
    res = rmpcatch.load_results(out)
    assert len(res["seed"]) == 4 and sorted(set(np.asarray(res["cell"]).tolist())) == ["linear", "random"]
    assert os.path.isfile(os.path.join(out, "summary.md"))
    cli = str(tmp_path / "cli")
    run_cli(rmpcatch_exe, "campaign", tiny, "--out", cli, "--jobs", "1", "--no-plots", "-q")
    assert sorted(table(out)[1:]) == sorted(table(cli)[1:]) and table(out)[0] == table(cli)[0]


class Stop(Exception):
    pass


def test_an_exception_in_progress_cancels_cleanly_and_resume_finishes(tiny, tmp_path):
    out = str(tmp_path / "stopped")

    def stop(p, final):
        raise Stop(f"stop at {p['done']}")

    longer = {"scenario.duration_s": 4.0}  # 4 flights take far longer than the first call's 10 ms
    with pytest.raises(Stop, match="stop at"):
        rmpcatch.campaign(tiny, out, jobs=1, overrides=longer, progress=stop, plots=False, progress_period_s=0.01)
    recorded = len(rmpcatch.load_results(out)["seed"])
    assert recorded < 4 and os.path.isfile(os.path.join(out, "summary.md"))
    r = rmpcatch.campaign(tiny, out, overrides=longer, resume=True, plots=False)
    assert (r["already_done"], r["done"]) == (recorded, 4 - recorded)
    res = rmpcatch.load_results(out)
    assert sorted(zip(np.asarray(res["cell"]).tolist(), res["index"].tolist())) == [
        ("linear", 0), ("linear", 1), ("random", 0), ("random", 1)]


def test_campaign_errors_are_the_clis(tiny, tmp_path, rmpcatch_exe):
    out = str(tmp_path / "once")
    rmpcatch.campaign(tiny, out, plots=False)
    with pytest.raises(RuntimeError) as e:
        rmpcatch.campaign(tiny, out, plots=False)
    # The CLI's text with its advice as Python follows it.
    assert str(e.value) == (f"{out}: results folder is not empty; pass resume=True to continue it or choose another "
                            "out (results are never overwritten)")
    cli = run_cli(rmpcatch_exe, "campaign", tiny, "--out", out, "-q", "--no-plots", check=False)
    assert cli.returncode == 1 and "pass --resume to continue it or choose another --out" in cli.stderr
    with pytest.raises(RuntimeError, match=r"\(the campaign file, overrides or the defaults changed\): refusing to "
                                           r"resume$"):
        rmpcatch.campaign(tiny, out, overrides={"target.speed_mps": 3}, resume=True, plots=False)
    with pytest.raises(rmpcatch.ConfigError) as e:
        rmpcatch.campaign(tiny, str(tmp_path / "x"), overrides={"target.speed_mps": -1})
    cli = run_cli(rmpcatch_exe, "campaign", tiny, "--out", str(tmp_path / "y"), "--set", "target.speed_mps=-1",
                  check=False)
    assert cli.returncode != 0 and cli.stderr.strip() == f"rmpcatch: {e.value}"
    with pytest.raises(rmpcatch.ConfigError, match=r"--jobs: must be in \[1, 256\], got 0"):
        rmpcatch.campaign(tiny, str(tmp_path / "z"), jobs=0)
    with pytest.raises(rmpcatch.ConfigError, match=r"--jobs: must be in \[1, 256\], got 300"):
        rmpcatch.campaign(tiny, str(tmp_path / "z"), jobs=300)
    with pytest.raises(FileNotFoundError, match="no_such.yaml"):
        rmpcatch.campaign(str(tmp_path / "no_such.yaml"), str(tmp_path / "z"))
    with pytest.raises(TypeError, match="progress"):
        rmpcatch.campaign(tiny, str(tmp_path / "z"), progress=3)
    assert not os.path.exists(tmp_path / "x") and not os.path.exists(tmp_path / "z")


def undated(md):
    """The report without its generation time (utcNow, to the second)."""
    text, n = re.subn(r"( at commit \S+ on )\d{4}-\d\d-\d\dT\d\d:\d\d:\d\dZ", r"\1<time>", md)
    assert n == 1, md[:300]
    return text


def test_report_is_the_clis(tmp_path, rmpcatch_exe):
    dirs = [os.path.join(SOURCE_DIR, "docs", "results", d) for d in ("thesis_follow", "thesis_catch")]
    md = rmpcatch.report(dirs)
    assert undated(md) == undated(run_cli(rmpcatch_exe, "report", *dirs).stdout)
    out = str(tmp_path / "RESULTS.md")
    run_cli(rmpcatch_exe, "report", *dirs, "--out", out)
    cli = open(out).read()
    os.remove(out)
    md = rmpcatch.report(dirs, out=out)
    assert md == open(out).read() and undated(md) == undated(cli)
    with pytest.raises(FileNotFoundError, match="no such campaign results folder"):
        rmpcatch.report([str(tmp_path / "none")])


def test_compare_campaigns_example(tmp_path):
    from conftest import import_example
    cmp = import_example("compare_campaigns.py")
    a, b = (os.path.join(SOURCE_DIR, "docs", "results", d) for d in ("thesis_catch", "ours_catch"))
    # The intervals are summary.md's (the C++ wilsonInterval), cell by cell.
    text = open(os.path.join(a, "summary.md")).read()
    rates = cmp.cell_rates(a)
    for cell, (k, n, lo, hi) in rates.items():
        m = re.search(rf"^\| {re.escape(cell)} \|.*?\| {n} \| {k} \| \d+ % \| \[(\d+), (\d+)\] % \|", text, re.M)
        assert m, cell
        assert (round(100 * lo), round(100 * hi)) == (int(m.group(1)), int(m.group(2)))
    out = tmp_path / "fig.png"
    cmp.main([a, b, "--out", str(out)])
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_a_crashing_flight_is_an_error_row_and_a_campaign_error(tiny, tmp_path, monkeypatch):
    out = str(tmp_path / "crash")
    monkeypatch.setenv("RMPCATCH_FAULT_INJECT", "random#1:segv")  # that flight's worker dies (campaign_run.cpp)
    with pytest.raises(rmpcatch.CampaignError, match=r"1 flight ended in error.*random#1: worker killed by signal 11") as e:
        rmpcatch.campaign(tiny, out, jobs=2, plots=False)
    assert (e.value.result["done"], e.value.result["failed"]) == (4, 1)
    res = rmpcatch.load_results(out)
    assert sorted(np.asarray(res["outcome"]).tolist()).count("error") == 1
    monkeypatch.delenv("RMPCATCH_FAULT_INJECT")
    r = rmpcatch.campaign(tiny, out, resume=True, plots=False)
    assert (r["retried"], r["done"], r["failed"]) == (1, 1, 0)


def test_a_rendering_campaign_is_refused_after_a_rendered_flight_here(tiny, tmp_path):
    rmpcatch.Flight(scenario("hover"), overrides={"detector.kind": "rendered"})  # this process may render now
    with pytest.raises(RuntimeError, match="already flown a rendered-detector flight"):
        rmpcatch.campaign(tiny, str(tmp_path / "r"), overrides={"detector.kind": "rendered"})
    assert not os.path.exists(tmp_path / "r")


def test_replay_matches_the_cli_and_reproduces_the_row(tiny, tmp_path, rmpcatch_exe):
    out = str(tmp_path / "c")
    rmpcatch.campaign(tiny, out, jobs=1, plots=False)
    r = rmpcatch.replay(out, "random.1")
    assert r["flight"] == "random.1" and not r["reused"] and not r["hash_differs"] and r["columns_compared"] > 50
    assert r["dir"] == os.path.join(out, "replays", "random.1")
    assert rmpcatch.replay(out, "random.1")["reused"]
    # The CLI's replay of the same flight: the same log, bit for bit.
    run_cli(rmpcatch_exe, "replay", out, "--flight", "random.1", "--out", str(tmp_path / "cli"), "-q")
    for f in ("log.csv", "replay.csv"):
        assert open(os.path.join(r["dir"], f)).read() == open(str(tmp_path / "cli" / f)).read()
    with pytest.raises(rmpcatch.ConfigError, match="CELL.INDEX"):
        rmpcatch.replay(out, "random")
    with pytest.raises(rmpcatch.ConfigError, match="not recorded"):
        rmpcatch.replay(out, "random.5")
