"""pilot.kind python (pilot.python: module:Class) in campaigns and runs (docs/PYTHON.md "Python pilots in campaigns")."""

import csv
import os
import subprocess
import sys

import numpy as np
import pytest

import rmpcatch

from conftest import EXAMPLES, SOURCE_DIR, run_cli, scenario

# The pilots, a module on sys.path: Chase follows 4 m under the target's estimate
# (a plain PD, deterministic); Fussy raises in reset() when the carrier starts
# above 10.5 m, unless FUSSY_OK is set in the environment (the workers inherit
# it); Once refuses a second flight, so it shows each flight has a fresh object.
PILOTS = '''
import os


class Chase:
    def __init__(self):
        self.flights = 0

    def reset(self, setup):
        self.flights += 1
        self.start = list(setup["start"].position)

    def plan(self, t, carrier, detection, estimate):
        p, v = carrier.position, carrier.velocity
        if estimate is None or not estimate.valid:
            return [-2.0 * x for x in v]
        aim = estimate.position - [0.0, 0.0, 4.0]
        return list(1.5 * (aim - p) + 1.2 * (estimate.velocity - v))


class Fussy(Chase):
    def reset(self, setup):
        super().reset(setup)
        if self.start[2] > 10.5 and not os.environ.get("FUSSY_OK"):
            raise ValueError("no flights above 10.5 m\\n(second line)")


class Once(Chase):
    def reset(self, setup):
        super().reset(setup)
        if self.flights > 1:
            raise RuntimeError("this object flew before")


class NoPlan:
    pass
'''

CAMPAIGN = """\
name: pypilot
description: "Python pilots by import path (tests/python/test_python_pilot_campaign.py)."
scenario: {scenario}
seed: 11
seeds_per_cell: {seeds}
success: followed
set:
  planner.switches.catching_enabled: false
  scenario.duration_s: 1.5
  detector.kind: analytic
  pilot.kind: python
  pilot.python: "{pilot}"
cells:
  - {{name: low, set: {{carrier.start: [0.0, 0.0, 10.0]}}}}
  - {{name: high, set: {{carrier.start: [0.0, 0.0, 11.0]}}}}
"""


@pytest.fixture(scope="module")
def pilots_dir(tmp_path_factory):
    d = tmp_path_factory.mktemp("pilots")
    (d / "tpilots.py").write_text(PILOTS)
    sys.path.insert(0, str(d))
    yield str(d)
    sys.path.remove(str(d))


def write_campaign(tmp_path, pilot="tpilots:Chase", seeds=3, name="c.yaml"):
    path = tmp_path / name
    path.write_text(CAMPAIGN.format(scenario=scenario("follow_linear_2ms"), seeds=seeds, pilot=pilot))
    return str(path)


def rows(folder):
    """results.csv as {(cell, index): the row's fields without the wall-clock column}."""
    with open(os.path.join(folder, "results.csv"), newline="") as f:
        table = list(csv.reader(f))
    header = table[0]
    wall, cell, index = (header.index(k) for k in ("wall_time_s", "cell", "index"))
    out = {}
    for f in table[1:]:
        key = (f[cell], int(f[index]))
        assert key not in out, f"flight {key} recorded twice"
        out[key] = [x for j, x in enumerate(f) if j != wall]
    return out


def test_python_pilot_campaign_is_the_same_whatever_the_job_count(pilots_dir, tmp_path):
    camp = write_campaign(tmp_path)
    one = rmpcatch.campaign(camp, str(tmp_path / "j1"), jobs=1, plots=False)
    two = rmpcatch.campaign(camp, str(tmp_path / "j2"), jobs=2, plots=False)
    assert (one["done"], one["failed"], two["done"], two["failed"]) == (6, 0, 6, 0)
    a, b = rows(str(tmp_path / "j1")), rows(str(tmp_path / "j2"))
    assert len(a) == 6 and a == b  # bit for bit, every number as text
    r = rmpcatch.load_results(str(tmp_path / "j1"))
    assert set(r["outcome"]) == {"followed"} and np.all(r["success"] == 1)
    info = rmpcatch.load_summary(str(tmp_path / "j1"))
    assert info["campaign"]["cells"][0]["name"] == "low"


