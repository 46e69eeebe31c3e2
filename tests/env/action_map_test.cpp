// Full control's one action map (env/action_map.h): the experts' inverse
// round-trips through the forward map that the env steps with.
#include "env/action_map.h"

#include <gtest/gtest.h>

#include <cmath>

namespace parkrl {
namespace {

TEST(ActionMap, CommandsRoundTripThroughTheEnvsMap) {
  EnvConfig cfg;
  VehicleParams car;
  float a[2];
  for (double steer : {-car.max_steer_rad, -0.2, 0.0, 0.3, car.max_steer_rad}) {
    for (double v : {-cfg.full_max_reverse_m_s, -0.3, -0.01, 0.0, 0.01, 0.2, 1.5, cfg.full_max_speed_m_s}) {
      command_to_full_action(cfg, car, steer, v, a);
      EXPECT_NEAR(full_action_steer_rad(car, a[0]), steer, 1e-6) << steer;
      EXPECT_NEAR(full_action_speed_m_s(cfg, a[1]), v, 1e-5) << v;
    }
  }
}

TEST(ActionMap, TheDeadBandStopsAndTheEndsAreTheMaxima) {
  EnvConfig cfg;
  cfg.full_stop_deadband = 0.2;
  cfg.full_max_speed_m_s = 2.0;
  cfg.full_max_reverse_m_s = 1.0;
  EXPECT_DOUBLE_EQ(full_action_speed_m_s(cfg, 0.2), 0.0);
  EXPECT_DOUBLE_EQ(full_action_speed_m_s(cfg, -0.2), 0.0);
  EXPECT_DOUBLE_EQ(full_action_speed_m_s(cfg, 0.6), 1.0);  // half way through (0.2, 1]
  EXPECT_DOUBLE_EQ(full_action_speed_m_s(cfg, 1.0), 2.0);
  EXPECT_DOUBLE_EQ(full_action_speed_m_s(cfg, -1.0), -1.0);
}

TEST(ActionMap, CommandsBeyondTheLimitsClipToTheActionBox) {
  EnvConfig cfg;
  VehicleParams car;
  float a[2];
  command_to_full_action(cfg, car, 3.0 * car.max_steer_rad, 10.0, a);
  EXPECT_FLOAT_EQ(a[0], 1.0f);
  EXPECT_FLOAT_EQ(a[1], 1.0f);
  command_to_full_action(cfg, car, -3.0 * car.max_steer_rad, -10.0, a);
  EXPECT_FLOAT_EQ(a[0], -1.0f);
  EXPECT_FLOAT_EQ(a[1], -1.0f);
}

}  // namespace
}  // namespace parkrl
