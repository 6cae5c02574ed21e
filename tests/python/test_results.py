"""rmpcatch.load_results: a campaign folder's CSV tables as numpy columns."""

import csv
import math
import os

import numpy as np
import pytest

import rmpcatch
from conftest import SOURCE_DIR, run_cli, scenario


def columns(table):
    if isinstance(table, dict):
        return table
    return {c: table[c].to_numpy() for c in table.columns}


def read_text_table(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    return rows[0], rows[1:]


def test_a_committed_campaign_loads_value_for_value():
    folder = os.path.join(SOURCE_DIR, "docs", "results", "thesis_follow")
    r = columns(rmpcatch.load_results(folder))
    header, rows = read_text_table(os.path.join(folder, "results.csv"))
    assert list(r) == header
    assert all(len(v) == len(rows) for v in r.values())
    col = {name: [row[i] for row in rows] for i, name in enumerate(header)}
    assert r["seed"].dtype == np.uint64 and r["index"].dtype == np.int64 and r["success"].dtype == np.int64
    assert [int(x) for x in r["seed"]] == [int(x) for x in col["seed"]]  # 64-bit seeds, not rounded
    assert list(r["outcome"]) == col["outcome"] and list(r["cell"]) == col["cell"]
    for name in ("mean_distance_m", "time_to_catch_s", "time_catch_s"):
        assert r[name].dtype == np.float64, name
        want = [float(x) if x not in ("", "nan") else math.nan for x in col[name]]
        np.testing.assert_array_equal(r[name], want, err_msg=name)


def test_a_committed_campaign_of_several_pilots_loads_each_pilots_mode_columns():
    folder = os.path.join(SOURCE_DIR, "docs", "results", "interceptor")
    r = columns(rmpcatch.load_results(folder))
    kinds = list(r["pilot.kind"])
    for pilot, modes in (("interceptor", ["no_target", "approach", "final"]), ("pursuit", ["no_target", "standoff", "climb"])):
        rows = [i for i, k in enumerate(kinds) if k == pilot]
        for m in modes:
            col = r["time_in_mode_s." + m]
            assert col.dtype == np.float64, m
            assert not np.isnan(col[rows]).any(), (pilot, m)
    approach = r["time_in_mode_s.approach"]
    assert np.isnan(approach[[i for i, k in enumerate(kinds) if k == "pn"]]).all()  # not pn's mode
    assert "time_catch_s" not in r


@pytest.fixture(scope="module")
def smoke(tmp_path_factory, rmpcatch_exe):
    out = tmp_path_factory.mktemp("campaign") / "smoke"
    run_cli(rmpcatch_exe, "campaign", os.path.join(SOURCE_DIR, "config", "campaigns", "smoke.yaml"),
            "--out", str(out), "--jobs", "1", "-q", "--no-plots")
    return out


def test_a_campaign_row_is_the_flight_run_gives_for_its_seed(smoke):
    r = columns(rmpcatch.load_results(smoke))
    assert len(r["seed"]) == 4 and set(r["outcome"]) == {"followed"}
    # smoke.yaml: follow_linear_2ms, thesis planner, 4 s, analytic; axis target.path.
    for i in range(len(r["seed"])):
        s = rmpcatch.run(scenario("follow_linear_2ms"), seed=int(r["seed"][i]),
                         overrides={"planner.profile": "thesis", "world.profile": "thesis", "scenario.duration_s": 4.0,
                                    "detector.kind": "analytic", "target.path": str(r["target.path"][i])})
        assert s["outcome"] == r["outcome"][i]
        assert s["physics_steps"] == r["physics_steps"][i]
        for name in ("mean_distance_m", "final_distance_m", "sim_time_s"):
            assert float(f"{s[name]:.10g}") == r[name][i], name  # results.csv writes %.10g


def test_series_and_a_truncated_last_line(smoke, tmp_path):
    s = columns(rmpcatch.load_results(smoke, "series.csv"))
    assert s["t_s"].dtype == np.float64 and s["index"].dtype == np.int64 and len(s["t_s"]) > 100
    text = (smoke / "results.csv").read_text()
    (tmp_path / "results.csv").write_text(text + text.splitlines()[1][:20])  # an interrupted append
    assert len(columns(rmpcatch.load_results(tmp_path))["seed"]) == 4


def test_a_folder_without_results_is_file_not_found(tmp_path):
    with pytest.raises(FileNotFoundError, match="results.csv"):
        rmpcatch.load_results(tmp_path)


def test_load_summary_reads_a_flight_folder_and_a_campaign_folder(tmp_path):
    out = tmp_path / "flight"
    r = rmpcatch.run(scenario("catch_linear_2ms"), seed=3, overrides={"detector.kind": "analytic"}, out=out)
    s = rmpcatch.load_summary(out)
    assert s["outcome"] == r["outcome"]
    assert s["seed"] == r["seed"]
    assert s["sim_time_s"] == r["sim_time_s"]
    assert s["config"] == r["config"]
    c = rmpcatch.load_summary(os.path.join(SOURCE_DIR, "docs", "results", "decoys"))
    assert c["campaign"]["name"] == "decoys"
    assert len(c["campaign"]["cells"]) == 30
    with pytest.raises(FileNotFoundError):
        rmpcatch.load_summary(tmp_path)


def test_the_return_types_do_not_depend_on_pandas(tmp_path):
    """With a pandas importable (a stand-in package first on a fresh interpreter's
    path), load_results and run's log are still dicts of numpy arrays, so that
    log["z_m"][-1] means the last value either way."""
    import subprocess
    import sys
    import textwrap
    (tmp_path / "pandas").mkdir()
    (tmp_path / "pandas" / "__init__.py").write_text("class DataFrame(dict):\n    pass\n")
    probe = textwrap.dedent(f"""
        import numpy as np, pandas, rmpcatch
        r = rmpcatch.load_results({os.path.join(SOURCE_DIR, "docs", "results", "thesis_follow")!r})
        log = rmpcatch.run({scenario("hover")!r}, seed=1, overrides={{"scenario.duration_s": 0.5}})["log"]
        assert type(r) is dict and type(log) is dict, (type(r), type(log))
        assert isinstance(r["seed"], np.ndarray) and isinstance(log["z_m"], np.ndarray)
        print(log["z_m"][-1] == log["z_m"][len(log["z_m"]) - 1])
        """)
    path = os.pathsep.join([str(tmp_path)] + [p for p in os.environ.get("PYTHONPATH", "").split(os.pathsep) if p])
    out = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True, timeout=300,
                         env=dict(os.environ, PYTHONPATH=path))
    assert out.returncode == 0, out.stderr
    assert out.stdout.strip() == "True"
