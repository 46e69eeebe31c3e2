#include "sim/parking_check.h"

#include <cmath>

namespace parkrl {

double signed_heading_error_rad(double heading_rad, const std::vector<double>& goal_headings_rad) {
  double best = kPi + 1.0;
  for (double goal : goal_headings_rad) {
    const double e = wrap_angle_rad(goal - heading_rad);
    if (std::abs(e) < std::abs(best)) best = e;
  }
  return goal_headings_rad.empty() ? 0.0 : best;
}

double heading_error_rad(double heading_rad, const std::vector<double>& goal_headings_rad) {
  return goal_headings_rad.empty() ? kPi : std::abs(signed_heading_error_rad(heading_rad, goal_headings_rad));
}

ParkingCheck check_parking(const OrientedBox& footprint, double speed_m_s, const ScenarioTarget& target,
                           const ParkingCriteria& criteria) {
  ParkingCheck c;
  c.inside_fraction = intersection_area_m2(footprint, target.box) / footprint.area_m2();
  c.position_error_m = (footprint.centre_m - target.box.centre_m).norm();
  c.heading_error_rad = heading_error_rad(footprint.heading_rad, target.goal_headings_rad);
  const OrientedBox trigger{target.box.centre_m, target.box.heading_rad, criteria.trigger_size_m,
                            criteria.trigger_size_m};
  c.trigger_touched = overlaps(footprint, trigger);
  c.parked = c.inside_fraction >= criteria.min_inside_fraction &&
             c.heading_error_rad <= deg_to_rad(criteria.max_heading_error_deg) &&
             std::abs(speed_m_s) < criteria.max_speed_m_s;
  return c;
}

}  // namespace parkrl