def test_each_flight_gets_a_fresh_pilot(pilots_dir, tmp_path):
    # One worker flies all six flights: Once raises if an object flies twice.
    r = rmpcatch.campaign(write_campaign(tmp_path, "tpilots:Once"), str(tmp_path / "o"), jobs=1, plots=False)
    assert (r["done"], r["failed"]) == (6, 0)


def test_a_campaign_row_is_the_flight_rmpcatch_run_flies(pilots_dir, tmp_path):
    out = str(tmp_path / "c")
    rmpcatch.campaign(write_campaign(tmp_path, seeds=1), out, jobs=1, plots=False)
    r = rmpcatch.load_results(out)
    i = list(r["cell"]).index("high")
    s = rmpcatch.run(scenario("follow_linear_2ms"), seed=int(r["seed"][i]), overrides={
        "planner.switches.catching_enabled": False, "scenario.duration_s": 1.5, "detector.kind": "analytic",
        "pilot.kind": "python", "pilot.python": "tpilots:Chase", "carrier.start": [0.0, 0.0, 11.0]},
        out=str(tmp_path / "run"))
    assert s["pilot"] == "python" and s["outcome"] == r["outcome"][i]
    for key in ("mean_pixel_error_px", "final_distance_m", "mean_distance_m"):  # results.csv: 10 significant digits
        assert float(f"{s[key]:.10g}") == r[key][i], key
    assert os.path.isfile(str(tmp_path / "run" / "summary.json"))


def test_a_raising_pilot_costs_its_flights_and_resume_flies_them_again(pilots_dir, tmp_path, monkeypatch):
    camp, out = write_campaign(tmp_path, "tpilots:Fussy", seeds=2), str(tmp_path / "f")
    monkeypatch.delenv("FUSSY_OK", raising=False)
    with pytest.raises(rmpcatch.CampaignError, match=r"2 flights ended in error") as e:
        rmpcatch.campaign(camp, out, jobs=2, plots=False)
    assert e.value.result["done"] == 4 and e.value.result["failed"] == 2
    first = e.value.result["first_error"]
    assert first.startswith("high#") and "python pilot tpilots:Fussy: reset() raised ValueError: no flights above 10.5 m" \
        in first and "\n" not in first
    r = rmpcatch.load_results(out)
    assert sorted(r["outcome"]) == ["error", "error", "followed", "followed"]
    assert all("ValueError" in m for m, o in zip(r["error"], r["outcome"]) if o == "error")
    low = {k: v for k, v in rows(out).items() if k[0] == "low"}
    monkeypatch.setenv("FUSSY_OK", "1")
    again = rmpcatch.campaign(camp, out, jobs=2, resume=True, plots=False)
    assert (again["retried"], again["done"], again["failed"], again["already_done"]) == (2, 2, 0, 2)
    after = rows(out)
    assert len(after) == 4 and {k: v for k, v in after.items() if k[0] == "low"} == low
    assert set(rmpcatch.load_results(out)["outcome"]) == {"followed"}


@pytest.mark.parametrize("path, message", [
    ("no_such_module_xyz:Chase", r"pilot\.python: cannot import module 'no_such_module_xyz' of 'no_such_module_xyz:Chase'"),
    ("tpilots:Nope", r"pilot\.python: module 'tpilots' has no 'Nope'"),
    ("tpilots:NoPlan", r"pilot\.python: 'tpilots:NoPlan' makes an object without a plan"),
    ("tpilots", r"pilot\.python: 'tpilots' is not an import path module:Class"),
    ("tpilots:Chase()", r"pilot\.python: 'tpilots:Chase\(\)' is not an import path"),
])
def test_a_bad_import_path_is_one_line_naming_the_key_and_nothing_is_written(pilots_dir, tmp_path, path, message):
    out = tmp_path / "bad"
    with pytest.raises(rmpcatch.ConfigError, match=message) as e:
        rmpcatch.campaign(write_campaign(tmp_path, path), str(out), plots=False)
    assert "\n" not in str(e.value) and "c.yaml" in str(e.value)
    assert not out.exists()
    with pytest.raises(rmpcatch.ConfigError, match=message):
        rmpcatch.run(scenario("follow_linear_2ms"), overrides={"pilot.kind": "python", "pilot.python": path})


