#!/usr/bin/env python3
"""Train a learned pilot with PPO (PyTorch, CPU) on VecCatchEnv (issue 26 item 6).

The policy flies `config/scenarios/catch_linear_2ms.yaml` (analytic detector)
with the env's default reward (`reward="catch"`, docs/PYTHON.md "Reward,
termination, info"), acceleration actions in [-1, 1] (`normalize_actions=True`)
at 10 Hz (the flight's default pilot rate, so the C++ `learned` pilot flies it
with no other key changed). Every episode is seeded from the tuning seeds:
training episodes cycle through 1000-1949, the evaluations during training use
1950-1999 (VecCatchEnv's auto-reset seeds are replaced by a reset_mask reset).

Two stages. --warm-start pd (the default): behaviour cloning with DAgger of a
scripted expert written here on the env's own observation (expert_actions: a
clipped PD chase that holds 3 m under the target, matches its velocity and
climbs at 1 m/s relative to it once within 0.3 m horizontally), then PPO with
the default reward from that policy (its first --critic-warmup iterations fit
only the value network). --warm-start none: PPO from scratch (which, in 549
iterations, learnt to follow 5-7 m below the target and never caught:
docs/PILOTS.md "The learned pilot").

Writes into --out:
  policy.json  the policy (the network's weights, its input scaling and
               recorded observation -> action pairs of the torch model) in the
               format the C++ pilot reads (pilot.kind: learned,
               pilot.learned.weights; docs/PILOTS.md "learned");
  curve.csv    one row per DAgger round (stage bc: the episodes flown in
               the round, by the expert in round 1 and by the policy's mean
               after, the fit's mean squared error and the deterministic
               policy's success on the evaluation seeds) and per PPO
               iteration (stage ppo): CPU seconds, env steps, episodes, the
               success rate and mean return of the episodes that ended in the
               iteration (stochastic policy), and every --eval-every iterations
               the deterministic policy's success on the 50 evaluation seeds;
  train.json   the arguments, the final numbers and the fresh-seed evaluation;
  best.pt      the kept checkpoint (the best evaluation; ties go to the later),
  bc.pt        with --warm-start pd, the policy at the end of the warm start.

  PYTHONPATH=build/python /usr/bin/python3 examples/python/train_ppo.py --out renders/train_ppo

CPU time is time.process_time() of this process (all its threads: torch and
the env's C++ threads), training and evaluations together.
"""

import argparse
import csv
import json
import math
import os
import sys
import time

import numpy as np

try:
    import torch
    from torch import nn
    _Module = nn.Module
except ImportError:  # pragma: no cover - scripts/setup.sh installs python3-torch
    torch = nn = None
    _Module = object

SOURCE_DIR = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
SCENARIO = os.path.join(SOURCE_DIR, "config", "scenarios", "catch_linear_2ms.yaml")
OVERRIDES = {"detector.kind": "analytic"}
ACTION_RATE_HZ = 10
OBS_SIZE = 25
ACT_SIZE = 3
TRAIN_SEEDS = (1000, 1949)
FORMAT = "rmpcatch-mlp-policy-1"


def obs_scaling():
    """The network's fixed input scaling: x = (obs - offset) * scale (docs/PYTHON.md's observation table).
    The carrier's east/north position is given weight 0: the task is the same anywhere in the plane."""
    offset = np.zeros(OBS_SIZE)
    scale = np.ones(OBS_SIZE)
    scale[0:2] = 0.0                    # carrier_x, carrier_y
    offset[2], scale[2] = 10.0, 0.1     # carrier_z
    scale[3:6] = 0.2                    # carrier velocity
    offset[6] = 1.0                     # carrier_qw (1 level)
    scale[10:13] = 0.5                  # angular velocity
    scale[13:16] = 0.1                  # target_rel position
    scale[16:19] = 0.2                  # target_rel velocity
    scale[24] = 0.1                     # detection distance
    return offset, scale


