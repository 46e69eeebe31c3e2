"""The Python binding's cost, measured in one run against the C++ it wraps:
parkrl.VecEnv (16 envs on 2 threads) against `parkrl bench env` with the
same envs, and one parkrl.make env's step against the C++ single env's.
Random actions, autoreset included, the default env on one spec.

    tools/python.sh tools/bench_python.py [--seconds 5] [--scenario bay]
"""
import argparse
import os
import re
import subprocess
import sys
import time

import numpy as np

import parkrl
from parkrl._source import shipped_dir


def cpp_steps_per_s(binary, scenario, envs, threads, seconds):
    out = subprocess.run([binary, "bench", "env", "--scenario", scenario, "--envs", str(envs), "--threads", str(threads),
                          "--seconds", str(seconds)], check=True, capture_output=True, text=True).stdout
    return float(re.search(r"env: (\d+) steps/s", out).group(1))


def vec_steps_per_s(scenario, envs, threads, seconds):
    vec = parkrl.VecEnv(scenario, num_envs=envs, threads=threads, seed=1)
    vec.reset()
    rng = np.random.default_rng(7)
    actions = rng.uniform(-1.0, 1.0, size=(256, envs, 2)).astype(np.float32)
    steps, t0 = 0, time.perf_counter()
    while time.perf_counter() - t0 < seconds:
        for a in actions[:16]:
            vec.step(a)
        steps += 16 * envs
        actions = np.roll(actions, 16, axis=0)
    return steps / (time.perf_counter() - t0)


def single_steps_per_s(scenario, seconds):
    env = parkrl.make(scenario, seed=1)
    env.reset()
    actions = np.random.default_rng(7).uniform(-1.0, 1.0, size=(4096, 2)).astype(np.float32)
    steps, t0 = 0, time.perf_counter()
    while time.perf_counter() - t0 < seconds:
        for a in actions[:256]:
            _, _, terminated, truncated, _ = env.step(a)
            if terminated or truncated:
                env.reset()
        steps += 256
        actions = np.roll(actions, 256, axis=0)
    return steps / (time.perf_counter() - t0)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--seconds", type=float, default=5.0)
    ap.add_argument("--scenario", default="bay")
    ap.add_argument("--binary", default=os.environ.get("PARKRL_BINARY", os.path.join(shipped_dir("build"), "src", "cli", "parkrl")))
    args = ap.parse_args()
    spec = parkrl.spec_path(args.scenario)
    cpp_vec = cpp_steps_per_s(args.binary, spec, 16, 2, args.seconds)
    py_vec = vec_steps_per_s(spec, 16, 2, args.seconds)
    cpp_one = cpp_steps_per_s(args.binary, spec, 1, 1, args.seconds)
    py_one = single_steps_per_s(spec, args.seconds)
    print(f"VecEnv, 16 envs on 2 threads, {args.scenario}: C++ {cpp_vec:,.0f} steps/s, Python {py_vec:,.0f} steps/s, "
          f"ratio {py_vec / cpp_vec:.3f}")
    print(f"one env, {args.scenario}: C++ {1e6 / cpp_one:.1f} us/step, Python {1e6 / py_one:.1f} us/step, "
          f"overhead {1e6 / py_one - 1e6 / cpp_one:+.1f} us/step")


if __name__ == "__main__":
    sys.exit(main())
