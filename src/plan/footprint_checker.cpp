#include "plan/footprint_checker.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace parkrl {

namespace {

// A footprint's circumscribed radius; buckets are padded by it so that a
// query needs the buckets under the car's centre region only.
constexpr double kMaxQueryMarginM = 0.5;  // free_with_margin() accepts margins up to this

double half_diagonal_m(double length_m, double width_m) { return 0.5 * std::hypot(length_m, width_m); }

}  // namespace

FootprintChecker::FootprintChecker(const Scenario& scenario, double length_m, double width_m, double margin_m,
                                   double bucket_size_m)
    : length_m_(length_m), width_m_(width_m), margin_m_(margin_m), bounds_(scenario.bounds),
      bucket_size_m_(bucket_size_m) {
  const Vec2 extent = bounds_.max_m - bounds_.min_m;
  nx_ = std::max(1, static_cast<int>(std::ceil(extent.x() / bucket_size_m_)));
  ny_ = std::max(1, static_cast<int>(std::ceil(extent.y() / bucket_size_m_)));
  for (const StaticBox& s : scenario.statics) {
    const Vec2 u = heading_dir(s.box.heading_rad);
    obstacles_.push_back({s.box.centre_m, u, Vec2(-u.y(), u.x()), 0.5 * s.box.length_m, 0.5 * s.box.width_m,
                          half_diagonal_m(s.box.length_m, s.box.width_m)});
  }
  // A static goes into every bucket within reach of a car centred in it: the
  // car's half diagonal, grown by the largest margin a query may ask for.
  bucket_pad_m_ = half_diagonal_m(length_m_, width_m_) + std::sqrt(2.0) * std::max(margin_m_, kMaxQueryMarginM);
  std::vector<std::vector<int>> lists(static_cast<size_t>(nx_ * ny_));
  for (int i = 0; i < static_cast<int>(obstacles_.size()); ++i) {
    Bounds2 b = Bounds2::empty();
    b.expand(scenario.statics[static_cast<size_t>(i)].box);
    const double pad = bucket_pad_m_ + 0.5 * bucket_size_m_ * std::sqrt(2.0);
    const int x0 = std::clamp(static_cast<int>(std::floor((b.min_m.x() - pad - bounds_.min_m.x()) / bucket_size_m_)), 0, nx_ - 1);
    const int x1 = std::clamp(static_cast<int>(std::floor((b.max_m.x() + pad - bounds_.min_m.x()) / bucket_size_m_)), 0, nx_ - 1);
    const int y0 = std::clamp(static_cast<int>(std::floor((b.min_m.y() - pad - bounds_.min_m.y()) / bucket_size_m_)), 0, ny_ - 1);
    const int y1 = std::clamp(static_cast<int>(std::floor((b.max_m.y() + pad - bounds_.min_m.y()) / bucket_size_m_)), 0, ny_ - 1);
    for (int iy = y0; iy <= y1; ++iy) {
      for (int ix = x0; ix <= x1; ++ix) {
        // Keep the static only if it can reach a car centred anywhere in the bucket.
        const Vec2 c = bounds_.min_m + Vec2((ix + 0.5) * bucket_size_m_, (iy + 0.5) * bucket_size_m_);
        if (scenario.statics[static_cast<size_t>(i)].box.distance_m(c) <= pad) lists[static_cast<size_t>(bucket_of(ix, iy))].push_back(i);
      }
    }
  }
  start_.assign(lists.size() + 1, 0);
  for (size_t b = 0; b < lists.size(); ++b) start_[b + 1] = start_[b] + static_cast<int>(lists[b].size());
  indices_.reserve(static_cast<size_t>(start_.back()));
  for (const auto& l : lists) indices_.insert(indices_.end(), l.begin(), l.end());
}

bool FootprintChecker::free(const Pose2& pose_centre) const { return free_with_margin(pose_centre, margin_m_); }

bool FootprintChecker::free_with_margin(const Pose2& pose_centre, double margin_m) const {
  assert(margin_m <= std::max(margin_m_, kMaxQueryMarginM));
  const Vec2 c = pose_centre.position();
  const Vec2 u = heading_dir(pose_centre.heading_rad);
  const Vec2 v(-u.y(), u.x());
  const double hl = 0.5 * length_m_, hw = 0.5 * width_m_;
  // The lot's bounds hold the unmargined footprint (the world's out-of-bounds event).
  for (const Vec2& corner : {Vec2(c + hl * u + hw * v), Vec2(c + hl * u - hw * v), Vec2(c - hl * u + hw * v),
                             Vec2(c - hl * u - hw * v)}) {
    if (!bounds_.contains(corner)) return false;
  }
  const double ghl = hl + margin_m, ghw = hw + margin_m;
  const double car_radius_m = std::hypot(ghl, ghw);
  const int ix = std::clamp(static_cast<int>((pose_centre.x_m - bounds_.min_m.x()) / bucket_size_m_), 0, nx_ - 1);
  const int iy = std::clamp(static_cast<int>((pose_centre.y_m - bounds_.min_m.y()) / bucket_size_m_), 0, ny_ - 1);
  const int b = bucket_of(ix, iy);
  for (int k = start_[b]; k < start_[b + 1]; ++k) {
    const Obstacle& o = obstacles_[static_cast<size_t>(indices_[static_cast<size_t>(k)])];
    const Vec2 d = o.centre_m - c;
    const double reach = car_radius_m + o.radius_m;
    if (d.squaredNorm() >= reach * reach) continue;
    // Separating axes: the two boxes' four edge directions. Touching is no overlap (core's overlaps()).
    bool separated = false;
    for (const Vec2* axis : {&u, &v, &o.axis_u, &o.axis_v}) {
      const double ra = ghl * std::abs(u.dot(*axis)) + ghw * std::abs(v.dot(*axis));
      const double rb = o.half_length_m * std::abs(o.axis_u.dot(*axis)) + o.half_width_m * std::abs(o.axis_v.dot(*axis));
      if (std::abs(d.dot(*axis)) >= ra + rb) {
        separated = true;
        break;
      }
    }
    if (!separated) return false;
  }
  return true;
}

}  // namespace parkrl