class ActorCritic(_Module):
    def __init__(self, hidden, init_log_std=-0.7):
        super().__init__()
        offset, scale = obs_scaling()
        self.register_buffer("offset", torch.tensor(offset, dtype=torch.float32))
        self.register_buffer("scale", torch.tensor(scale, dtype=torch.float32))
        self.pi = nn.Sequential(nn.Linear(OBS_SIZE, hidden), nn.Tanh(), nn.Linear(hidden, hidden), nn.Tanh(),
                                nn.Linear(hidden, ACT_SIZE))
        self.v = nn.Sequential(nn.Linear(OBS_SIZE, hidden), nn.Tanh(), nn.Linear(hidden, hidden), nn.Tanh(),
                               nn.Linear(hidden, 1))
        self.log_std = nn.Parameter(torch.full((ACT_SIZE,), float(init_log_std)))
        with torch.no_grad():
            self.pi[-1].weight.mul_(0.01)
            self.pi[-1].bias.zero_()
            # Action 0 of the normalised box is its centre (az = +1.95 m/s² up): start near hover.
            self.pi[-1].bias[2] = -0.2  # about hover: (0 - 1.95) / 9.415 m/s² of the default airframe's az box
            self.v[-1].weight.mul_(0.1)

    def features(self, obs):
        return (obs - self.offset) * self.scale

    def mean(self, obs):
        return self.pi(self.features(obs))

    def value(self, obs):
        return self.v(self.features(obs)).squeeze(-1)


class SeedCycle:
    def __init__(self, lo, hi):
        self.lo, self.hi, self.next = lo, hi, lo

    def take(self):
        s = self.next
        self.next = self.lo if s >= self.hi else s + 1
        return s


def physical_box(env):
    """The acceleration box the normalised actions map onto (docs/PYTHON.md "Action space")."""
    e = env.envelope
    h = e["horizontal_max_mps2"]
    return np.array([-h, -h, -e["down_max_mps2"]]), np.array([h, h, e["up_max_mps2"]])


def expert_actions(obs, low, high, kp=2.0, kd=2.5, kz=2.0, hold_m=3.0, aligned_m=0.3, climb_mps=1.0):
    """The scripted expert of --warm-start pd, on the env's own observation (rows of (n, 25)), in the
    normalised action box: a clipped PD chase that aims under the target and matches its velocity
    (horizontal: kp * rel + kd * rel_v), holds hold_m below it while the horizontal error is above
    aligned_m and climbs at climb_mps relative to it once within it; without a track it brakes
    (-2 * carrier velocity). Written for this script (on tuning seeds 1900-1999 it caught 100/100)."""
    rel, rel_v = obs[:, 13:16], obs[:, 16:19]
    a = np.zeros((len(obs), 3))
    a[:, :2] = kp * rel[:, :2] + kd * rel_v[:, :2]
    aligned = np.hypot(rel[:, 0], rel[:, 1]) < aligned_m
    a[:, 2] = np.where(aligned, kd * (rel_v[:, 2] + climb_mps), kz * (rel[:, 2] - hold_m) + kd * rel_v[:, 2])
    a = np.where(obs[:, 19:20] > 0, a, -2.0 * obs[:, 3:6])
    a = np.clip(a, low, high)
    return np.clip(2.0 * (a - low) / (high - low) - 1.0, -1.0, 1.0)


