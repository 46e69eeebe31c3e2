#include "env/action_map.h"

#include <algorithm>
#include <cmath>

namespace parkrl {

double full_action_steer_rad(const VehicleParams& vehicle, double steer_action) {
  return steer_action * vehicle.max_steer_rad;
}

double full_action_speed_m_s(const EnvConfig& config, double speed_action) {
  const double band = config.full_stop_deadband;
  const double share = std::abs(speed_action) <= band ? 0.0 : (std::abs(speed_action) - band) / (1.0 - band);
  return speed_action >= 0.0 ? share * config.full_max_speed_m_s : -share * config.full_max_reverse_m_s;
}

void command_to_full_action(const EnvConfig& config, const VehicleParams& vehicle, double steer_rad,
                            double speed_m_s, float* action) {
  action[0] = static_cast<float>(std::clamp(steer_rad / vehicle.max_steer_rad, -1.0, 1.0));
  const double band = config.full_stop_deadband;
  if (speed_m_s == 0.0) {
    action[1] = 0.0f;
  } else if (speed_m_s > 0.0) {
    action[1] = static_cast<float>(std::clamp(band + (1.0 - band) * speed_m_s / config.full_max_speed_m_s, 0.0, 1.0));
  } else {
    action[1] = static_cast<float>(std::clamp(-band + (1.0 - band) * speed_m_s / config.full_max_reverse_m_s, -1.0, 0.0));
  }
}

}  // namespace parkrl
