// The one-line caption under which an episode is drawn (eval, drive, render).
#pragma once

#include <cstdio>
#include <string>

#include "scenario/episode.h"

namespace parkrl {

inline std::string episode_caption(const Episode& e, const std::string& prefix = "") {
  char b[200];
  std::snprintf(b, sizeof(b), "%s%s  %zu steps  err %.2f m %.1f deg  return %.1f", prefix.c_str(), to_string(e.outcome),
                e.steps.empty() ? size_t{0} : e.steps.size() - 1, e.final_position_error_m, e.final_heading_error_deg,
                e.episode_return);
  return b;
}

}  // namespace parkrl