def behaviour_cloning(model, args, seeds, eval_seeds, curve, curve_f, cpu0, wall0, gen):
    """--warm-start pd: DAgger on the scripted expert. Round 0 the expert flies; in rounds 1.. the policy's
    mean flies and the expert labels what it sees. Every round's (observation, expert action) pairs join
    one data set, and the policy's mean network is fitted to all of it (mean squared error in the
    normalised box, --bc-epochs epochs). Episodes from the tuning seeds. Returns env steps flown."""
    env = make_env(args.envs, args.threads, args.max_episode_s)
    low, high = physical_box(env)
    n = args.envs
    obs, _ = env.reset(seed=[seeds.take() for _ in range(n)])
    opt = torch.optim.Adam(model.pi.parameters(), lr=args.bc_lr)
    data_obs, data_act = [], []
    env_steps = 0
    for rnd in range(args.bc_rounds):
        ep_count = ep_caught = 0
        for t in range(args.bc_steps):
            label = expert_actions(obs, low, high)
            data_obs.append(obs.copy())
            data_act.append(label)
            if rnd == 0:
                a = label
            else:
                with torch.no_grad():
                    a = model.mean(torch.as_tensor(obs, dtype=torch.float32)).double().numpy()
            obs, _, term, trunc, info = env.step(a)
            env_steps += n
            ended = term | trunc
            if ended.any():
                fi = info["final_info"]
                idx = np.flatnonzero(ended)
                ep_count += len(idx)
                ep_caught += sum(fi["outcome"][i] == "caught" for i in idx)
                seed_list = [0] * n
                for i in idx:
                    seed_list[i] = seeds.take()
                obs, _ = env.reset(seed=seed_list, options={"reset_mask": ended.copy()})
        X = torch.as_tensor(np.concatenate(data_obs), dtype=torch.float32)
        Y = torch.as_tensor(np.concatenate(data_act), dtype=torch.float32)
        N = X.shape[0]
        for _ in range(args.bc_epochs):
            perm = torch.randperm(N, generator=gen)
            for k in range(0, N, args.minibatch):
                mb = perm[k:k + args.minibatch]
                loss = ((model.mean(X[mb]) - Y[mb]) ** 2).mean()
                opt.zero_grad()
                loss.backward()
                opt.step()
        with torch.no_grad():
            fit = float(((model.mean(X) - Y) ** 2).mean())
        caught, _, _, _ = evaluate(model, eval_seeds, args.threads)
        eval_rate = caught / len(eval_seeds)
        cpu = time.process_time() - cpu0
        rate = ep_caught / ep_count if ep_count else float("nan")
        curve.writerow(["bc", rnd + 1, f"{cpu:.1f}", f"{time.time() - wall0:.1f}", env_steps, ep_count, ep_caught,
                        f"{rate:.3f}", "", f"{eval_rate:.2f}", f"{model.log_std.mean().item():.3f}", f"{fit:.5f}"])
        curve_f.flush()
        print(f"bc round {rnd + 1:3d} cpu {cpu:7.1f} s steps {env_steps:8d} samples {N:7d} mse {fit:.5f} "
              f"flown by {'expert' if rnd == 0 else 'policy'}: caught {ep_caught}/{ep_count} "
              f"eval({args.eval_seeds}) {eval_rate:.2f}", flush=True)
    env.close()
    return env_steps, eval_rate


PROTOCOL_CELLS = [("stationary", 0.0), ("linear", 1.0), ("linear", 2.0), ("linear", 3.0), ("linear", 4.0),
                  ("linear", 5.0), ("random", 2.0), ("random", 3.0), ("random", 4.0)]


