"""The learned pilot (pilot.kind: learned; docs/PILOTS.md "learned") against the
env it was trained on and the trainer:

- its C++ network gives the torch model's action for the same observation
  (the committed policy's recorded observations; with torch importable, also
  the torch model rebuilt from the file on fresh observations);
- a flight with pilot.kind learned is CatchEnv stepped by the same policy,
  bit for bit: the same observation (one function, taken at the same moment)
  and the same action mapping and hold;
- `rmpcatch run` with it is deterministic; bad weights are one-line errors;
- examples/python/train_ppo.py runs (a few iterations, with the warm start by
  imitation and without it) and writes a policy the C++ pilot reads; its
  scripted expert (the warm start's teacher) catches on tuning seeds.
"""

import json
import os
import subprocess
import sys

import numpy as np
import pytest

import rmpcatch
from rmpcatch.env import CatchEnv

from conftest import ANALYTIC, SOURCE_DIR, example_path, run_cli, scenario

POLICY = os.path.join(SOURCE_DIR, "data", "policies", "catch_linear_2ms.json")
LINEAR = scenario("catch_linear_2ms")
LEARNED = {**ANALYTIC, "pilot.kind": "learned", "pilot.learned.weights": POLICY}


def torch_or_skip():
    return pytest.importorskip("torch", reason="torch is not importable (Debian: apt-get install python3-torch; "
                                               "scripts/setup.sh installs it)")


def test_the_cpp_policy_gives_the_recorded_torch_actions():
    p = rmpcatch.LearnedPolicy(POLICY)
    assert p.action_rate_hz == 10
    assert len(p.checks) >= 8
    for obs, action in p.checks:
        np.testing.assert_allclose(p.act(obs), action, rtol=0, atol=1e-9)


def test_the_cpp_policy_equals_the_torch_model_rebuilt_from_the_file():
    torch = torch_or_skip()
    doc = json.load(open(POLICY))
    off = torch.tensor(doc["input_offset"], dtype=torch.float64)
    scale = torch.tensor(doc["input_scale"], dtype=torch.float64)
    mods = []
    for layer in doc["layers"]:
        lin = torch.nn.Linear(len(layer["weight"][0]), len(layer["weight"])).double()
        with torch.no_grad():
            lin.weight.copy_(torch.tensor(layer["weight"], dtype=torch.float64))
            lin.bias.copy_(torch.tensor(layer["bias"], dtype=torch.float64))
        mods.append(lin)
        if layer["activation"] == "tanh":
            mods.append(torch.nn.Tanh())
    net = torch.nn.Sequential(*mods)
    p = rmpcatch.LearnedPolicy(POLICY)
    # Observations an episode gives (the env's own), not only the recorded ones.
    env = CatchEnv(LINEAR, overrides=ANALYTIC, action_rate_hz=10, normalize_actions=True)
    obs, _ = env.reset(seed=1001)
    seen = [obs]
    for _ in range(30):
        obs, _, term, trunc, _ = env.step(p.act(obs))
        seen.append(obs)
        if term or trunc:
            break
    x = torch.tensor(np.array(seen), dtype=torch.float64)
    with torch.no_grad():
        ref = net((x - off) * scale).numpy()
    got = np.array([p.act(o) for o in seen])
    np.testing.assert_allclose(got, ref, rtol=0, atol=1e-9)
    # float32, as the policy was trained: equal to float tolerance.
    with torch.no_grad():
        ref32 = net.float()(((x - off) * scale).float()).double().numpy()
    np.testing.assert_allclose(got, ref32, rtol=0, atol=1e-4)


@pytest.mark.parametrize("seed", [1003, 1004])
def test_a_learned_flight_is_the_env_stepped_by_the_same_policy_bit_for_bit(seed):
    p = rmpcatch.LearnedPolicy(POLICY)
    env = CatchEnv(LINEAR, overrides=ANALYTIC, action_rate_hz=10, normalize_actions=True)
    obs, info = env.reset(seed=seed)
    f = rmpcatch.Flight(LINEAR, overrides=LEARNED)
    f.reset(seed)
    ticks = round(env.dt / f.timestep_s)
    # Flight.carrier is the state at the start of the last tick stepped: one
    # tick ahead of the env, the flight's carrier is the env's observation.
    assert f.step()
    steps = 0
    while True:
        np.testing.assert_array_equal(f.carrier.position, obs[0:3])
        np.testing.assert_array_equal(f.carrier.velocity, obs[3:6])
        np.testing.assert_array_equal(f.carrier.attitude, obs[6:10])
        obs, _, term, trunc, info = env.step(p.act(obs))
        steps += 1
        alive = all(f.step() for _ in range(ticks))
        if term or trunc:
            break
        assert alive
    assert f.outcome == info["outcome"]
    assert f.time_s == info["time_s"]
    assert steps > 10


def test_rmpcatch_run_with_the_learned_pilot_is_deterministic(rmpcatch_exe, tmp_path):
    args = [LINEAR, "--seed", "1005", "--set", "detector.kind=analytic", "--set", "pilot.kind=learned",
            "--set", "pilot.learned.weights=" + POLICY]
    for d in ("a", "b"):
        run_cli(rmpcatch_exe, "run", *args, "--out", str(tmp_path / d))
    a = (tmp_path / "a" / "log.csv").read_bytes()
    assert a == (tmp_path / "b" / "log.csv").read_bytes()
    header = a.split(b"\n", 1)[0].decode()
    assert "learned_ax" in header
    s = json.load(open(tmp_path / "a" / "summary.json"))
    assert s["pilot"] == "learned"
    assert s["config"]["pilot"]["learned"]["weights"] == POLICY


