"""scripts/recorded_campaign.py: the development set's protocol over any recordings (docs/CAMPAIGNS.md "Your own recordings")."""

import csv
import os
import subprocess
import sys

from conftest import SOURCE_DIR, run_cli

SCRIPT = os.path.join(SOURCE_DIR, "scripts", "recorded_campaign.py")
TEMPLATE = os.path.join(SOURCE_DIR, "config", "campaigns", "recorded_ambush.yaml")
DEV = [f"fwd{n}=data/trajectories/uzh_fpv_indoor_forward_{n}.csv" for n in (3, 5, 6)]


def run(*args, cwd=SOURCE_DIR):
    return subprocess.run([sys.executable, SCRIPT, *args], capture_output=True, text=True, cwd=cwd, timeout=60)


def section(lines, start, end):
    """The lines from the top-level key `start` up to (not including) the top-level key `end`."""
    i = lines.index(start)
    j = lines.index(end, i + 1) if end else len(lines)
    return lines[i:j]


def test_the_development_set_gives_the_committed_campaigns_cells_and_settings(tmp_path):
    out = tmp_path / "again.yaml"
    r = run("--seed", "9507", "--name", "recorded_ambush", "--out", str(out), *DEV)
    assert r.returncode == 0, r.stderr
    assert r.stdout.strip() == f"{out}: 78 cells from 3 recording(s)"
    new = out.read_text().splitlines()
    old = open(TEMPLATE).read().splitlines()
    # Every start, height and speed label as written by hand for the committed campaign.
    assert section(new, "cells:", "plots:") == section(old, "cells:", "plots:")
    # The settings, axes, plots, seed and name are the template's.
    assert section(new, "seed: 9507", "cells:") == section(old, "seed: 9507", "cells:")
    assert section(new, "plots:", None) == section(old, "plots:", None)
    assert "name: recorded_ambush" in new
    # The scenario is the template's file, named from where the campaign is written.
    scen = [x for x in new if x.startswith("scenario: ")]
    assert scen == ["scenario: " + os.path.join(SOURCE_DIR, "config", "scenarios", "catch_stationary.yaml")]


def test_a_campaign_for_another_recording_flies(tmp_path, rmpcatch_exe):
    rec = tmp_path / "hall.csv"
    rows = list(csv.reader(open(os.path.join(SOURCE_DIR, "data", "trajectories", "uzh_fpv_indoor_forward_5.csv"))))
    # Another flight: the same samples shifted, without the attitude columns, 13 s long.
    with open(rec, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["timestamp", "tx", "ty", "tz"])
        for r in rows[1:131]:
            w.writerow([float(r[0]) - 1e9, float(r[1]) + 3.0, float(r[2]), float(r[3]) + 1.0])
    out = tmp_path / "held_out.yaml"
    r = run("--seed", "4242", "--heights", "8", "--out", str(out), str(rec), cwd=str(tmp_path))
    assert r.returncode == 0, r.stderr
    text = out.read_text()
    assert "name: held_out" in text and "seed: 4242" in text and "(hall)" in text
    # the template's charts, on a start and a height this recording has (t10 and h6 it has not)
    assert '  successes: ["*_t00_*_yaw0_*"]' in text and '  pixel_error: ["*_t00_h8_yaw0_*"]' in text
    # starts 0, 2 and 4 s (the 13 s recording leaves 8 s until 5 s), one height
    assert [x.split(",")[0].split("name: ")[1] for x in text.splitlines() if x.startswith("  - {name:")] == [
        "hall_t00_h8", "hall_t02_h8", "hall_t04_h8"]
    res = tmp_path / "res"
    run_cli(rmpcatch_exe, "campaign", str(out), "--shard", "1/8", "--out", str(res), "-q", "--no-plots", "--no-html")
    got = list(csv.DictReader(open(res / "results.csv")))
    # 3 cells x 4 yaws x 3 pilots x 2 seeds = 72 flights, every 8th
    assert len(got) == 9 and all(g["error"] == "" for g in got), got
    assert {g["target.recorded.file"] for g in got} == {str(rec)}


def test_bad_input_is_one_line_naming_the_file_and_line_and_nothing_is_written(tmp_path):
    bad = tmp_path / "bad.csv"
    bad.write_text("timestamp,tx,ty,tz\n0,0,0,0\n1,1,0,0\n1,2,0,0\n")
    good = os.path.join(SOURCE_DIR, "data", "trajectories", "uzh_fpv_indoor_forward_5.csv")
    out = tmp_path / "x.yaml"
    cases = [
        ([str(bad)], f"{bad}: line 4: time 1.0 does not increase"),
        ([str(tmp_path / "none.csv")], f"{tmp_path / 'none.csv'}: cannot read"),
        (["--columns", "t,x,y,z", str(bad)], f"{bad}: line 1: missing column(s) t,x,y,z"),
        ([f"Hall={bad}"], "label 'Hall' must be a lower-case identifier"),
        ([f"a={good}", f"a={good}"], "label 'a' given twice"),
        (["--every-s", "0", str(bad)], "--every-s: must be > 0, got 0.0"),
    ]
    for args, message in cases:
        r = run("--seed", "1", "--out", str(out), *args)
        assert r.returncode == 2, (args, r.stdout, r.stderr)
        assert len(r.stderr.strip().splitlines()) == 1 and message in r.stderr, (args, r.stderr)
        assert not out.exists()
    short = tmp_path / "short.csv"
    short.write_text("timestamp,tx,ty,tz\n0,0,0,0\n5,1,0,0\n")
    r = run("--seed", "1", "--out", str(out), str(short))
    assert r.returncode == 2 and "5.00 s long, shorter than --min-remaining-s 8.0" in r.stderr
    assert list(tmp_path.glob("*.part")) == [] and not out.exists()


def test_an_existing_campaign_is_never_overwritten(tmp_path):
    out = tmp_path / "mine.yaml"
    out.write_text("name: mine\n")
    r = run("--seed", "1", "--out", str(out), DEV[1])
    assert r.returncode == 2 and "exists" in r.stderr
    assert out.read_text() == "name: mine\n"