def evaluate_expert(args):
    """--evaluate-expert: no training; the scripted expert alone on the protocol cells (target.path and
    target.speed_mps of config/campaigns/learned.yaml), one episode per --fresh-seeds seed in each, 40 s.
    Writes DIR/expert.json."""
    from rmpcatch.env import VecCatchEnv
    lo, hi = (int(x) for x in args.fresh_seeds.split("-"))
    seeds = list(range(lo, hi + 1))
    result = {"seeds": args.fresh_seeds, "cells": []}
    total = 0
    for path, speed in PROTOCOL_CELLS:
        env = VecCatchEnv(len(seeds), SCENARIO, overrides={**OVERRIDES, "target.path": path, "target.speed_mps": speed},
                          action_rate_hz=ACTION_RATE_HZ, normalize_actions=True, threads=args.threads)
        low, high = physical_box(env)
        obs, _ = env.reset(seed=seeds)
        live = np.ones(len(seeds), dtype=bool)
        outcomes = [None] * len(seeds)
        while live.any():
            obs, _, term, trunc, info = env.step(expert_actions(obs, low, high))
            for i in np.flatnonzero((term | trunc) & live):
                outcomes[i] = info["final_info"]["outcome"][i]
            live &= ~(term | trunc)
        env.close()
        counts = {o: outcomes.count(o) for o in sorted(set(outcomes))}
        total += counts.get("caught", 0)
        result["cells"].append({"target.path": path, "target.speed_mps": speed, "episodes": len(seeds),
                                "caught": counts.get("caught", 0), "outcomes": counts})
        print(f"expert {path} {speed} m/s: caught {counts.get('caught', 0)}/{len(seeds)} {counts}", flush=True)
    result["caught"] = total
    result["episodes"] = len(seeds) * len(PROTOCOL_CELLS)
    print(f"expert: caught {total}/{result['episodes']}", flush=True)
    with open(os.path.join(args.out, "expert.json"), "w") as f:
        json.dump(result, f, indent=2)
        f.write("\n")
    return 0


def make_env(n, threads, max_episode_s):
    from rmpcatch.env import VecCatchEnv
    return VecCatchEnv(n, SCENARIO, overrides=OVERRIDES, action_rate_hz=ACTION_RATE_HZ, normalize_actions=True,
                       max_episode_s=max_episode_s, threads=threads, reward="catch")


def evaluate(model, seeds, threads, max_episode_s=None):
    """The deterministic policy (the mean) on one episode per seed: (caught, outcomes, returns, times)."""
    env = make_env(len(seeds), threads, max_episode_s)
    obs, _ = env.reset(seed=list(seeds))
    n = len(seeds)
    live = np.ones(n, dtype=bool)
    outcomes = [None] * n
    returns = np.zeros(n)
    times = np.zeros(n)
    while live.any():
        with torch.no_grad():
            a = model.mean(torch.as_tensor(obs, dtype=torch.float32)).double().numpy()
        obs, _, term, trunc, info = env.step(a)
        ended = (term | trunc) & live
        if ended.any():
            fi = info["final_info"]
            for i in np.flatnonzero(ended):
                outcomes[i] = fi["outcome"][i]
                returns[i] = fi["episode_return"][i]
                times[i] = fi["time_s"][i]
            live &= ~ended
    env.close()
    caught = sum(o == "caught" for o in outcomes)
    return caught, outcomes, returns, times


