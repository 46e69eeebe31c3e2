#include "env/reward.h"

#include <cmath>

namespace parkrl {

double pose_potential(const RewardConfig& c, double distance_m, double heading_error_rad, double inside_fraction,
                      double speed_m_s) {
  return -distance_m - c.pose_heading_weight_per_rad * std::abs(heading_error_rad) +
         inside_fraction * (c.pose_inside_weight - c.pose_speed_weight_per_m_s * std::abs(speed_m_s));
}

double reward(RewardKind kind, const RewardConfig& c, const RewardInput& in) {
  if (kind == RewardKind::kPose) {
    // Shaping F = gamma * phi(s') - phi(s) (Ng et al. 1999). At a terminal
    // step phi(s') is kept rather than set to 0: with 0, crashing far from
    // the slot would earn +distance.
    const double shaping = c.pose_shaping_scale * (c.pose_shaping_gamma * in.potential_after - in.potential_before);
    double r = shaping - c.pose_time_cost;
    if (in.standing && !in.success) r -= c.pose_standing_cost;
    if (in.success) r += c.pose_success;
    if (in.crashed) r += c.pose_collision;
    return r;
  }
  if (in.success) return c.success;
  if (in.crashed) return c.collision;
  switch (kind) {
    case RewardKind::kGor: return c.living;
    case RewardKind::kDpr: return c.dpr_beta - c.dpr_alpha_per_m * in.distance_m;
    case RewardKind::kMar: return in.milestone_reached ? c.mar_zeta - in.distance_m : c.living;
    case RewardKind::kPose: break;
  }
  return 0.0;
}

}  // namespace parkrl
