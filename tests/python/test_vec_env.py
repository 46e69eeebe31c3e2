"""parkrl.VecEnv: the C++ VecEnv's bytes, batched arrays, same-step autoreset."""
import unittest

import numpy as np

import parkrl
from parkrl import _core
from parkrl._source import source


def actions(steps, n, seed=0):
    rng = np.random.default_rng(seed)
    return rng.uniform(-1.0, 1.0, size=(steps, n, 2)).astype(np.float32)


class VecEnvTest(unittest.TestCase):
    def test_the_bytes_are_the_cpp_vecenvs_whatever_the_threads(self):
        acts = actions(60, 4)
        reference = _core._reference_rollout(source("bay"), 4, 11, 1, acts)
        for threads in (1, 2):
            vec = parkrl.VecEnv("bay", num_envs=4, threads=threads, seed=11)
            obs, _ = vec.reset()
            frames = [obs]
            for a in acts:
                frames.append(vec.step(a)[0])
            self.assertEqual(np.stack(frames).tobytes(), reference.tobytes(), f"threads={threads}")

    def test_batches_and_same_step_autoreset(self):
        vec = parkrl.VecEnv("bay_easy", num_envs=3, threads=2, seed=1, env={"max_steps": 5})
        obs, _ = vec.reset()
        self.assertEqual(obs.shape, (3, vec.single_observation_space.shape[0]))
        self.assertEqual(vec.action_space.shape, (3, 2))
        for t in range(5):
            obs, rewards, terminated, truncated, info = vec.step(np.zeros((3, 2), dtype=np.float32))
        self.assertEqual(rewards.shape, (3,))
        self.assertTrue(truncated.all())
        self.assertTrue(info["_final_observation"].all())
        self.assertEqual(info["episode_length"].tolist(), [5, 5, 5])
        # The finished episode's last observation differs from the new episode's first.
        self.assertFalse(np.array_equal(info["final_observation"], obs))
        obs2, _, _, truncated, info = vec.step(np.zeros((3, 2), dtype=np.float32))
        self.assertFalse(truncated.any())
        self.assertFalse(info["_final_observation"].any())

    def test_bad_batches_raise(self):
        vec = parkrl.VecEnv("bay_easy", num_envs=2, threads=1)
        vec.reset()
        with self.assertRaisesRegex(parkrl.InputError, "shape"):
            vec.step(np.zeros((3, 2)))
        with self.assertRaisesRegex(parkrl.InputError, "NaN"):
            vec.step(np.full((2, 2), np.nan))
        with self.assertRaisesRegex(parkrl.InputError, "num_envs"):
            parkrl.VecEnv("bay_easy", num_envs=10**9)


if __name__ == "__main__":
    unittest.main()
