"""Bad input: ConfigError (a ValueError) with the CLI's one-line message naming file and key."""

import os
import subprocess
import sys

import pytest

import rmpcatch
from conftest import SOURCE_DIR, run_cli, scenario
from rmpcatch.env import CatchEnv, VecCatchEnv


def cli_message(exe, *args):
    r = run_cli(exe, "run", *args, "-q", check=False)
    assert r.returncode == 2, r.stderr
    line = r.stderr.strip()
    assert line.startswith("rmpcatch: ") and "\n" not in line
    return line[len("rmpcatch: "):]


def test_config_error_is_a_value_error():
    assert issubclass(rmpcatch.ConfigError, ValueError)
    assert issubclass(rmpcatch.ModelError, ValueError)
    assert issubclass(rmpcatch.SimulationError, RuntimeError)


def test_unknown_override_key_names_the_key_like_the_cli(rmpcatch_exe):
    with pytest.raises(rmpcatch.ConfigError) as e:
        rmpcatch.run(scenario("hover"), overrides={"target.speed_mpz": 3})
    msg = str(e.value)
    assert "target.speed_mpz" in msg and "\n" not in msg
    assert msg == cli_message(rmpcatch_exe, scenario("hover"), "--set", "target.speed_mpz=3")


@pytest.mark.parametrize("text,key,value", [
    ("target:\n  sped_mps: 2.0\n", "target.sped_mps", "sped_mps"),  # not a key
    ("target:\n  speed_mps: -1.0\n", "target.speed_mps", "-1"),     # out of range
])
def test_bad_scenario_file_names_file_and_key_like_the_cli(tmp_path, rmpcatch_exe, text, key, value):
    bad = tmp_path / "bad.yaml"
    bad.write_text(text)
    for load in (rmpcatch.run, rmpcatch.Flight):
        with pytest.raises(rmpcatch.ConfigError) as e:
            load(bad)
        msg = str(e.value)
        assert str(bad) in msg and key in msg and value in msg
        assert msg == cli_message(rmpcatch_exe, str(bad))


def test_override_out_of_range_names_the_key():
    with pytest.raises(rmpcatch.ConfigError, match=r"target\.speed_mps.*-1"):
        rmpcatch.Flight(scenario("hover"), overrides={"target.speed_mps": -1.0})


def test_missing_scenario_file_is_a_config_error(tmp_path):
    with pytest.raises(rmpcatch.ConfigError, match="nothing_here.yaml"):
        rmpcatch.run(tmp_path / "nothing_here.yaml")


def test_unconvertible_override_value_is_a_type_error():
    with pytest.raises(TypeError, match="override value"):
        rmpcatch.run(scenario("hover"), overrides={"scenario.duration_s": object()})
    with pytest.raises(ValueError, match="seed"):
        rmpcatch.run(scenario("hover"), seed=-3)


def test_a_directory_is_not_a_scenario_for_any_python_caller(rmpcatch_exe):
    # A directory reads as empty text, which would silently fly the embedded
    # demo; the loader refuses it for every caller, as the CLI does.
    folder = os.path.join(SOURCE_DIR, "config", "scenarios")
    want = f"{folder}: not a file (a directory)"
    for load in (rmpcatch.run, rmpcatch.Flight, CatchEnv, lambda p: VecCatchEnv(1, scenario=p)):
        with pytest.raises(rmpcatch.ConfigError) as e:
            load(folder)
        assert str(e.value) == want
    assert run_cli(rmpcatch_exe, "run", folder, "-q", check=False).returncode == 2


def test_a_fifo_is_not_a_scenario_and_is_refused_without_waiting_for_a_writer(tmp_path):
    fifo = str(tmp_path / "scenario.yaml")
    os.mkfifo(fifo)
    code = ("import rmpcatch, sys\n"
            "try:\n    rmpcatch.Flight(sys.argv[1])\n"
            "except rmpcatch.ConfigError as e:\n    print(e)\n")
    r = subprocess.run([sys.executable, "-c", code, fifo], capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    assert r.stdout.strip() == f"{fifo}: not a file (a FIFO)"


def test_an_empty_path_is_refused_not_taken_as_the_default_or_as_no_output(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    for load in (rmpcatch.run, rmpcatch.Flight, CatchEnv, lambda p: VecCatchEnv(1, scenario=p)):
        with pytest.raises(rmpcatch.ConfigError, match=r"^scenario: an empty path"):
            load("")
    with pytest.raises(rmpcatch.ConfigError, match=r"^out: an empty path"):
        rmpcatch.run(scenario("hover"), overrides={"scenario.duration_s": 0.1}, out="")
    with pytest.raises(rmpcatch.ConfigError, match=r"^out: an empty path .*\(None: renders/campaign-<name>\)$"):
        rmpcatch.campaign(os.path.join(SOURCE_DIR, "config", "campaigns", "smoke.yaml"), out="", plots=False)
    with pytest.raises(rmpcatch.ConfigError, match=r"^out: an empty path"):
        rmpcatch.report(os.path.join(SOURCE_DIR, "docs", "results", "thesis_follow"), out="")
    assert os.listdir(tmp_path) == []


def test_a_directory_is_not_a_campaign_file_like_the_cli(tmp_path, rmpcatch_exe):
    folder = os.path.join(SOURCE_DIR, "config", "campaigns")
    with pytest.raises(rmpcatch.ConfigError) as e:
        rmpcatch.campaign(folder, str(tmp_path / "out"))
    assert str(e.value) == f"{folder}: not a file (a directory)"
    assert not (tmp_path / "out").exists()
    r = run_cli(rmpcatch_exe, "campaign", folder, "--out", str(tmp_path / "out"), "-q", check=False)
    assert r.returncode == 2 and not (tmp_path / "out").exists()