def export(model, path, meta, check_obs):
    """policy.json: the mean network and its input scaling, with torch's actions on recorded observations."""
    layers = []
    mods = list(model.pi)
    for i, m in enumerate(mods):
        if isinstance(m, nn.Linear):
            act = "tanh" if i + 1 < len(mods) and isinstance(mods[i + 1], nn.Tanh) else "none"
            layers.append({"weight": m.weight.detach().double().tolist(), "bias": m.bias.detach().double().tolist(),
                           "activation": act})
    # The recorded pairs: the float32 weights evaluated in float64 (as the C++ pilot does).
    m64 = ActorCritic(model.pi[0].out_features)
    m64.load_state_dict(model.state_dict())
    m64 = m64.double()
    with torch.no_grad():
        acts = m64.mean(torch.as_tensor(check_obs, dtype=torch.float64)).numpy()
    doc = {
        "format": FORMAT,
        "observation": "rmpcatch.env observation, 25 elements (docs/PYTHON.md 'Observation space')",
        "action": "acceleration",
        "normalize_actions": True,
        "action_rate_hz": ACTION_RATE_HZ,
        "input_offset": model.offset.double().tolist(),
        "input_scale": model.scale.double().tolist(),
        "layers": layers,
        "training": meta,
        "checks": [{"observation": o.tolist(), "action": a.tolist()} for o, a in zip(check_obs, acts)],
    }
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        json.dump(doc, f, indent=None, separators=(",", ":"))
        f.write("\n")
    os.replace(tmp, path)


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--out", required=True, help="folder for policy.json, curve.csv, train.json")
    p.add_argument("--iterations", type=int, default=400, help="PPO iterations (after the warm start)")
    p.add_argument("--cpu-minutes", type=float, default=60.0, help="stop once this much CPU time is spent")
    p.add_argument("--envs", type=int, default=16)
    p.add_argument("--steps", type=int, default=64, help="steps per env per iteration")
    p.add_argument("--threads", type=int, default=None, help="VecCatchEnv threads (default min(envs, CPUs))")
    p.add_argument("--hidden", type=int, default=64)
    p.add_argument("--lr", type=float, default=3e-4)
    p.add_argument("--epochs", type=int, default=4)
    p.add_argument("--minibatch", type=int, default=256)
    p.add_argument("--gamma", type=float, default=0.99)
    p.add_argument("--lam", type=float, default=0.95)
    p.add_argument("--clip", type=float, default=0.2)
    p.add_argument("--entropy", type=float, default=0.0)
    p.add_argument("--reward-scale", type=float, default=0.1, help="the learner's rewards are the env's times this")
    p.add_argument("--max-episode-s", type=float, default=20.0, help="training episodes' limit (s)")
    p.add_argument("--eval-every", type=int, default=20, help="iterations between evaluations (0: none)")
    p.add_argument("--eval-seeds", default="1950-1999", help="the evaluations' tuning seeds during training, LO-HI")
    p.add_argument("--fresh-seeds", default="9751-9800", help="the final evaluation's seeds, LO-HI ('' for none)")
    p.add_argument("--init-log-std", type=float, default=-0.7, help="the Gaussian's initial log std (normalised units)")
    p.add_argument("--torch-seed", type=int, default=0)
    p.add_argument("--warm-start", choices=["pd", "none"], default="pd",
                   help="pd: behaviour cloning with DAgger of the scripted expert (expert_actions) before PPO; "
                        "none: PPO from scratch")
    p.add_argument("--bc-rounds", type=int, default=6, help="DAgger rounds (round 1 flown by the expert)")
    p.add_argument("--bc-steps", type=int, default=200, help="steps per env per DAgger round")
    p.add_argument("--bc-epochs", type=int, default=20, help="epochs over the aggregated data per round")
    p.add_argument("--bc-lr", type=float, default=1e-3)
    p.add_argument("--finetune-log-std", type=float, default=-1.6,
                   help="after the warm start: the Gaussian's log std for PPO (normalised units)")
    p.add_argument("--critic-warmup", type=int, default=10,
                   help="after the warm start: PPO iterations that fit only the value network")
    p.add_argument("--export-from", default="", help="no training: write policy.json from this checkpoint (best.pt)")
    p.add_argument("--evaluate-expert", action="store_true",
                   help="no training: fly the scripted expert on the protocol cells (--fresh-seeds), write expert.json")
    args = p.parse_args(argv)
    if torch is None:
        print("train_ppo.py: torch is not importable (Debian: apt-get install python3-torch; scripts/setup.sh installs it)",
              file=sys.stderr)
        return 2
    torch.manual_seed(args.torch_seed)
    torch.set_num_threads(1)
    gen = torch.Generator().manual_seed(args.torch_seed)
    os.makedirs(args.out, exist_ok=True)
    if args.export_from:
        return export_checkpoint(args)
    if args.evaluate_expert:
        return evaluate_expert(args)
    cpu0 = time.process_time()
    wall0 = time.time()

    model = ActorCritic(args.hidden, args.init_log_std)
    opt = torch.optim.Adam(model.parameters(), lr=args.lr, eps=1e-5)
    env = make_env(args.envs, args.threads, args.max_episode_s)
    seeds = SeedCycle(*TRAIN_SEEDS)
    n, T = args.envs, args.steps
    obs, _ = env.reset(seed=[seeds.take() for _ in range(n)])
    lo, hi = (int(x) for x in args.eval_seeds.split("-"))
    eval_seeds = list(range(lo, hi + 1))

    curve_path = os.path.join(args.out, "curve.csv")
    curve_f = open(curve_path, "w", newline="")
    curve = csv.writer(curve_f)
    curve.writerow(["stage", "iteration", "cpu_s", "wall_s", "env_steps", "episodes", "caught", "success_rate",
                    "mean_return", "eval_success_rate", "log_std_mean", "bc_mse"])
    env_steps = 0
    best_eval = -1.0
    last_eval = None
    bc_meta = {}
    if args.warm_start == "pd":
        bc_steps, bc_eval = behaviour_cloning(model, args, seeds, eval_seeds, curve, curve_f, cpu0, wall0, gen)
        env_steps += bc_steps
        with torch.no_grad():
            model.log_std.fill_(args.finetune_log_std)
        best_eval = bc_eval
        torch.save(model.state_dict(), os.path.join(args.out, "best.pt"))
        bc_meta = {"warm_start": "pd", "bc_env_steps": bc_steps, "bc_cpu_s": round(time.process_time() - cpu0, 1),
                   "bc_eval_success": bc_eval}
        torch.save(model.state_dict(), os.path.join(args.out, "bc.pt"))
        obs, _ = env.reset(seed=[seeds.take() for _ in range(n)])
    it = 0
    for it in range(1, args.iterations + 1):
        b_obs = np.zeros((T, n, OBS_SIZE))
        b_act = np.zeros((T, n, ACT_SIZE))
        b_logp = np.zeros((T, n))
        b_rew = np.zeros((T, n))
        b_done = np.zeros((T, n))
        b_val = np.zeros((T + 1, n))
        ep_caught = ep_count = 0
        ep_returns = []
        ep_outcomes = {}
        for t in range(T):
            ot = torch.as_tensor(obs, dtype=torch.float32)
            with torch.no_grad():
                mu = model.mean(ot)
                std = model.log_std.exp()
                a = mu + std * torch.randn(mu.shape, generator=gen)
                logp = (-0.5 * ((a - mu) / std) ** 2 - model.log_std - 0.5 * math.log(2 * math.pi)).sum(-1)
                v = model.value(ot)
            b_obs[t], b_act[t], b_logp[t], b_val[t] = obs, a.numpy(), logp.numpy(), v.numpy()
            nobs, r, term, trunc, info = env.step(a.double().numpy())
            env_steps += n
            r = r * args.reward_scale
            ended = term | trunc
            if ended.any():
                fi = info["final_info"]
                idx = np.flatnonzero(ended)
                for i in idx:
                    ep_count += 1
                    ep_caught += fi["outcome"][i] == "caught"
                    ep_returns.append(fi["episode_return"][i])
                    ep_outcomes[fi["outcome"][i]] = ep_outcomes.get(fi["outcome"][i], 0) + 1
                tr = np.flatnonzero(trunc)
                if len(tr):  # a time limit is not an end of the task: bootstrap from the final observation
                    fo = np.stack([info["final_obs"][i] for i in tr])
                    with torch.no_grad():
                        r[tr] += args.gamma * model.value(torch.as_tensor(fo, dtype=torch.float32)).numpy()
                # The next episodes from the tuning seeds (not the auto-reset's seed chain).
                seed_list = [0] * n
                for i in idx:
                    seed_list[i] = seeds.take()
                nobs, _ = env.reset(seed=seed_list, options={"reset_mask": ended.copy()})
            b_rew[t], b_done[t] = r, ended
            obs = nobs
        with torch.no_grad():
            b_val[T] = model.value(torch.as_tensor(obs, dtype=torch.float32)).numpy()
        adv = np.zeros((T, n))
        last = np.zeros(n)
        for t in reversed(range(T)):
            nonterminal = 1.0 - b_done[t]
            delta = b_rew[t] + args.gamma * b_val[t + 1] * nonterminal - b_val[t]
            last = delta + args.gamma * args.lam * nonterminal * last
            adv[t] = last
        ret = adv + b_val[:T]
        f_obs = torch.as_tensor(b_obs.reshape(-1, OBS_SIZE), dtype=torch.float32)
        f_act = torch.as_tensor(b_act.reshape(-1, ACT_SIZE), dtype=torch.float32)
        f_logp = torch.as_tensor(b_logp.reshape(-1), dtype=torch.float32)
        f_adv = torch.as_tensor(adv.reshape(-1), dtype=torch.float32)
        f_ret = torch.as_tensor(ret.reshape(-1), dtype=torch.float32)
        N = f_obs.shape[0]
        for _ in range(args.epochs):
            perm = torch.randperm(N, generator=gen)
            for k in range(0, N, args.minibatch):
                mb = perm[k:k + args.minibatch]
                mu = model.mean(f_obs[mb])
                std = model.log_std.exp()
                logp = (-0.5 * ((f_act[mb] - mu) / std) ** 2 - model.log_std - 0.5 * math.log(2 * math.pi)).sum(-1)
                ratio = (logp - f_logp[mb]).exp()
                a_mb = f_adv[mb]
                a_mb = (a_mb - a_mb.mean()) / (a_mb.std() + 1e-8)
                pg = -torch.min(ratio * a_mb, ratio.clamp(1 - args.clip, 1 + args.clip) * a_mb).mean()
                vloss = 0.5 * ((model.value(f_obs[mb]) - f_ret[mb]) ** 2).mean()
                ent = model.log_std.sum()  # the Gaussian's entropy up to a constant
                if args.warm_start == "pd" and it <= args.critic_warmup:
                    loss = vloss  # the warm-started policy waits until the critic has learnt its values
                else:
                    loss = pg + vloss - args.entropy * ent
                opt.zero_grad()
                loss.backward()
                nn.utils.clip_grad_norm_(model.parameters(), 0.5)
                opt.step()
        eval_rate = ""
        if args.eval_every > 0 and it % args.eval_every == 0:
            caught, _, _, _ = evaluate(model, eval_seeds, args.threads)
            eval_rate = caught / len(eval_seeds)
            last_eval = eval_rate
            if eval_rate >= best_eval:
                best_eval = eval_rate
                torch.save(model.state_dict(), os.path.join(args.out, "best.pt"))
        cpu = time.process_time() - cpu0
        rate = ep_caught / ep_count if ep_count else float("nan")
        mret = float(np.mean(ep_returns)) if ep_returns else float("nan")
        curve.writerow(["ppo", it, f"{cpu:.1f}", f"{time.time() - wall0:.1f}", env_steps, ep_count, ep_caught,
                        f"{rate:.3f}", f"{mret:.1f}", "" if eval_rate == "" else f"{eval_rate:.2f}",
                        f"{model.log_std.mean().item():.3f}", ""])
        curve_f.flush()
        print(f"it {it:4d} cpu {cpu:7.1f} s steps {env_steps:8d} episodes {ep_count:4d} caught {rate:.2f} "
              f"return {mret:8.1f} {ep_outcomes}" + ("" if eval_rate == "" else f" eval({args.eval_seeds}) {eval_rate:.2f}"),
              flush=True)
        if cpu >= args.cpu_minutes * 60.0:
            break
    curve_f.close()
    env.close()
    # The policy kept: the best evaluation on the tuning seeds (the last one without evaluations).
    best_path = os.path.join(args.out, "best.pt")
    if os.path.exists(best_path):
        model.load_state_dict(torch.load(best_path))
    meta = {**bc_meta, "iterations": it, "env_steps": env_steps, "cpu_s": round(time.process_time() - cpu0, 1),
            "best_eval_success": best_eval}
    return finish(model, args, meta)


