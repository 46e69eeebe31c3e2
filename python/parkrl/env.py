"""One parking environment with Gymnasium's API (docs/python.md)."""
import json

from . import _core
from ._checks import float_array
from ._source import _whole, source
from .spaces import _gym, box

_Base = _gym.Env if _gym is not None else object


class Env(_Base):
    """A ParkingEnv: reset(seed, options) -> (obs, info); step(action) ->
    (obs, reward, terminated, truncated, info); render() -> H x W x 3 uint8
    in "rgb_array" mode.

    reset's options: {"scenario_seed": s} draws that scenario of the spec
    (eval_scenario_seed(seed, i) gives `parkrl eval`'s), {"scenario": dict}
    drives a given one (generate()'s)."""

    metadata = {"render_modes": ["rgb_array"], "render_fps": 10}

    def __init__(self, spec, *, render_mode=None, seed=0, env=None, run=None, checkpoint=None, occupancy_seed=1,
                 **overrides):
        if render_mode not in (None, "rgb_array"):
            raise _core.InputError(f"render_mode must be None or 'rgb_array', found {render_mode!r}")
        self.render_mode = render_mode
        self._env = _core.Env(source(spec, env, run, checkpoint, occupancy_seed, **overrides),
                              _whole(seed, "seed"), render_mode is not None)
        s = self._env.spec
        self._action_shape = (s.action_size,)
        self.observation_space = box(s.observation_low, s.observation_high)
        self.action_space = box(s.action_low, s.action_high)
        self.metadata = dict(self.metadata, render_fps=round(1.0 / s.control_period_s))
        self.max_episode_steps = s.max_steps

    def reset(self, *, seed=None, options=None):
        options = dict(options or {})
        scenario_seed = options.pop("scenario_seed", None)
        scenario = options.pop("scenario", None)
        if options:
            raise _core.InputError(f"reset options: unknown key(s) {sorted(options)}; known: scenario_seed, scenario")
        if scenario_seed is not None and scenario is not None:
            raise _core.InputError("reset options: give at most one of scenario_seed and scenario")
        obs = self._live().reset(
            seed=None if seed is None else _whole(seed, "seed"),
            scenario_seed=None if scenario_seed is None else _whole(scenario_seed, "scenario_seed"),
            scenario_json="" if scenario is None else json.dumps(scenario))
        return obs, {"level": self._env.level}

    def step(self, action):
        return self._live().step(float_array(action, self._action_shape, "action"))

    def render(self):
        if self.render_mode != "rgb_array":
            return None
        return self._live().render()

    def close(self):
        self._env = None

    @property
    def scenario(self):
        """The current episode's scenario, as generate() returns them."""
        return json.loads(self._live().scenario_json())

    def episode(self):
        """The episode so far, step by step (render_mode set: it is recorded)."""
        return json.loads(self._live().episode_json())

    @property
    def unwrapped(self):
        return self

    def _live(self):
        if self._env is None:
            raise _core.InputError("the env is closed")
        return self._env


def make(spec, **kwargs):
    """An Env for a spec file or a shipped tier ("bay_normal").

    Keywords: render_mode, seed, env (a dict of run-file env: keys, e.g.
    {"observation": "slot", "sensor": "lidar120"}), run (a run file whose
    env: block to use), checkpoint (a run folder: its training env),
    occupancy_seed, and any scenario spec key as an override
    (slot_width_m=[2.4, 2.6], parked_fraction=0.5, ...)."""
    return Env(spec, **kwargs)
