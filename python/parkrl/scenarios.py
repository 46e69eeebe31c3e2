"""Scenarios: generation from spec files, export to SUMO, the planner and
bird's-eye drawings (docs/python.md). A scenario is a dict, the scenario
JSON of `parkrl generate`."""
import json
import math
import os

from . import _core
from ._source import _C_INT, _number, _whole, resolve_spec, source, tier_names


def tiers():
    """The shipped scenario specs' names (scenarios/*.yaml, curricula aside)."""
    return tier_names()


def spec_path(spec):
    """The file a spec name or path stands for."""
    return resolve_spec(spec)


def generate(spec, seed=0, count=1, *, occupancy_seed=None, **overrides):
    """`count` scenarios of `spec`, those of `parkrl generate --seed --count`
    (the SUMO occupancy run seeded with `seed` unless occupancy_seed says
    otherwise), with spec keys overridden by keyword."""
    seed = _whole(seed, "seed")
    texts = _core.generate(source(spec, occupancy_seed=seed if occupancy_seed is None else occupancy_seed, **overrides), seed,
                           _whole(count, "count", *_C_INT))  # bounded by the C++ side
    return [json.loads(t) for t in texts]


def export_sumo(scenario, directory, stem="lot"):
    """Writes directory/stem.{net,add,rou}.xml and stem.sumocfg, which `sumo`
    loads; returns their paths."""
    os.makedirs(directory, exist_ok=True)
    files = _core.export_sumo(json.dumps(scenario), os.fspath(directory), str(stem))
    return {k: os.path.join(directory, v) for k, v in files.items()}


def plan(scenario, max_expansions=None, margin_m=None):
    """Hybrid A* from the scenario's start to its target, with the
    feasibility oracle's settings (an expansion count, not a time, limits
    it): {"found", "poses" (n x 3: x_m, y_m, heading_rad), "gears" (+1/-1),
    "length_m", "cusps", "expansions", "why_not"}."""
    return _core.plan(json.dumps(scenario),
                      None if max_expansions is None else _whole(max_expansions, "max_expansions", *_C_INT),
                      None if margin_m is None else _number(margin_m, "margin_m", -math.inf, math.inf))


def draw(scenario, episode=None, px_per_m=16.0, caption=""):
    """The bird's-eye drawing of a scenario, or of an episode over it
    (Env.episode()), as an H x W x 3 uint8 RGB array."""
    return _core.draw(json.dumps(scenario), "" if episode is None else json.dumps(episode), _number(px_per_m, "px_per_m", 1.0, 64.0), str(caption))


def eval_scenario_seed(seed, episode):
    """The scenario seed of held-out episode `episode` of `parkrl eval --seed`."""
    return _core.eval_scenario_seed(_whole(seed, "seed"), _whole(episode, "episode", 0, 2**31 - 1))
