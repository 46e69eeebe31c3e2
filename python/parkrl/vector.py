"""Many parking environments stepped in parallel in C++ (docs/python.md).

Autoreset is same-step: an env whose episode ends is reset within that
step; the returned observation is the new episode's first, and
info["final_observation"][i] (where info["_final_observation"][i]) is the
last one of the finished episode, as the C++ VecEnv and Gymnasium 0.29's
vector envs do."""
from . import _core
from ._checks import float_array
from ._source import _C_INT, _whole, source
from .spaces import box


class VecEnv:
    """num_envs ParkingEnvs on `threads` threads (0: one per core). Env i's
    scenarios come from (seed, i): the bytes do not depend on the threads."""

    def __init__(self, spec, num_envs=16, threads=0, *, seed=0, env=None, run=None, checkpoint=None,
                 occupancy_seed=1, **overrides):
        self._source = source(spec, env, run, checkpoint, occupancy_seed, **overrides)
        self._threads = _whole(threads, "threads", *_C_INT)  # bounded by the C++ VecEnv
        self.num_envs = _whole(num_envs, "num_envs", *_C_INT)
        self._vec = _core.VecEnv(self._source, self.num_envs, _whole(seed, "seed"), self._threads)
        s = self._vec.spec
        self._action_shape = (self.num_envs, s.action_size)
        self.single_observation_space = box(s.observation_low, s.observation_high)
        self.single_action_space = box(s.action_low, s.action_high)
        self.observation_space = box(s.observation_low, s.observation_high, self.num_envs)
        self.action_space = box(s.action_low, s.action_high, self.num_envs)
        self.max_episode_steps = s.max_steps
        self.control_period_s = s.control_period_s

    @property
    def threads(self):
        return self._live().threads

    def reset(self, *, seed=None, options=None):
        """Every env's new episode; a seed rebuilds the envs on that seed."""
        if options:
            raise _core.InputError(f"reset options: VecEnv takes none, found {sorted(options)}")
        if seed is not None:
            self._vec = _core.VecEnv(self._source, self.num_envs, _whole(seed, "seed"), self._threads)
        return self._live().reset(), {}

    def step(self, actions):
        return self._live().step(float_array(actions, self._action_shape, "actions"))

    def close(self):
        self._vec = None

    def _live(self):
        if self._vec is None:
            raise _core.InputError("the VecEnv is closed")
        return self._vec
