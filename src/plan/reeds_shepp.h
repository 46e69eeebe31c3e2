// Reeds-Shepp curves (Reeds and Shepp 1990): the shortest paths of a car that
// drives forwards and backwards with a bounded turning radius, no obstacles.
// The word search is OMPL's (ompl::base::ReedsSheppStateSpace, libompl-dev);
// this file turns its answer into parkrl's terms (segments with gears,
// sampled poses). Poses are the rear axle's (the point that turns on the
// circle). One ReedsShepp per thread: it owns two scratch OMPL states.
#pragma once

#include <array>
#include <memory>
#include <vector>

#include "core/geometry.h"

namespace parkrl {

enum class RsSegmentKind { kLeft, kStraight, kRight };

struct RsSegment {
  RsSegmentKind kind = RsSegmentKind::kStraight;
  double length_m = 0.0;  // signed: negative drives backwards
};

struct RsPath {
  std::vector<RsSegment> segments;  // at most five, none of length 0
  double length_m = 0.0;            // sum of |segment lengths|
  int word = -1;                    // OMPL's path type, 0..17 (reedsSheppPathType's row)
  // Gear changes along the path (a sign change between segments).
  int cusps() const;
};

// One pose along a path and the gear that reaches it.
struct GearPose {
  Pose2 pose;          // rear axle or body centre, as the owner says
  int gear = 1;        // +1 forward, -1 reverse
  bool tight = false;  // clear only with the smaller slot margin (planned paths): drive slowly
};

class ReedsShepp {
 public:
  explicit ReedsShepp(double turning_radius_m);
  ~ReedsShepp();
  ReedsShepp(const ReedsShepp&) = delete;
  ReedsShepp& operator=(const ReedsShepp&) = delete;

  double turning_radius_m() const { return radius_m_; }
  // The shortest path's length (OMPL's distance).
  double distance_m(const Pose2& from, const Pose2& to) const;
  RsPath path(const Pose2& from, const Pose2& to) const;

 private:
  struct Ompl;
  double radius_m_;
  std::unique_ptr<Ompl> ompl_;
};

// The pose after driving `d_m` (signed: negative backwards) on the circle of
// curvature `kappa_per_m` (signed, left positive, in the car's heading frame;
// 0 is straight): the motion of a car's rear axle at a fixed steering angle.
Pose2 arc_advance(const Pose2& from, double kappa_per_m, double d_m);

// The pose reached after driving `s_m` (>= 0, along |length|) of segment `seg` from `from`.
Pose2 rs_advance(const Pose2& from, const RsSegment& seg, double s_m, double radius_m);
// Poses along the path from `from`, at most `step_m` apart, the end pose
// included (`from` excluded); each with the gear of the segment that reaches it.
void rs_sample(const Pose2& from, const RsPath& path, double radius_m, double step_m, std::vector<GearPose>* out);

}  // namespace parkrl
