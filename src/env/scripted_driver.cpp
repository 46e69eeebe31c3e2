#include "env/scripted_driver.h"

#include <algorithm>
#include <cmath>

#include "env/action_map.h"

namespace parkrl {

namespace {

constexpr double kSpacingM = 0.05;

// Cubic Hermite curve from p0 (tangent m0) to p1 (tangent m1), sampled.
struct Hermite {
  Vec2 p0, m0, p1, m1;
  Vec2 at(double t) const {
    const double t2 = t * t, t3 = t2 * t;
    return (2 * t3 - 3 * t2 + 1) * p0 + (t3 - 2 * t2 + t) * m0 + (-2 * t3 + 3 * t2) * p1 + (t3 - t2) * m1;
  }
  Vec2 d1(double t) const {
    const double t2 = t * t;
    return (6 * t2 - 6 * t) * p0 + (3 * t2 - 4 * t + 1) * m0 + (-6 * t2 + 6 * t) * p1 + (3 * t2 - 2 * t) * m1;
  }
  Vec2 d2(double t) const {
    return (12 * t - 6) * p0 + (6 * t - 4) * m0 + (-12 * t + 6) * p1 + (6 * t - 2) * m1;
  }
  double max_curvature_per_m() const {
    double worst = 0.0;
    for (int i = 0; i <= 200; ++i) {
      const double t = i / 200.0;
      const Vec2 a = d1(t), b = d2(t);
      const double speed = a.norm();
      if (speed < 1e-9) return 1e9;
      worst = std::max(worst, std::abs(a.x() * b.y() - a.y() * b.x()) / (speed * speed * speed));
    }
    return worst;
  }
};

// Appends points of `a -> b` kSpacingM apart (a excluded).
void append_line(std::vector<Vec2>* path, const Vec2& a, const Vec2& b) {
  const double len = (b - a).norm();
  const int n = std::max(1, static_cast<int>(std::ceil(len / kSpacingM)));
  for (int i = 1; i <= n; ++i) path->push_back(a + (b - a) * (static_cast<double>(i) / n));
}

void append_curve(std::vector<Vec2>* path, const Hermite& h) {
  Vec2 last = path->back();
  const int n = 4000;
  for (int i = 1; i <= n; ++i) {
    const Vec2 p = h.at(static_cast<double>(i) / n);
    if ((p - last).norm() >= kSpacingM || i == n) {
      path->push_back(p);
      last = p;
    }
  }
}

}  // namespace

void ScriptedDriver::reset(const ParkingEnv& env) {
  const Scenario& sc = env.world().scenario();
  const VehicleParams& car = env.vehicle();
  const Pose2& start = sc.start;
  const Vec2 c = sc.target.box.centre_m;
  // Nose-in: the accepted heading that points from the aisle into the slot.
  const Vec2 into_slot = (c - sc.target.aisle_end_m).normalized();
  goal_dir_ = into_slot;
  double best_dot = -2.0;
  for (double h : sc.target.goal_headings_rad) {
    const Vec2 g = heading_dir(h);
    if (g.dot(into_slot) > best_dot) {
      best_dot = g.dot(into_slot);
      goal_dir_ = g;
    }
  }
  // The tightest circle the body centre can follow, with a 15 % margin.
  const double r_rear_m = car.wheelbase_m / std::tan(car.max_steer_rad);
  const double r_centre_m = std::hypot(r_rear_m, 0.5 * car.wheelbase_m);
  const double max_kappa = 0.85 / r_centre_m;
  // Prefer a pre-entry pose that leaves the car straight before its nose
  // enters the slot; move it closer only when the curve would be too tight.
  const double slot_half_m = 0.5 * sc.target.box.length_m;
  const Vec2 p0(start.x_m, start.y_m);
  const Vec2 u0 = heading_dir(start.heading_rad);
  Hermite best{p0, u0, p0, u0};
  double best_kappa = 1e18;
  for (double back_m = slot_half_m + 0.5 * car.length_m + 1.0; back_m >= 0.5 * car.length_m + 0.3; back_m -= 0.25) {
    const Vec2 q = c - back_m * goal_dir_;
    const double d = (q - p0).norm();
    for (double k : {0.5, 0.7, 0.9, 1.1, 1.3}) {
      const Hermite h{p0, k * d * u0, q, k * d * goal_dir_};
      const double kappa = h.max_curvature_per_m();
      if (kappa < best_kappa) {
        best_kappa = kappa;
        best = h;
      }
    }
    if (best_kappa <= max_kappa) break;
  }
  max_curvature_per_m_ = best_kappa;
  path_m_.assign(1, p0);
  append_curve(&path_m_, best);
  append_line(&path_m_, best.p1, c);
  goal_index_ = static_cast<int>(path_m_.size()) - 1;
  append_line(&path_m_, c, c + 3.0 * goal_dir_);  // for the look-ahead at the end
  progress_index_ = 0;
  steer_command_rad_ = 0.0;
}

void ScriptedDriver::act(const ParkingEnv& env, const float* /*observation*/, float* action) {
  const VehicleState& s = env.world().state();
  const VehicleParams& car = env.vehicle();
  const EnvConfig& cfg = env.config();
  const Vec2 centre(s.pose.x_m, s.pose.y_m);
  const Vec2 fwd = heading_dir(s.pose.heading_rad);
  // Progress: the nearest path point to the centre, searched forwards.
  const int n = static_cast<int>(path_m_.size());
  int best = progress_index_;
  double best_d = (path_m_[best] - centre).squaredNorm();
  for (int i = progress_index_; i < std::min(n, progress_index_ + 200); ++i) {
    const double d = (path_m_[i] - centre).squaredNorm();
    if (d < best_d) {
      best_d = d;
      best = i;
    }
  }
  progress_index_ = best;
  // Stanley steering (Hoffmann et al. 2007) on the front axle: heading error
  // plus atan(k * cross-track error / speed); it settles heading and offset
  // on the final straight, where pure pursuit's look-ahead still cuts in.
  const Vec2 front = centre + 0.5 * car.wheelbase_m * fwd;
  int nearest = progress_index_;
  double nearest_d = 1e18;
  for (int i = progress_index_; i < std::min(n - 1, progress_index_ + 300); ++i) {
    const double d = (path_m_[i] - front).squaredNorm();
    if (d < nearest_d) {
      nearest_d = d;
      nearest = i;
    }
  }
  const Vec2 tangent = (path_m_[nearest + 1] - path_m_[nearest]).normalized();
  const Vec2 offset = path_m_[nearest] - front;
  const double cross_track_m = tangent.x() * offset.y() - tangent.y() * offset.x();  // > 0: path to the left
  const double heading_error = wrap_angle_rad(std::atan2(tangent.y(), tangent.x()) - s.pose.heading_rad);
  const double speed = std::abs(s.speed_m_s);
  const double gain = 1.5, soft_m_s = 0.6;
  const double steer = std::clamp(heading_error + std::atan2(gain * cross_track_m, soft_m_s + speed),
                                  -car.max_steer_rad, car.max_steer_rad);
  if (cfg.control == ControlMode::kRarlap) {
    const float a = static_cast<float>(std::clamp((steer - steer_command_rad_) / cfg.rarlap_steer_step_rad, -1.0, 1.0));
    steer_command_rad_ = std::clamp(steer_command_rad_ + a * cfg.rarlap_steer_step_rad, -car.max_steer_rad,
                                    car.max_steer_rad);
    action[0] = a;
    return;
  }
  // Speed: cruise, then brake evenly to stop at the slot centre.
  const double remaining_m = std::max(0, goal_index_ - progress_index_) * kSpacingM;
  const double cruise_m_s = 1.5, decel_m_s2 = 0.6;
  const double v = remaining_m < 0.03 ? 0.0 : std::min(cruise_m_s, std::sqrt(2.0 * decel_m_s2 * remaining_m));
  command_to_full_action(cfg, car, steer, v, action);
}

}  // namespace parkrl