def check_observations(model, seed, count):
    """Observations of one deterministic episode on a tuning seed (every 4th step), for the file's checks."""
    env = make_env(1, 1, None)
    obs, _ = env.reset(seed=[seed])
    out = []
    for k in range(4 * count):
        if k % 4 == 0:
            out.append(obs[0].copy())
        with torch.no_grad():
            a = model.mean(torch.as_tensor(obs, dtype=torch.float32)).double().numpy()
        obs, _, term, trunc, info = env.step(a)
        if term[0] or trunc[0]:
            obs = np.stack([info["final_obs"][0]])
            out.append(obs[0].copy())
            break
    env.close()
    return np.array(out[:count])


def finish(model, args, meta):
    """The fresh-seed evaluation, then policy.json and train.json."""
    meta = {"script": "examples/python/train_ppo.py", "scenario": "config/scenarios/catch_linear_2ms.yaml",
            "overrides": OVERRIDES, "reward": "catch", "action_rate_hz": ACTION_RATE_HZ, **meta,
            "eval_seeds": args.eval_seeds,
            ("export_args" if args.export_from else "args"): {k: v for k, v in vars(args).items() if k != "out"}}
    fresh = {}
    if args.fresh_seeds:
        lo, hi = (int(x) for x in args.fresh_seeds.split("-"))
        caught, outcomes, returns, times = evaluate(model, list(range(lo, hi + 1)), args.threads)
        counts = {}
        for o in outcomes:
            counts[o] = counts.get(o, 0) + 1
        fresh = {"seeds": args.fresh_seeds, "episodes": len(outcomes), "caught": caught, "outcomes": counts,
                 "mean_return": float(np.mean(returns)),
                 "median_time_to_catch_s": float(np.median([t for t, o in zip(times, outcomes) if o == "caught"]))
                 if caught else None}
        print(f"fresh seeds {args.fresh_seeds}: caught {caught}/{len(outcomes)} {counts}", flush=True)
    meta["fresh_evaluation"] = fresh
    export(model, os.path.join(args.out, "policy.json"), meta, check_observations(model, 1950, 32))
    with open(os.path.join(args.out, "train.json"), "w") as f:
        json.dump(meta, f, indent=2)
        f.write("\n")
    print(f"wrote {os.path.join(args.out, 'policy.json')}", flush=True)
    return 0


