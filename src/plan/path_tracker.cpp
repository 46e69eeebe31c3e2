#include "plan/path_tracker.h"

#include <algorithm>
#include <cmath>

#include "plan/rear_axle.h"

namespace parkrl {

namespace {
// The standing tolerance ends at most this share of a segment.
constexpr double kStandingShareOfSegment = 0.2;
}  // namespace

PathTracker::PathTracker(const VehicleParams& vehicle, const TrackerConfig& config)
    : vehicle_(vehicle), config_(config) {}

Pose2 PathTracker::rear_of(const Pose2& centre) const { return rear_axle_pose(centre, vehicle_.wheelbase_m); }

void PathTracker::set_path(const std::vector<GearPose>& path) {
  segments_.clear();
  current_ = 0;
  progress_ = 0;
  driven_m_ = 0.0;
  waited_s_ = 0.0;
  for (size_t i = 1; i < path.size(); ++i) {
    if (segments_.empty() || path[i].gear != segments_.back().gear) {
      Segment seg;
      seg.gear = path[i].gear;
      seg.rear.push_back(rear_of(path[i - 1].pose));
      seg.s_m.push_back(0.0);
      seg.tight.push_back(path[i - 1].tight);
      segments_.push_back(std::move(seg));
    }
    Segment& seg = segments_.back();
    const Pose2 r = rear_of(path[i].pose);
    seg.s_m.push_back(seg.s_m.back() + (r.position() - seg.rear.back().position()).norm());
    seg.rear.push_back(r);
    seg.tight.push_back(path[i].tight);
  }
  // Heading-frame curvature dtheta / ds, s signed along the heading.
  for (Segment& seg : segments_) {
    const size_t n = seg.rear.size();
    seg.kappa.assign(n, 0.0);
    for (size_t i = 0; i + 1 < n; ++i) {
      const double ds = seg.s_m[i + 1] - seg.s_m[i];
      if (ds > 1e-6) seg.kappa[i] = wrap_angle_rad(seg.rear[i + 1].heading_rad - seg.rear[i].heading_rad) / (seg.gear * ds);
    }
    if (n >= 2) seg.kappa[n - 1] = seg.kappa[n - 2];
  }
}

int PathTracker::advance_progress(const Segment& seg, const Pose2& rear) {
  // The nearest path pose, searched forwards within a few metres.
  const int n = static_cast<int>(seg.rear.size());
  int best = progress_;
  double best_d = (seg.rear[static_cast<size_t>(best)].position() - rear.position()).squaredNorm();
  for (int i = progress_ + 1; i < std::min(n, progress_ + 120); ++i) {
    const double d = (seg.rear[static_cast<size_t>(i)].position() - rear.position()).squaredNorm();
    if (d < best_d) best_d = d, best = i;
  }
  progress_ = best;
  return best;
}

double PathTracker::steer_command(const Segment& seg, double driven_m, double speed_m_s, double lateral_m,
                                  double heading_rad) const {
  // Feed-forward curvature ahead plus the error feedback.
  const int n = static_cast<int>(seg.rear.size());
  const double speed = std::abs(speed_m_s);
  const double preview_m = seg.gear > 0 ? config_.preview_m + speed * config_.preview_s
                                        : config_.preview_reverse_m + speed * config_.preview_reverse_s;
  const auto ahead = std::lower_bound(seg.s_m.begin(), seg.s_m.end(), driven_m + preview_m);
  const int j = std::min(n - 1, static_cast<int>(ahead - seg.s_m.begin()));
  const double kappa_path = seg.kappa[static_cast<size_t>(j)];
  const double kappa = kappa_path - config_.k_lateral_per_m2 * lateral_m - config_.k_heading_per_m * seg.gear * heading_rad;
  return std::clamp(std::atan(vehicle_.wheelbase_m * kappa), -vehicle_.max_steer_rad, vehicle_.max_steer_rad);
}

double PathTracker::cruise_speed(const Segment& seg, int best, double driven_m, double remaining_m, double steer_rad) const {
  const bool last = current_ + 1 == static_cast<int>(segments_.size());
  const int n = static_cast<int>(seg.rear.size());
  double cruise = seg.gear > 0 ? config_.cruise_forward_m_s : config_.cruise_reverse_m_s;
  if (last && remaining_m < config_.final_approach_within_m) cruise = std::min(cruise, config_.final_approach_m_s);
  if (tight_ahead(seg)) cruise = std::min(cruise, config_.tight_m_s);
  // Slow enough that the rate-limited steering reaches each coming angle in time.
  for (int i = best; i < n && seg.s_m[static_cast<size_t>(i)] <= driven_m + config_.steer_lookahead_m; i += 2) {
    const double want = std::atan(vehicle_.wheelbase_m * seg.kappa[static_cast<size_t>(i)]);
    const double change = std::abs(want - steer_rad);
    if (change < 1e-3) continue;
    const double room_m = seg.s_m[static_cast<size_t>(i)] - driven_m + config_.steer_room_m;
    cruise = std::min(cruise, std::max(config_.creep_m_s, vehicle_.steer_rate_rad_s * room_m / change));
  }
  // Braking to the segment's end.
  return std::min(cruise, std::max(config_.creep_m_s, std::sqrt(2.0 * config_.decel_m_s2 * remaining_m)));
}

TrackerCommand PathTracker::command(const Pose2& pose_centre, double speed_m_s, double steer_rad, double dt_s) {
  TrackerCommand cmd;
  if (finished()) {
    cmd.done = true;
    cmd.steer_rad = steer_rad;
    cmd.segment = current_;
    return cmd;
  }
  const Segment& seg = segments_[static_cast<size_t>(current_)];
  const Pose2 rear = rear_of(pose_centre);
  const int best = advance_progress(seg, rear);
  const Pose2& p = seg.rear[static_cast<size_t>(best)];
  const Vec2 t = heading_dir(p.heading_rad);
  const Vec2 d = rear.position() - p.position();
  const double e = t.x() * d.y() - t.y() * d.x();  // left of the path's heading: > 0
  const double psi = wrap_angle_rad(rear.heading_rad - p.heading_rad);
  const double along_m = seg.gear * t.dot(d);      // beyond pose `best` in the direction of travel
  const double driven_m = seg.s_m[static_cast<size_t>(best)] + along_m;
  const double remaining_m = seg.s_m.back() - driven_m;
  driven_m_ = driven_m;
  cmd.lateral_error_m = e;
  cmd.heading_error_rad = psi;
  cmd.segment = current_;
  cmd.off_track = std::abs(e) > config_.off_track_lateral_m ||
                  std::abs(psi) > deg_to_rad(config_.off_track_heading_deg);
  cmd.slow_to_replan = cmd.off_track && std::abs(speed_m_s) < config_.replan_below_m_s;
  cmd.steer_rad = steer_command(seg, driven_m, speed_m_s, e, psi);

  // The segment's end: stop there, and move to the next once standing.
  const bool last = current_ + 1 == static_cast<int>(segments_.size());
  const bool standing = std::abs(speed_m_s) < config_.standstill_m_s;
  // Short segments (the wiggles out of a tight slot) are driven to the end.
  const bool stood_short = standing && remaining_m <= config_.standing_tolerance_m &&
                           remaining_m <= kStandingShareOfSegment * seg.s_m.back();
  if (remaining_m <= config_.stop_tolerance_m || stood_short) {
    cmd.speed_m_s = 0.0;
    if (standing) {
      if (last) {
        cmd.done = true;
      }
      ++current_;
      progress_ = 0;
      driven_m_ = 0.0;
      waited_s_ = 0.0;
    }
    return cmd;
  }
  const double v = cruise_speed(seg, best, driven_m, remaining_m, steer_rad);
  // At a segment's start, turn the wheels before rolling (the arcs after a cusp start at full lock).
  const bool at_start = driven_m < 0.2 && std::abs(speed_m_s) < config_.standstill_m_s;
  if (at_start && std::abs(cmd.steer_rad - steer_rad) > config_.steer_ready_rad && waited_s_ < config_.max_steer_wait_s) {
    waited_s_ += dt_s;
    cmd.speed_m_s = 0.0;
    return cmd;
  }
  cmd.speed_m_s = seg.gear * v;
  return cmd;
}

PathTracker::Preview PathTracker::preview() const {
  Preview p;
  if (finished()) return p;
  const Segment& seg = segments_[static_cast<size_t>(current_)];
  p.gear = seg.gear;
  p.last_segment = current_ + 1 == static_cast<int>(segments_.size());
  p.remaining_m = std::max(0.0, seg.s_m.back() - driven_m_);
  p.tight_ahead = tight_ahead(seg);
  return p;
}

bool PathTracker::tight_ahead(const Segment& seg) const {
  for (size_t i = static_cast<size_t>(progress_); i < seg.rear.size(); ++i) {
    if (seg.s_m[i] > driven_m_ + config_.tight_lookahead_m) return false;
    if (seg.tight[i]) return true;
  }
  return false;
}

Pose2 PathTracker::rear_at(const Segment& seg, double s_m) {
  const double s = std::clamp(s_m, 0.0, seg.s_m.back());
  const size_t j = static_cast<size_t>(std::lower_bound(seg.s_m.begin(), seg.s_m.end(), s) - seg.s_m.begin());
  if (j == 0) return seg.rear.front();
  if (j >= seg.rear.size()) return seg.rear.back();
  // Linear between the two path poses around s (they are path_step_m apart).
  const double ds = seg.s_m[j] - seg.s_m[j - 1];
  const double f = ds > 1e-9 ? (s - seg.s_m[j - 1]) / ds : 1.0;
  const Pose2& a = seg.rear[j - 1];
  const Pose2& b = seg.rear[j];
  return {a.x_m + f * (b.x_m - a.x_m), a.y_m + f * (b.y_m - a.y_m),
          wrap_angle_rad(a.heading_rad + f * wrap_angle_rad(b.heading_rad - a.heading_rad))};
}

Pose2 PathTracker::rear_ahead(double ahead_m) const {
  if (segments_.empty()) return {};
  if (finished()) return segments_.back().rear.back();
  return rear_at(segments_[static_cast<size_t>(current_)], driven_m_ + ahead_m);
}

Pose2 PathTracker::rear_beyond(double ahead_m) const {
  if (segments_.empty()) return {};
  if (finished()) return segments_.back().rear.back();
  double s = driven_m_ + ahead_m;
  size_t i = static_cast<size_t>(current_);
  while (i + 1 < segments_.size() && s > segments_[i].s_m.back()) {
    s -= segments_[i].s_m.back();
    ++i;
  }
  return rear_at(segments_[i], s);
}

std::vector<double> PathTracker::segment_lengths_ahead_m() const {
  std::vector<double> lengths;
  if (finished()) return lengths;
  lengths.push_back(preview().remaining_m);
  for (size_t i = static_cast<size_t>(current_) + 1; i < segments_.size(); ++i) lengths.push_back(segments_[i].s_m.back());
  return lengths;
}

}  // namespace parkrl
