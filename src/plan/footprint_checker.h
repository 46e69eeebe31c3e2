// FootprintChecker: does the car's footprint, grown by a margin, overlap a
// scenario's statics (walls, curbs, pillars, parked cars) or leave the lot's
// bounds? Exact for oriented boxes (separating axes), with a uniform grid of
// buckets so that one check looks at the few statics near the car.
// Immutable after construction; thread-safe to share.
#pragma once

#include <vector>

#include "core/geometry.h"
#include "scenario/scenario.h"

namespace parkrl {

class FootprintChecker {
 public:
  // `length_m` x `width_m` is the car's footprint; `margin_m` grows it on every side.
  FootprintChecker(const Scenario& scenario, double length_m, double width_m, double margin_m,
                   double bucket_size_m = 2.0);

  // True when the footprint centred at `pose_centre` (body centre, ground
  // frame) is clear of every static and inside the bounds.
  bool free(const Pose2& pose_centre) const;
  // The same with another margin (the last approach into a tight slot).
  bool free_with_margin(const Pose2& pose_centre, double margin_m) const;

  double margin_m() const { return margin_m_; }
  const Bounds2& bounds() const { return bounds_; }

 private:
  // A box as the separating-axis test wants it: no trigonometry per query.
  struct Obstacle {
    Vec2 centre_m;
    Vec2 axis_u;  // along the length
    Vec2 axis_v;  // across
    double half_length_m;
    double half_width_m;
    double radius_m;  // circumscribed circle
  };
  int bucket_of(int ix, int iy) const { return iy * nx_ + ix; }

  double length_m_;
  double width_m_;
  double margin_m_;
  Bounds2 bounds_;
  double bucket_size_m_;
  int nx_ = 0;
  int ny_ = 0;
  std::vector<Obstacle> obstacles_;
  // CSR: the obstacles whose box, grown by the largest margin used, touches bucket b
  // are indices_[start_[b] .. start_[b + 1]).
  std::vector<int> start_;
  std::vector<int> indices_;
  double bucket_pad_m_;
};

}  // namespace parkrl
