#include "scenario/vehicle_yaml.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "scenario/vehicle_presets.h"
#include "test_paths.h"

namespace parkrl {
namespace {

TEST(VehicleYamlTest, ShippedFilesEqualTheBuiltInPresets) {
  for (const std::string& name : vehicle_preset_names()) {
    EXPECT_EQ(load_vehicle_yaml(test::source_path("scenarios/vehicles/" + name + ".yaml")),
              vehicle_preset(name, "test"))
        << name;
  }
  for (const std::string& name : sensor_preset_names()) {
    const RayLayout file = load_ray_layout_yaml(test::source_path("scenarios/sensors/" + name + ".yaml"));
    const RayLayout preset = ray_layout_preset(name, "test");
    ASSERT_EQ(file.rays.size(), preset.rays.size()) << name;
    for (size_t i = 0; i < file.rays.size(); ++i) {
      EXPECT_NEAR(file.rays[i].angle_rad, preset.rays[i].angle_rad, 1e-12) << name << " ray " << i;
    }
    EXPECT_EQ(file.max_range_m, preset.max_range_m);
    EXPECT_EQ(file.mount_height_m, preset.mount_height_m);
  }
}

TEST(VehicleYamlTest, RoundTripsThroughYaml) {
  VehicleParams v = vehicle_preset("rarlap", "test");
  v.drive = DriveAxle::kAll;
  v.tyre_friction = 0.8;
  EXPECT_EQ(parse_vehicle_yaml(vehicle_to_yaml(v), "rt.yaml"), v);
  RayLayout l = ring_layout("ring7", 7, 12.5, 0.4);
  l.noise_std_m = 0.02;
  l.rays[3].x_m = 1.25;
  const RayLayout back = parse_ray_layout_yaml(ray_layout_to_yaml(l), "rt.yaml");
  EXPECT_EQ(back.name, l.name);
  EXPECT_EQ(back.noise_std_m, 0.02);
  ASSERT_EQ(back.rays.size(), 7u);
  EXPECT_EQ(back.rays[3].x_m, 1.25);
  EXPECT_NEAR(back.rays[6].angle_rad, l.rays[6].angle_rad, 1e-12);
}

TEST(VehicleYamlTest, APresetWithOverrides) {
  const VehicleParams v = parse_vehicle_yaml("preset: rarlap\nchassis_mass_kg: 1200\n", "car.yaml");
  EXPECT_EQ(v.chassis_mass_kg, 1200.0);
  EXPECT_EQ(v.length_m, 4.0);
}

TEST(VehicleYamlTest, BadValuesNameFileLineAndKey) {
  EXPECT_EQ(test::message_of([] { parse_vehicle_yaml("name: x\nchassis_mass_kg: -5\n", "car.yaml"); }),
            "car.yaml:2: key 'chassis_mass_kg': must be > 0, found -5");
  EXPECT_EQ(test::message_of([] { parse_vehicle_yaml("name: x\nwheel_base_m: 2.7\n", "car.yaml"); }),
            "car.yaml:2: key 'wheel_base_m': is not a known key");
  EXPECT_EQ(test::message_of([] { parse_vehicle_yaml("length_m: four\n", "car.yaml"); }),
            "car.yaml:1: key 'length_m': must be a number, found 'four'");
  EXPECT_EQ(test::message_of([] { parse_vehicle_yaml("wheelbase_m: 5\n", "car.yaml"); }),
            "car.yaml:1: key 'wheelbase_m': must be shorter than length_m");
  EXPECT_EQ(test::message_of([] { parse_vehicle_yaml("preset: truck\n", "car.yaml"); }),
            "car.yaml: key 'vehicle': unknown preset 'truck' (known: rarlap, passenger)");
  EXPECT_EQ(test::message_of([] { parse_vehicle_yaml("drive: middle\n", "car.yaml"); }),
            "car.yaml:1: key 'drive': must be one of rear, front, all, found 'middle'");
  EXPECT_EQ(test::message_of([] { parse_ray_layout_yaml("name: s\nring: {count: 0}\n", "s.yaml"); }),
            "s.yaml:2: key 'ring.count': must be in [1, 4096]");
  EXPECT_EQ(test::message_of([] { parse_ray_layout_yaml("name: s\nrays: [{angle: 3}]\n", "s.yaml"); }),
            "s.yaml:2: key 'rays[0].angle_deg': is required");
  EXPECT_EQ(test::message_of([] { parse_ray_layout_yaml("name: s\n", "s.yaml"); }),
            "s.yaml:1: key 'rays': no rays: give 'preset', 'ring' or 'rays'");
  EXPECT_EQ(test::message_of([] { parse_ray_layout_yaml("preset: rarlap\ndropout: 1.5\n", "s.yaml"); }),
            "s.yaml:2: key 'dropout': must be in [0, 1)");
}

}  // namespace
}  // namespace parkrl
