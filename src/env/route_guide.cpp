#include "env/route_guide.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "plan/rear_axle.h"

namespace parkrl {

namespace {

// The route points shown, metres ahead of the car's progress along the
// segment being driven: the tracker's feedback point, its curvature preview
// and the braking distance to a cusp at cruise speed.
constexpr std::array<double, 6> kAheadM = {0.0, 0.5, 1.0, 2.0, 3.0, 4.5};
// Positions and remaining distance are divided by this and clipped to [-1, 1].
constexpr double kFeatureScaleM = 5.0;
// The remaining distance once more at a fine scale: where to stop.
constexpr double kFineScaleM = 0.5;

}  // namespace

// The guide's tracker differs from the planner driver's where a learner
// imitates it (docs/learned_parker.md, "Who teaches it", has the
// measurements): a regressed speed near the env's stop dead band stalls the
// car, so the least creeping speed is twice the driver's; a regressed stop
// smears short of a cusp, so a standing car ends its segment within 30 cm
// of the end (a moving car still drives on to 3 cm, so the last cusp of a
// tight parallel slot is reached aligned); and the learner cannot see a
// timer, so at a cusp the wheels turn in place for as long as it takes
// until they are within 0.25 rad of the wanted angle.

TrackerConfig guide_tracker_config() {
  TrackerConfig c;
  c.creep_m_s = 0.3;
  c.standing_tolerance_m = 0.3;
  c.max_steer_wait_s = std::numeric_limits<double>::infinity();
  c.steer_ready_rad = 0.25;
  return c;
}

namespace {

float clip1(double v) { return static_cast<float>(std::clamp(v, -1.0, 1.0)); }
float sign1(bool b) { return b ? 1.0f : -1.0f; }

}  // namespace

PlannerConfig guide_planner_config(const GuideConfig& config) {
  PlannerConfig c;
  c.max_expansions = config.max_expansions;
  c.margin_m = config.margin_m;
  c.slot_margin_m = config.slot_margin_m;
  c.max_time_s = std::numeric_limits<double>::infinity();  // the count decides
  return c;
}

PlannerConfig guide_fallback_config(const GuideConfig& config) {
  PlannerConfig c;  // the planner driver's clearances
  c.max_expansions = config.max_expansions;
  c.max_time_s = std::numeric_limits<double>::infinity();
  return c;
}

RoutePlannerConfig guide_route_config(const GuideConfig& config) {
  RoutePlannerConfig c;
  c.planner = guide_planner_config(config);
  c.fallback = guide_fallback_config(config);
  c.tracker = guide_tracker_config();
  c.max_replans = config.max_replans;
  return c;
}

RouteGuide::RouteGuide(const VehicleParams& vehicle, const GuideConfig& config)
    : vehicle_(vehicle), route_(vehicle, guide_route_config(config)) {}

RouteGuide::~RouteGuide() = default;

void RouteGuide::begin(const Scenario& scenario, const VehicleState& state, double dt_s) {
  route_.begin(scenario);
  route_.plan(state.pose);
  update(state, dt_s);
}

void RouteGuide::update(const VehicleState& state, double dt_s) {
  command_ = route_.command(state.pose, state.speed_m_s, state.steer_rad, dt_s);
}

void RouteGuide::write_features(const Pose2& car_centre, float* out) const {
  std::fill(out, out + kGuideFeatureCount, 0.0f);
  int k = 0;
  out[k++] = sign1(route_.has_route());
  if (!route_.has_route()) return;
  const PathTracker& tracker = route_.tracker();
  const PathTracker::Preview p = tracker.preview();
  out[k++] = static_cast<float>(p.gear);
  out[k++] = sign1(p.last_segment);
  out[k++] = sign1(p.tight_ahead);
  out[k++] = clip1(p.remaining_m / kFeatureScaleM);
  out[k++] = clip1(p.remaining_m / kFineScaleM);
  const Pose2 rear = rear_axle_pose(car_centre, vehicle_.wheelbase_m);
  const double c = std::cos(rear.heading_rad);
  const double s = std::sin(rear.heading_rad);
  for (double ahead_m : kAheadM) {
    const Pose2 q = tracker.rear_ahead(ahead_m);
    const double dx = q.x_m - rear.x_m;
    const double dy = q.y_m - rear.y_m;
    const double dpsi = wrap_angle_rad(q.heading_rad - rear.heading_rad);
    out[k++] = clip1((c * dx + s * dy) / kFeatureScaleM);
    out[k++] = clip1((-s * dx + c * dy) / kFeatureScaleM);
    out[k++] = clip1(std::cos(dpsi));
    out[k++] = clip1(std::sin(dpsi));
  }
}

}  // namespace parkrl
