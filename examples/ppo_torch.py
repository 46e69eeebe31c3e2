"""A compact PPO in PyTorch on parkrl.VecEnv: the paper's scene with the MAR
reward, in the paper's own mode (steering only, constant speed), with the
settings of scenarios/runs/rarlap_ppo_unclipped_clamped.yaml (the paper's
ML-Agents PPO without the value clip, actions clamped to [-1, 1]).

    tools/python.sh examples/ppo_torch.py [--steps 2000000] [--seed 1] [--out DIR]

Prints a progress line every update window, then the success rate of 200
sampled episodes (the paper's criterion: the car touches the target's
trigger). docs/python.md reports the figure this command gave.
"""
import argparse
import json
import math
import os
import time

# One BLAS thread: the VecEnv's two threads step the envs, and the networks
# are small (set before numpy and torch load OpenBLAS).
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import numpy as np
import torch
from torch import nn

import parkrl
from parkrl._source import shipped_dir

RUN_FILE = shipped_dir("scenarios", "runs", "rarlap_ppo.yaml")  # its env: block is the paper's mode


class RunningNorm:
    """Observation mean and variance over everything seen (Chan's merge), clipped at +-clip sigma."""

    def __init__(self, size, clip=5.0):
        self.mean, self.var, self.count, self.clip = np.zeros(size), np.ones(size), 0.0, clip

    def update(self, x):
        m, v, n = x.mean(0), x.var(0), len(x)
        total = self.count + n
        delta = m - self.mean
        self.var = (self.var * self.count + v * n + delta**2 * self.count * n / total) / total
        self.mean = self.mean + delta * n / total
        self.count = total

    def __call__(self, x):
        return np.clip((x - self.mean) / np.sqrt(self.var + 1e-8), -self.clip, self.clip).astype(np.float32)


class ActorCritic(nn.Module):
    def __init__(self, obs_size, act_size, hidden=128):
        super().__init__()
        def body():
            return nn.Sequential(nn.Linear(obs_size, hidden), nn.SiLU(), nn.Linear(hidden, hidden), nn.SiLU())
        self.actor, self.critic = body(), body()
        self.mean = nn.Linear(hidden, act_size)
        self.value = nn.Linear(hidden, 1)
        self.log_std = nn.Parameter(torch.zeros(act_size))
        nn.init.normal_(self.mean.weight, std=0.2 / math.sqrt(hidden))
        nn.init.zeros_(self.mean.bias)

    def dist(self, obs):
        return torch.distributions.Normal(self.mean(self.actor(obs)), self.log_std.exp())

    def v(self, obs):
        return self.value(self.critic(obs)).squeeze(-1)


