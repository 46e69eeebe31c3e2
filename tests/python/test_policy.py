"""parkrl.load_policy: the shipped checkpoint's deterministic actions, as `parkrl eval` takes them."""
import json
import os
import subprocess
import tempfile
import unittest

import numpy as np

import parkrl
from parkrl._source import shipped_dir

MODEL = shipped_dir("models", "planner_free")
SEED = 1000
EPISODES = 2


class PolicyTest(unittest.TestCase):
    def test_the_policy_drives_as_parkrl_eval_does(self):
        binary = os.environ.get("PARKRL_BINARY")
        if not binary:
            self.skipTest("PARKRL_BINARY is not set (ctest sets it)")
        policy = parkrl.load_policy(MODEL)
        self.assertEqual(policy.action_size, 2)
        env = policy.make_env("bay_normal", seed=SEED, occupancy_seed=SEED, render_mode="rgb_array")
        with tempfile.TemporaryDirectory() as d:
            out = os.path.join(d, "eval")
            subprocess.run([binary, "eval", "--checkpoint", MODEL, "--scenario", parkrl.spec_path("bay_normal"),
                            "--episodes", str(EPISODES), "--seed", str(SEED), "--deterministic", "--out", out],
                           check=True, capture_output=True)
            for i in range(EPISODES):
                with open(os.path.join(out, "episodes", f"episode_{i:03d}.json")) as f:
                    expected = json.load(f)
                obs, _ = env.reset(options={"scenario_seed": parkrl.eval_scenario_seed(SEED, i)})
                done = False
                while not done:
                    obs, _, terminated, truncated, info = env.step(policy(obs))
                    done = terminated or truncated
                got = env.episode()
                self.assertEqual(len(got["steps"]), len(expected["steps"]), f"episode {i}")
                self.assertEqual(got["outcome"], expected["outcome"])
                for a, b in zip(got["steps"], expected["steps"]):
                    np.testing.assert_allclose(a["action"], b["action"], atol=1e-9)
                    np.testing.assert_allclose([a["x"], a["y"]], [b["x"], b["y"]], atol=1e-9)

    def test_batches_and_single_observations(self):
        policy = parkrl.load_policy(MODEL)
        obs = np.zeros((3, policy.observation_size), dtype=np.float32)
        batch = policy(obs)
        self.assertEqual(batch.shape, (3, 2))
        # Eigen multiplies a batch of one by another kernel than a batch of three: the last bits may differ.
        np.testing.assert_allclose(policy(obs[0]), batch[0], atol=1e-6)
        self.assertTrue(np.all(np.abs(batch) <= 1.0))
        with self.assertRaisesRegex(parkrl.InputError, "shape"):
            policy(np.zeros((3, 5)))

    def test_the_onnx_export_is_a_valid_model_of_the_policy(self):
        import onnx
        import onnx.numpy_helper
        policy = parkrl.load_policy(MODEL)
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, "actor.onnx")
            policy.export_onnx(path)
            model = onnx.load(path)
        onnx.checker.check_model(model)
        self.assertEqual([i.name for i in model.graph.input], ["observation"])
        self.assertEqual([o.name for o in model.graph.output], ["action"])
        dims = model.graph.input[0].type.tensor_type.shape.dim
        self.assertEqual((dims[0].dim_param, dims[1].dim_value), ("batch", policy.observation_size))
        # Its actions are checked against a runtime in tests/trainer/export/onnx_export_test.cpp (OpenCV's dnn).
        w = {t.name: onnx.numpy_helper.to_array(t) for t in model.graph.initializer}
        self.assertEqual(w["actor.0.weight"].shape, (256, policy.observation_size))

    def test_a_missing_or_damaged_checkpoint_is_an_input_error(self):
        with tempfile.TemporaryDirectory() as d:
            with self.assertRaises(parkrl.InputError):
                parkrl.load_policy(d)
            ck = os.path.join(d, "checkpoint")
            os.makedirs(ck)
            for name in ("state.json", "model.safetensors"):
                with open(os.path.join(MODEL, "checkpoint", name), "rb") as f:
                    data = f.read()
                with open(os.path.join(ck, name), "wb") as f:
                    f.write(data[: len(data) // 2] if name.endswith("safetensors") else data)
            with self.assertRaises(parkrl.InputError):
                parkrl.load_policy(d)


if __name__ == "__main__":
    unittest.main()
