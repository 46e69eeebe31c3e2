"""parkrl from Python: the parking environments (Gymnasium's API), the
batched VecEnv, the SUMO-lot scenario generator, the Hybrid A* planner and
trained policies. The simulation and everything behind it is parkrl's C++,
reached through the extension module parkrl._core (docs/python.md).

    import parkrl
    env = parkrl.make("bay_normal", observation="slot")  # env keys: env={...}
    obs, info = env.reset(seed=1)
    obs, reward, terminated, truncated, info = env.step(env.action_space.sample())

Bad input raises parkrl.InputError, a ValueError with the CLI's message.
"""
from ._core import InputError
from .env import Env, make
from .policy import Policy, load_policy
from .scenarios import draw, eval_scenario_seed, export_sumo, generate, plan, spec_path, tiers
from .spaces import Box
from .vector import VecEnv
from . import registration as _registration

__all__ = [
    "Box", "Env", "InputError", "Policy", "VecEnv", "draw", "eval_scenario_seed", "export_sumo", "generate",
    "load_policy", "make", "plan", "spec_path", "tiers",
]

_registration.register()