def evaluate(model, norm, episodes, seed):
    """Sampled actions on `episodes` episodes of the paper's scene, as the table's rows are measured."""
    env = parkrl.make("rarlap", run=RUN_FILE)
    gen = torch.Generator().manual_seed(seed)
    wins = 0
    for i in range(episodes):
        obs, _ = env.reset(seed=seed + i)
        while True:
            with torch.no_grad():
                d = model.dist(torch.from_numpy(norm(obs[None])))
                a = torch.normal(d.mean, d.stddev, generator=gen).clamp(-1, 1)[0].numpy()
            obs, _, terminated, truncated, info = env.step(a)
            if terminated or truncated:
                wins += info["success"]
                break
    return wins / episodes


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--steps", type=int, default=2_000_000)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--envs", type=int, default=16)
    ap.add_argument("--eval-episodes", type=int, default=200)
    ap.add_argument("--out", help="write result.json here")
    args = ap.parse_args()
    torch.manual_seed(args.seed)
    torch.set_num_threads(1)

    horizon, epochs, minibatch = 1024 // args.envs, 3, 512
    lr, entropy_coef, gamma, lam = 1e-3, 0.005, 0.99, 0.99
    vec = parkrl.VecEnv("rarlap", num_envs=args.envs, threads=2, seed=args.seed, run=RUN_FILE)
    obs_size, act_size = vec.single_observation_space.shape[0], vec.single_action_space.shape[0]
    model = ActorCritic(obs_size, act_size)
    opt = torch.optim.Adam(model.parameters(), lr=lr, eps=1e-8)
    norm = RunningNorm(obs_size)

    raw, _ = vec.reset()
    norm.update(raw)
    t0, steps, finished, wins = time.time(), 0, 0, 0
    window = []
    while steps < args.steps:
        clip = 0.3 - (0.3 - 0.1) * min(1.0, steps / args.steps)  # epsilon decays linearly to 0.1
        b_obs, b_act, b_logp, b_rew, b_done, b_val = [], [], [], [], [], []
        for _ in range(horizon):
            o = torch.from_numpy(norm(raw))
            with torch.no_grad():
                d = model.dist(o)
                a = d.sample()
                logp = d.log_prob(a).sum(-1)
                v = model.v(o)
            raw, rew, term, trunc, info = vec.step(a.clamp(-1, 1).numpy())
            done = term | trunc
            # A truncated episode bootstraps from its last observation's value.
            rew = rew.astype(np.float32).copy()
            if trunc.any():
                with torch.no_grad():
                    last = model.v(torch.from_numpy(norm(info["final_observation"][trunc])))
                rew[trunc] += gamma * last.numpy()
            b_obs.append(o); b_act.append(a); b_logp.append(logp); b_val.append(v)
            b_rew.append(torch.from_numpy(rew)); b_done.append(torch.from_numpy(done.astype(np.float32)))
            for i in np.flatnonzero(done):
                window.append(bool(info["success"][i]))
            norm.update(raw)
        steps += horizon * args.envs
        with torch.no_grad():
            next_v = model.v(torch.from_numpy(norm(raw)))
        adv = torch.zeros(horizon, args.envs)
        gae = torch.zeros(args.envs)
        for t in reversed(range(horizon)):
            nv = next_v if t == horizon - 1 else b_val[t + 1]
            nonterminal = 1.0 - b_done[t]
            delta = b_rew[t] + gamma * nv * nonterminal - b_val[t]
            gae = delta + gamma * lam * nonterminal * gae
            adv[t] = gae
        ret = (adv + torch.stack(b_val)).reshape(-1)
        adv = adv.reshape(-1)
        adv = (adv - adv.mean()) / (adv.std(unbiased=False) + 1e-10)
        obs_b, act_b, logp_b = torch.cat(b_obs), torch.cat(b_act), torch.cat(b_logp)
        for _ in range(epochs):
            for idx in torch.randperm(len(adv)).split(minibatch):
                d = model.dist(obs_b[idx])
                ratio = (d.log_prob(act_b[idx]).sum(-1) - logp_b[idx]).exp()
                pg = -torch.min(ratio * adv[idx], ratio.clamp(1 - clip, 1 + clip) * adv[idx]).mean()
                vl = 0.5 * (model.v(obs_b[idx]) - ret[idx]).pow(2).mean()
                ent = d.entropy().mean()
                opt.zero_grad()
                (pg + vl - entropy_coef * ent).backward()
                opt.step()
        if len(window) >= 100 or steps >= args.steps:
            finished += len(window); wins += sum(window)
            print(f"{steps:>9,} steps  {time.time() - t0:6.0f} s  {steps / (time.time() - t0):6.0f} steps/s  "
                  f"success {np.mean(window) if window else float('nan'):.2f} over {len(window)} episodes", flush=True)
            window = []
    train_s = time.time() - t0
    rate = evaluate(model, norm, args.eval_episodes, seed=10_000 + args.seed)
    result = {"steps": steps, "train_minutes": train_s / 60, "steps_per_s": steps / train_s,
              "success": rate, "eval_episodes": args.eval_episodes, "seed": args.seed}
    print(f"ppo_torch: {steps:,} steps in {train_s / 60:.1f} min ({steps / train_s:,.0f} steps/s); "
          f"success {100 * rate:.1f} % over {args.eval_episodes} sampled episodes")
    if args.out:
        os.makedirs(args.out, exist_ok=True)
        with open(os.path.join(args.out, "result.json"), "w") as f:
            json.dump(result, f, indent=1)


if __name__ == "__main__":
    main()