def test_the_keys_go_together():
    with pytest.raises(rmpcatch.ConfigError, match=r"pilot\.kind: python needs pilot\.python"):
        rmpcatch.run(scenario("follow_linear_2ms"), overrides={"pilot.kind": "python"})
    with pytest.raises(rmpcatch.ConfigError, match=r"pilot\.python: set only with pilot\.kind python"):
        rmpcatch.run(scenario("follow_linear_2ms"), overrides={"pilot.python": "a:B"})


def test_the_cli_refuses_python_pilots_in_one_line_saying_where_they_fly(pilots_dir, tmp_path, rmpcatch_exe):
    out = tmp_path / "cli"
    r = run_cli(rmpcatch_exe, "campaign", write_campaign(tmp_path), "--out", str(out), check=False)
    assert r.returncode != 0 and not out.exists()
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1, r.stderr
    assert "pilot.kind: python" in lines[0] and "tpilots:Chase" in lines[0] and "python3 -m rmpcatch" in lines[0]
    r = run_cli(rmpcatch_exe, "run", scenario("follow_linear_2ms"), "--set", "pilot.kind=python",
                "--set", "pilot.python=tpilots:Chase", "--out", str(tmp_path / "run"), check=False)
    assert r.returncode != 0 and len(r.stderr.strip().splitlines()) == 1 and "python3 -m rmpcatch" in r.stderr
    assert not (tmp_path / "run" / "summary.json").exists()


def test_python_m_rmpcatch_flies_what_the_function_flies(pilots_dir, tmp_path):
    camp = write_campaign(tmp_path, seeds=1)
    rmpcatch.campaign(camp, str(tmp_path / "fn"), jobs=1, plots=False)
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join([os.path.dirname(os.path.dirname(rmpcatch.__file__)), pilots_dir])
    r = subprocess.run([sys.executable, "-m", "rmpcatch", "campaign", camp, "--out", str(tmp_path / "m"), "-j", "2",
                        "--no-plots"], capture_output=True, text=True, env=env, timeout=300)
    assert r.returncode == 0, r.stderr
    assert "campaign pypilot: 2 flights flown, 2 successes, 0 in error" in r.stdout
    assert rows(str(tmp_path / "m")) == rows(str(tmp_path / "fn"))
    bad = subprocess.run([sys.executable, "-m", "rmpcatch", "campaign", write_campaign(tmp_path, "tpilots:Nope", name="b.yaml"),
                          "--out", str(tmp_path / "b")], capture_output=True, text=True, env=env, timeout=300)
    assert bad.returncode == 2 and bad.stderr.count("\n") == 1 and "pilot.python" in bad.stderr


def test_the_example_campaign_flies_the_python_pn_pilot(tmp_path):
    env = dict(os.environ)
    env["PYTHONPATH"] = os.path.dirname(os.path.dirname(rmpcatch.__file__))
    r = subprocess.run([sys.executable, os.path.join(EXAMPLES, "campaign_python_pilot.py"), "--out",
                        str(tmp_path / "ex"), "--jobs", "2"], capture_output=True, text=True, env=env, timeout=600)
    assert r.returncode == 0, r.stderr
    lines = r.stdout.splitlines()
    assert [l.split(":")[0] for l in lines] == ["cpp_pn", "python_pn"], r.stdout
    assert all(l.endswith("/4 caught") for l in lines)