def export_checkpoint(args):
    """--export-from: a checkpoint of a run (its best.pt, or bc.pt: the policy the warm start ended with) as
    policy.json, with the run's curve for the numbers."""
    sd = torch.load(args.export_from)
    model = ActorCritic(sd["pi.0.weight"].shape[0])
    model.load_state_dict(sd)
    meta = {"exported_from": os.path.basename(args.export_from)}
    curve = os.path.join(os.path.dirname(os.path.abspath(args.export_from)), "curve.csv")
    if os.path.exists(curve):
        rows = list(csv.DictReader(open(curve)))
        if os.path.basename(args.export_from) == "bc.pt":  # the warm start's end: its rows only
            rows = [r for r in rows if r.get("stage") == "bc"]
            meta["stage"] = "bc"
        evals = [r for r in rows if r["eval_success_rate"]]
        # The last of the best (the training keeps a checkpoint at every evaluation at least as good as the best).
        best = max(reversed(evals), key=lambda r: float(r["eval_success_rate"])) if evals else None
        meta.update({"iterations": int(rows[-1]["iteration"]), "env_steps": int(rows[-1]["env_steps"]),
                     "cpu_s": float(rows[-1]["cpu_s"])})
        if best:
            meta.update({"best_eval_success": float(best["eval_success_rate"]), "best_iteration": int(best["iteration"]),
                         "best_cpu_s": float(best["cpu_s"])})
    return finish(model, args, meta)


if __name__ == "__main__":
    sys.exit(main())
