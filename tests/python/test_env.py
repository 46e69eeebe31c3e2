"""parkrl.make: Gymnasium's API over a ParkingEnv, overrides, bad input."""
import json
import unittest

import numpy as np

import parkrl


class EnvApiTest(unittest.TestCase):
    def test_reset_and_step_follow_gymnasiums_api(self):
        env = parkrl.make("bay_normal")
        obs, info = env.reset(seed=3)
        self.assertEqual(obs.dtype, np.float32)
        self.assertEqual(obs.shape, env.observation_space.shape)
        self.assertEqual(info["level"], "bay_normal")
        self.assertEqual(env.action_space.shape, (2,))
        out = env.step(env.action_space.sample())
        self.assertEqual(len(out), 5)
        obs2, reward, terminated, truncated, info = out
        self.assertEqual(obs2.shape, obs.shape)
        self.assertIsInstance(reward, float)
        self.assertIsInstance(terminated, bool)
        self.assertIsInstance(truncated, bool)
        for key in ("success", "collision", "parked", "position_error_m", "episode_length"):
            self.assertIn(key, info)
        self.assertEqual(info["episode_length"], 1)
        self.assertIsNone(env.render())  # no render_mode
        env.close()
        with self.assertRaises(parkrl.InputError):
            env.step(np.zeros(2))

    def test_the_same_seed_gives_the_same_bytes(self):
        def run(seed):
            env = parkrl.make("bay", seed=0)
            obs, _ = env.reset(seed=seed)
            frames = [obs]
            for t in range(30):
                a = np.array([np.sin(0.3 * t), 0.6], dtype=np.float32)
                obs, _, term, trunc, _ = env.step(a)
                frames.append(obs)
                if term or trunc:
                    obs, _ = env.reset()
            return np.stack(frames).tobytes()
        self.assertEqual(run(5), run(5))
        self.assertNotEqual(run(5), run(6))

    def test_an_episode_ends_terminated_or_truncated_at_the_step_limit(self):
        env = parkrl.make("bay_easy", env={"max_steps": 7})
        env.reset(seed=1)
        for _ in range(7):
            _, _, terminated, truncated, info = env.step(np.zeros(2, dtype=np.float32))  # standing still
        self.assertFalse(terminated)
        self.assertTrue(truncated)
        self.assertEqual(info["episode_length"], 7)

    def test_render_gives_an_rgb_frame_of_the_lot(self):
        env = parkrl.make("bay_normal", render_mode="rgb_array")
        env.reset(seed=2)
        env.step(np.array([0.0, 0.5], dtype=np.float32))
        frame = env.render()
        self.assertEqual(frame.dtype, np.uint8)
        self.assertEqual(frame.ndim, 3)
        self.assertEqual(frame.shape[2], 3)
        self.assertGreater(frame.shape[0] * frame.shape[1], 100 * 100)
        self.assertGreater(len(np.unique(frame.reshape(-1, 3), axis=0)), 5)  # a drawing, not a blank
        self.assertEqual(len(env.episode()["steps"]), 2)

    def test_reset_options_choose_the_scenario(self):
        env = parkrl.make("bay_normal")
        s = parkrl.eval_scenario_seed(1000, 0)
        a, _ = env.reset(options={"scenario_seed": s})
        first = env.scenario
        b, _ = env.reset(options={"scenario_seed": s})
        np.testing.assert_array_equal(a, b)
        self.assertEqual(first["seed"], env.scenario["seed"])
        c, _ = env.reset(options={"scenario": first})
        np.testing.assert_array_equal(a, c)
        with self.assertRaisesRegex(parkrl.InputError, "unknown key"):
            env.reset(options={"level": 2})


class OverridesTest(unittest.TestCase):
    def test_env_keys_change_the_observation(self):
        ego = parkrl.make("bay_normal").observation_space.shape[0]
        slot = parkrl.make("bay_normal", env={"observation": "slot", "sensor": "lidar120"}).observation_space.shape[0]
        self.assertGreater(slot, ego + 100)  # 120 rays instead of 10, and the slot's corners
        # The car's poses 1 and 4 s back, 4 values each, after the layout's own.
        env = parkrl.make("bay_normal", env={"observation": "slot", "sensor": "lidar120",
                                             "pose_history_steps": [10, 40]})
        self.assertEqual(env.observation_space.shape[0], slot + 8)
        obs, _ = env.reset(seed=3)
        self.assertEqual(list(obs[-8:]), [0.0, 0.0, 1.0, 0.0] * 2)  # at the start: where the car is

    def test_scenario_keys_override_the_spec(self):
        sc = parkrl.generate("bay_normal", seed=4, occupancy={"probability": 0.0})[0]
        full = parkrl.generate("bay_normal", seed=4, occupancy={"probability": 0.9})[0]
        self.assertGreater(sum(1 for s in full["statics"] if s["kind"] == "parked_car"), 20)
        # A check after reading names the overrides, not a line of the file they are not in.
        with self.assertRaisesRegex(parkrl.InputError,
                                    r"bay_normal\.yaml with <keyword overrides of the scenario spec>: key 'occupancy\.probability'"):
            parkrl.generate("bay_normal", occupancy={"probability": 1.0})
        self.assertEqual(sum(1 for s in sc["statics"] if s.get("kind") == "parked_car"), 0)

    def test_a_wrong_env_key_is_a_located_input_error(self):
        with self.assertRaisesRegex(parkrl.InputError, r"<env= overrides>.*key 'env\.observaton': is not a known key"):
            parkrl.make("bay_normal", env={"observaton": "slot"})
        with self.assertRaisesRegex(parkrl.InputError, r"env\.max_steps"):
            parkrl.make("bay_normal", env={"max_steps": 0})

    def test_a_wrong_scenario_key_is_a_located_input_error(self):
        with self.assertRaisesRegex(parkrl.InputError, r"<keyword overrides of the scenario spec>.*probabilty"):
            parkrl.make("bay_normal", occupancy={"probabilty": 0.5})
        self.assertTrue(issubclass(parkrl.InputError, ValueError))

    def test_an_unknown_spec_names_the_shipped_tiers(self):
        with self.assertRaisesRegex(parkrl.InputError, "bay_normal"):
            parkrl.make("no_such_tier")


class BadActionsTest(unittest.TestCase):
    def setUp(self):
        self.env = parkrl.make("bay_easy")
        self.env.reset(seed=1)

    def test_bad_actions_raise_and_the_env_goes_on(self):
        for bad, pattern in [(np.zeros(3), "shape"), (np.array([np.nan, 0.0]), "NaN"), (np.array(["a", "b"]), "numbers"),
                             ([[0.0, 0.0]], "shape"), (np.array([np.inf, 0.0]), "NaN")]:
            with self.assertRaisesRegex(parkrl.InputError, pattern):
                self.env.step(bad)
        self.env.step([0.0, 0.0])  # a list, and float64: converted
        self.env.step(np.zeros(2, dtype=np.float64))

    def test_out_of_range_actions_are_clipped_as_in_cpp(self):
        env_a, env_b = parkrl.make("bay_easy"), parkrl.make("bay_easy")
        env_a.reset(seed=1)
        env_b.reset(seed=1)
        a = env_a.step(np.array([5.0, -7.0]))[0]
        b = env_b.step(np.array([1.0, -1.0]))[0]
        np.testing.assert_array_equal(a, b)


if __name__ == "__main__":
    unittest.main()
