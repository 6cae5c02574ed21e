"""rmpcatch.run: the same flight, summary and log as `rmpcatch run`, bit for bit."""

import csv
import json
import os

import numpy as np
import pytest

import rmpcatch
from conftest import ANALYTIC, WALL_FIELDS, run_cli, scenario


def without_wall(summary):
    return {k: v for k, v in summary.items() if k not in WALL_FIELDS and k != "log"}


def read_log_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    header, body = rows[0], rows[1:]
    return {name: np.array([float(r[i]) for r in body]) for i, name in enumerate(header)}


def log_columns(log):
    """The log as {column: array}, whether it came back as a dict or a DataFrame."""
    if isinstance(log, dict):
        return log
    return {c: log[c].to_numpy() for c in log.columns}


CASES = [
    # (scenario file or None = the embedded default, seed, overrides)
    ("catch_linear_2ms", 3, dict(ANALYTIC)),
    ("follow_random_4ms", 11, {**ANALYTIC, "scenario.duration_s": 8.0, "pilot.kind": "pn"}),
    # The default scenario with its rendered detector, cut short.
    (None, 5, {"scenario.duration_s": 1.5}),
]


@pytest.mark.parametrize("name,seed,overrides", CASES)
def test_run_matches_cli_for_the_same_seed(tmp_path, rmpcatch_exe, name, seed, overrides):
    path = scenario(name) if name else None
    cli_dir, py_dir = tmp_path / "cli", tmp_path / "py"
    args = ["run"] + ([path] if path else []) + ["--seed", str(seed), "--out", str(cli_dir), "-q"]
    for k, v in overrides.items():
        args += ["--set", f"{k}={v}"]
    run_cli(rmpcatch_exe, *args)
    result = rmpcatch.run(path, seed=seed, overrides=overrides, out=py_dir)

    with open(cli_dir / "summary.json") as f:
        cli_summary = json.load(f)
    with open(py_dir / "summary.json") as f:
        py_summary = json.load(f)
    # Files: identical but for wall-clock fields.
    assert without_wall(py_summary) == without_wall(cli_summary)
    assert (py_dir / "log.csv").read_bytes() == (cli_dir / "log.csv").read_bytes()
    # Returned values: summary.json's content and log.csv's columns.
    assert without_wall(result) == without_wall(cli_summary)
    assert set(WALL_FIELDS) <= set(result)
    cli_log, log = read_log_csv(cli_dir / "log.csv"), log_columns(result["log"])
    assert list(log) == list(cli_log)
    for c in cli_log:
        np.testing.assert_array_equal(log[c], cli_log[c], err_msg=c)
    assert result["seed"] == seed


def test_run_without_out_writes_nothing_and_returns_the_log(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    r = rmpcatch.run(scenario("hover"), overrides={"scenario.duration_s": 2.0})
    assert os.listdir(tmp_path) == []
    assert r["outcome"] == "followed" and r["pilot"] == "hover"
    log = log_columns(r["log"])
    t = log["t_s"]
    assert t.dtype == np.float64 and t.ndim == 1
    assert len(t) == 200  # 100 Hz for 2 s
    np.testing.assert_allclose(np.diff(t), 0.01, atol=1e-9)
    assert all(len(v) == len(t) for v in log.values())
    np.testing.assert_allclose(log["z_m"], 10.0, atol=0.05)  # hovers at the start


def test_overrides_and_seed_reach_the_resolved_config():
    r = rmpcatch.run(scenario("hover"), seed=7,
                     overrides={"scenario.duration_s": 0.5, "carrier.start": [1, 2, 12.5], "target.speed_mps": 3})
    assert r["seed"] == 7
    cfg = r["config"]
    assert cfg["scenario"]["seed"] == 7
    assert cfg["carrier"]["start"] == [1, 2, 12.5]
    assert cfg["target"]["speed_mps"] == 3
    np.testing.assert_allclose(log_columns(r["log"])["x_m"][0], 1.0, atol=1e-9)


def test_out_never_replaces_an_existing_flight(tmp_path):
    out = tmp_path / "flight"
    rmpcatch.run(scenario("hover"), overrides={"scenario.duration_s": 0.5}, out=out)
    before = (out / "summary.json").read_bytes()
    with pytest.raises(RuntimeError, match="summary.json"):
        rmpcatch.run(scenario("hover"), overrides={"scenario.duration_s": 1.0}, out=out)
    assert (out / "summary.json").read_bytes() == before


def test_the_existing_flight_error_says_what_to_do_in_python_not_pass_force(tmp_path, rmpcatch_exe):
    out = tmp_path / "flight"
    rmpcatch.run(scenario("hover"), overrides={"scenario.duration_s": 0.2}, out=out)
    with pytest.raises(RuntimeError) as e:
        rmpcatch.run(scenario("hover"), overrides={"scenario.duration_s": 0.2}, out=out)
    assert type(e.value) is RuntimeError
    assert str(e.value) == (f"{out}: already holds a flight (summary.json); choose another out folder (from Python a "
                            "flight is never replaced: remove the folder to fly there again)")
    # The CLI keeps its own advice.
    cli = run_cli(rmpcatch_exe, "run", scenario("hover"), "--set", "scenario.duration_s=0.2", "--out", str(out), "-q",
                  check=False)
    assert cli.returncode == 1 and "pass --force" in cli.stderr