def test_bad_weights_are_one_line_errors(rmpcatch_exe, tmp_path):
    with pytest.raises(rmpcatch.ConfigError) as e:
        rmpcatch.run(LINEAR, overrides={**ANALYTIC, "pilot.kind": "learned", "pilot.learned.weights": "nope.json"})
    assert str(e.value).startswith("--set: pilot.learned.weights: file not found (tried nope.json, ")
    bad = tmp_path / "bad.json"
    doc = json.load(open(POLICY))
    doc["layers"][0]["weight"][3] = doc["layers"][0]["weight"][3][:-1]
    bad.write_text(json.dumps(doc))
    r = run_cli(rmpcatch_exe, "run", LINEAR, "--set", "pilot.kind=learned", "--set", f"pilot.learned.weights={bad}",
                "--out", str(tmp_path / "out"), check=False)
    assert r.returncode == 2
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1, r.stderr
    assert f"pilot.learned.weights: {bad}: layers[0].weight[3]: must hold 25 numbers (the layer's inputs), got 24" in lines[0]
    assert not (tmp_path / "out").exists()
    with pytest.raises(ValueError, match="cannot open file"):
        rmpcatch.LearnedPolicy(str(tmp_path / "missing.json"))


def test_the_scripted_expert_catches_on_tuning_seeds():
    torch_or_skip()
    sys.path.insert(0, os.path.dirname(example_path("train_ppo.py")))
    try:
        import train_ppo
    finally:
        sys.path.pop(0)
    from rmpcatch.env import VecCatchEnv
    seeds = [1950, 1951, 1952, 1953]
    env = VecCatchEnv(len(seeds), LINEAR, overrides=ANALYTIC, action_rate_hz=10, normalize_actions=True, threads=1)
    low, high = train_ppo.physical_box(env)
    obs, _ = env.reset(seed=seeds)
    live = np.ones(len(seeds), dtype=bool)
    outcomes = [None] * len(seeds)
    while live.any():
        a = train_ppo.expert_actions(obs, low, high)
        assert np.all(np.abs(a) <= 1.0)
        obs, _, term, trunc, info = env.step(a)
        for i in np.flatnonzero((term | trunc) & live):
            outcomes[i] = info["final_info"]["outcome"][i]
        live &= ~(term | trunc)
    env.close()
    assert outcomes == ["caught"] * len(seeds)


def test_the_training_script_evaluates_its_expert_on_the_protocol_cells(tmp_path):
    torch_or_skip()
    r = subprocess.run([sys.executable, example_path("train_ppo.py"), "--out", str(tmp_path), "--evaluate-expert",
                        "--fresh-seeds", "1950-1951"], capture_output=True, text=True, timeout=300,
                       env={**os.environ, "PYTHONPATH": os.pathsep.join(sys.path)})
    assert r.returncode == 0, r.stderr
    doc = json.loads((tmp_path / "expert.json").read_text())
    assert [(c["target.path"], c["target.speed_mps"]) for c in doc["cells"]] == [
        ("stationary", 0.0), ("linear", 1.0), ("linear", 2.0), ("linear", 3.0), ("linear", 4.0), ("linear", 5.0),
        ("random", 2.0), ("random", 3.0), ("random", 4.0)]
    assert all(sum(c["outcomes"].values()) == c["episodes"] == 2 for c in doc["cells"])
    assert doc["episodes"] == 18 and doc["caught"] == sum(c["caught"] for c in doc["cells"])
    assert doc["cells"][2]["caught"] == 2  # linear 2 m/s, the training scenario's target: both caught


@pytest.mark.parametrize("warm_start", ["pd", "none"])
def test_the_training_script_runs_and_its_policy_flies(tmp_path, warm_start):
    torch_or_skip()
    out = tmp_path / "train"
    r = subprocess.run([sys.executable, example_path("train_ppo.py"), "--out", str(out), "--iterations", "2",
                        "--envs", "4", "--steps", "16", "--eval-every", "2", "--eval-seeds", "1950-1951",
                        "--fresh-seeds", "", "--max-episode-s", "2", "--warm-start", warm_start,
                        "--bc-rounds", "2", "--bc-steps", "10", "--bc-epochs", "1", "--critic-warmup", "1"],
                       capture_output=True, text=True, timeout=300,
                       env={**os.environ, "PYTHONPATH": os.pathsep.join(sys.path)})
    assert r.returncode == 0, r.stderr
    rows = (out / "curve.csv").read_text().strip().splitlines()
    assert rows[0].startswith("stage,iteration,cpu_s,")
    stages = [row.split(",")[0] for row in rows[1:]]
    assert stages == (["bc", "bc"] if warm_start == "pd" else []) + ["ppo", "ppo"]
    assert (out / "bc.pt").exists() == (warm_start == "pd")
    p = rmpcatch.LearnedPolicy(str(out / "policy.json"))
    assert len(p.checks) > 0
    for obs, action in p.checks:  # the C++ network = the trainer's torch model
        np.testing.assert_allclose(p.act(obs), action, rtol=0, atol=1e-9)
    s = rmpcatch.run(LINEAR, seed=1006, overrides={**ANALYTIC, "pilot.kind": "learned",
                                                    "pilot.learned.weights": str(out / "policy.json"),
                                                    "scenario.duration_s": 2})
    assert s["pilot"] == "learned"
