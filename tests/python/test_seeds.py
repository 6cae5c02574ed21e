"""Seeds from Python follow YAML's scenario.seed rule (one C++ parser): exactly an
unsigned 64-bit integer, or a ValueError (range) / TypeError (type) naming the
seed and the range; seeds come back exact (int, uint64 arrays), never float."""

import os

import numpy as np
import pytest

import rmpcatch
from conftest import ANALYTIC, scenario
from rmpcatch.env import CatchEnv, VecCatchEnv, next_episode_seed

HOVER = scenario("hover")
SHORT = {**ANALYTIC, "scenario.duration_s": 0.05}
RULE = "must be an integer in [0, 18446744073709551615]"
BIG = np.uint64(2**63 + 5)


@pytest.fixture(scope="module")
def objects():
    return {"flight": rmpcatch.Flight(HOVER, overrides=SHORT), "env": CatchEnv(HOVER, overrides=ANALYTIC),
            "vec": VecCatchEnv(2, scenario=HOVER, overrides=ANALYTIC, threads=1)}


ENTRIES = {
    # name in the error -> how a seed reaches it
    "rmpcatch.run": lambda o, s: rmpcatch.run(HOVER, seed=s, overrides=SHORT),
    "Flight": lambda o, s: rmpcatch.Flight(HOVER, seed=s, overrides=SHORT),
    "Flight.reset": lambda o, s: o["flight"].reset(s),
    "CatchEnv.reset": lambda o, s: o["env"].reset(seed=s),
    "VecCatchEnv.reset": lambda o, s: o["vec"].reset(seed=s),
    "next_episode_seed": lambda o, s: next_episode_seed(s),
}


@pytest.mark.parametrize("where", list(ENTRIES))
@pytest.mark.parametrize("value,text", [(-1, "-1"), (2**64, "18446744073709551616"), (np.int64(-3), "-3")])
def test_a_seed_out_of_range_is_a_value_error_naming_seed_and_range(objects, where, value, text):
    with pytest.raises(ValueError) as e:
        ENTRIES[where](objects, value)
    assert str(e.value) == f"{where}: seed: {RULE}, got '{text}'"
    assert isinstance(e.value, rmpcatch.ConfigError)


@pytest.mark.parametrize("where", list(ENTRIES))
@pytest.mark.parametrize("value", [True, np.bool_(True), 1.5, np.float64(7.0), "7", b"7", 7j])
def test_a_seed_that_is_not_an_integer_is_a_type_error_naming_seed_and_range(objects, where, value):
    with pytest.raises(TypeError) as e:
        ENTRIES[where](objects, value)
    assert str(e.value).startswith(f"{where}: seed: {RULE}, got {value!r} (")


def test_a_seed_list_names_the_entry(objects):
    with pytest.raises(ValueError, match=r"^VecCatchEnv\.reset: seed\[1\]: must be an integer in "):
        objects["vec"].reset(seed=[3, -1])
    with pytest.raises(TypeError, match=r"^VecCatchEnv\.reset: seed\[0\]: "):
        objects["vec"].reset(seed=np.array([1.0, 2.0]))


def test_the_range_error_is_the_yaml_rule_for_scenario_seed(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("scenario:\n  seed: -1\n")
    with pytest.raises(rmpcatch.ConfigError) as from_yaml:
        rmpcatch.run(bad)
    with pytest.raises(rmpcatch.ConfigError) as from_python:
        rmpcatch.run(HOVER, seed=-1)
    assert str(from_yaml.value) == f"{bad}: scenario.seed: {RULE}, got '-1'"
    assert str(from_python.value).split(": ", 2)[2] == str(from_yaml.value).split(": ", 2)[2]


@pytest.mark.parametrize("seed", [BIG, 2**64 - 1, 0])
def test_64_bit_seeds_come_back_exact_from_every_entry(objects, seed):
    s = int(seed)
    r = rmpcatch.run(HOVER, seed=seed, overrides=SHORT)
    assert type(r["seed"]) is int and r["seed"] == s
    f = rmpcatch.Flight(HOVER, seed=seed, overrides=SHORT)
    assert f.seed == s  # before the first step: the seed it will fly
    f.run()
    assert f.seed == s and f.summary()["seed"] == s
    objects["flight"].reset(seed)
    assert objects["flight"].seed == s
    _, info = objects["env"].reset(seed=seed)
    # numpy.uint64 (exact; Gymnasium's SyncVectorEnv batches it as uint64, where an int >= 2^63 overflowed)
    assert type(info["seed"]) is np.uint64 and int(info["seed"]) == s
    _, info = objects["vec"].reset(seed=seed)
    assert info["seed"].dtype == np.uint64 and [int(x) for x in info["seed"]] == [s, (s + 1) % 2**64]
    _, info = objects["vec"].reset(seed=np.array([seed, 7], dtype=np.uint64))
    assert [int(x) for x in info["seed"]] == [s, 7]
    n = next_episode_seed(seed)
    assert type(n) is int and n == next_episode_seed(s)


def test_a_results_seed_column_is_uint64_for_small_seeds_too_and_never_float(tmp_path):
    (tmp_path / "a").mkdir()
    (tmp_path / "a" / "results.csv").write_text("index,seed,outcome\n0,3,caught\n1,18446744073709551615,lost\n")
    r = rmpcatch.load_results(tmp_path / "a")
    cols = r if isinstance(r, dict) else {c: r[c].to_numpy() for c in r.columns}
    assert cols["seed"].dtype == np.uint64 and [int(x) for x in cols["seed"]] == [3, 2**64 - 1]
    (tmp_path / "b").mkdir()
    (tmp_path / "b" / "results.csv").write_text("index,seed,outcome\n0,3,caught\n1,4,lost\n")
    r = rmpcatch.load_results(tmp_path / "b")
    cols = r if isinstance(r, dict) else {c: r[c].to_numpy() for c in r.columns}
    assert cols["seed"].dtype == np.uint64 and list(cols["index"]) == [0, 1]
    (tmp_path / "c").mkdir()
    (tmp_path / "c" / "results.csv").write_text("index,seed,outcome\n0,9007199254740993,caught\n1,,lost\n")
    r = rmpcatch.load_results(tmp_path / "c")
    cols = r if isinstance(r, dict) else {c: r[c].to_numpy() for c in r.columns}
    assert cols["seed"].dtype.kind in "UO" and list(cols["seed"]) == ["9007199254740993", ""]  # text, not rounded
