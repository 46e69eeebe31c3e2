"""parkrl.generate, export_sumo, plan, draw: the CLI's generator and planner from Python."""
import json
import os
import subprocess
import tempfile
import unittest
import xml.etree.ElementTree as ET

import numpy as np

import parkrl


class ScenariosTest(unittest.TestCase):
    def test_generate_gives_parkrl_generates_scenarios(self):
        scenarios = parkrl.generate("bay_normal", seed=7, count=2)
        self.assertEqual(len(scenarios), 2)
        self.assertNotEqual(scenarios[0]["seed"], scenarios[1]["seed"])
        binary = os.environ.get("PARKRL_BINARY")
        if not binary:
            self.skipTest("PARKRL_BINARY is not set (ctest sets it)")
        with tempfile.TemporaryDirectory() as d:
            out = os.path.join(d, "gen")
            subprocess.run([binary, "generate", "--scenario", parkrl.spec_path("bay_normal"), "--seed", "7", "--count", "1",
                            "--out", out], check=True, capture_output=True)
            with open(os.path.join(out, "scenario_0000.json")) as f:
                self.assertEqual(json.load(f), scenarios[0])

    def test_count_is_bounded(self):
        with self.assertRaisesRegex(parkrl.InputError, "count"):
            parkrl.generate("bay", count=0)

    def test_export_writes_sumo_files(self):
        sc = parkrl.generate("bay_easy", seed=1)[0]
        with tempfile.TemporaryDirectory() as d:
            files = parkrl.export_sumo(sc, d, "lot")
            for key in ("net", "additional", "routes", "config"):
                self.assertTrue(os.path.isfile(files[key]), key)
            spaces = ET.parse(files["additional"]).getroot().iter("parkingArea")
            self.assertEqual(sum(1 for _ in spaces), len(sc["slots"]))

    def test_plan_finds_a_path_into_the_slot(self):
        sc = parkrl.generate("bay_easy", seed=3)[0]
        p = parkrl.plan(sc)
        self.assertTrue(p["found"], p["why_not"])
        self.assertEqual(p["poses"].shape[1], 3)
        self.assertEqual(len(p["gears"]), len(p["poses"]))
        np.testing.assert_allclose(p["poses"][0], [sc["start"]["x_m"], sc["start"]["y_m"], sc["start"]["heading_rad"]],
                                   atol=1e-9)
        centre = sc["target"]["box"]["centre_m"]
        self.assertLess(np.hypot(p["poses"][-1][0] - centre[0], p["poses"][-1][1] - centre[1]), 0.5)
        self.assertEqual(parkrl.plan(sc)["poses"].tobytes(), p["poses"].tobytes())  # an expansion count, not a clock
        starved = parkrl.plan(sc, max_expansions=1)
        self.assertFalse(starved["found"])
        with self.assertRaisesRegex(parkrl.InputError, "max_expansions"):
            parkrl.plan(sc, max_expansions=10**9)

    def test_a_broken_scenario_is_an_input_error(self):
        with self.assertRaises(parkrl.InputError):
            parkrl.plan({"format": "parkrl.scenario.v1"})

    def test_draw_gives_an_rgb_image(self):
        sc = parkrl.generate("parallel_normal", seed=2)[0]
        img = parkrl.draw(sc, px_per_m=8)
        self.assertEqual(img.dtype, np.uint8)
        self.assertEqual(img.shape[2], 3)


if __name__ == "__main__":
    unittest.main()
