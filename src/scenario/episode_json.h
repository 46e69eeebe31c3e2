// Episodes <-> JSON ("parkrl.episode.v1") and to CSV for plotting.
#pragma once

#include <string>

#include "scenario/episode.h"

namespace parkrl {

std::string episode_to_json(const Episode& e);
// `file` names the text in messages; a missing key is an InputError.
Episode episode_from_json(const std::string& text, const std::string& file);
// One row per step: time_s,x_m,y_m,heading_rad,speed_m_s,steer_rad,gear,reward,min_range_m,clearance_m,a0,a1,...
std::string episode_to_csv(const Episode& e);

}  // namespace parkrl
