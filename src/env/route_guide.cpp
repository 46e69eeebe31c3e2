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

RouteGuide::RouteGuide(const VehicleParams& vehicle, const GuideConfig& config)
    : vehicle_(vehicle),
      config_(config),
      planner_(guide_planner_config(config), guide_fallback_config(config)),
      tracker_(vehicle, guide_tracker_config()) {}

RouteGuide::~RouteGuide() = default;

void RouteGuide::begin(const Scenario& scenario, const VehicleState& state, double dt_s) {
  planner_.begin(scenario, vehicle_);
  replans_ = 0;
  replan(state);
  update(state, dt_s);
}

void RouteGuide::replan(const VehicleState& state) {
  plan_ = planner_.plan(state.pose);
  tracker_.set_path(plan_.found ? plan_.path.poses : std::vector<GearPose>{});
}

void RouteGuide::update(const VehicleState& state, double dt_s) {
  moving_off_route_ = false;
  if (!plan_.found) {
    command_ = TrackerCommand{};
    return;
  }
  command_ = tracker_.command(state.pose, state.speed_m_s, state.steer_rad, dt_s);
  if (!command_.off_track || replans_ >= config_.max_replans) return;
  if (command_.slow_to_replan) {
    ++replans_;
    replan(state);
    command_ = plan_.found ? tracker_.command(state.pose, state.speed_m_s, state.steer_rad, dt_s) : TrackerCommand{};
  } else {
    moving_off_route_ = true;
  }
}

double RouteGuide::expert_speed_m_s() const { return moving_off_route_ || !plan_.found ? 0.0 : command_.speed_m_s; }

void RouteGuide::write_features(const Pose2& car_centre, float* out) const {
  std::fill(out, out + kGuideFeatureCount, 0.0f);
  int k = 0;
  out[k++] = sign1(plan_.found);
  if (!plan_.found) return;
  const PathTracker::Preview p = tracker_.preview();
  out[k++] = static_cast<float>(p.gear);
  out[k++] = sign1(p.last_segment);
  out[k++] = sign1(p.tight_ahead);
  out[k++] = clip1(p.remaining_m / kFeatureScaleM);
  out[k++] = clip1(p.remaining_m / kFineScaleM);
  const Pose2 rear = rear_axle_pose(car_centre, vehicle_.wheelbase_m);
  const double c = std::cos(rear.heading_rad);
  const double s = std::sin(rear.heading_rad);
  for (double ahead_m : kAheadM) {
    const Pose2 q = tracker_.rear_ahead(ahead_m);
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
