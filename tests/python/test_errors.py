"""Bad input: ConfigError (a ValueError) with the CLI's one-line message naming file and key."""

import pytest

import rmpcatch
from conftest import run_cli, scenario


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
