"""Trained policies from run folders (docs/python.md)."""
import os

import numpy as np

from . import _core
from ._checks import float_array


class Policy:
    """A checkpoint's policy: policy(obs) -> actions, the deterministic
    actions `parkrl eval` takes. obs: (n, observation_size) or one
    observation (observation_size,)."""

    def __init__(self, checkpoint):
        self.checkpoint = os.fspath(checkpoint)
        self._p = _core.Policy(self.checkpoint)
        self.observation_size = self._p.observation_size
        self.action_size = self._p.action_size
        self.algo = self._p.algo
        self.vehicle = self._p.vehicle
        self.config_yaml = self._p.config_yaml

    def __call__(self, observations):
        obs = np.asarray(observations)
        single = obs.ndim == 1
        shape = (self.observation_size,) if single else (obs.shape[0] if obs.ndim else 0, self.observation_size)
        actions = self._p.act(float_array(obs, shape, "observations").reshape(-1, self.observation_size))
        return actions[0] if single else actions

    def export_onnx(self, path):
        """Writes the policy as an ONNX model: input "observation" [batch,
        observation_size], output "action" [batch, action_size] (as `parkrl
        export --onnx`)."""
        self._p.export_onnx(os.fspath(path))

    def make_env(self, spec, **kwargs):
        """An Env on `spec` in this policy's training env configuration."""
        from .env import Env
        return Env(spec, checkpoint=self.checkpoint, **kwargs)


def load_policy(checkpoint):
    return Policy(checkpoint)
