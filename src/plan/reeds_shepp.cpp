#include "plan/reeds_shepp.h"

#include <ompl/base/spaces/ReedsSheppStateSpace.h>

#include <cmath>

namespace parkrl {

namespace ob = ompl::base;

struct ReedsShepp::Ompl {
  explicit Ompl(double radius_m) : space(radius_m), from(space.allocState()), to(space.allocState()) {}
  ~Ompl() {
    space.freeState(from);
    space.freeState(to);
  }
  void set(const Pose2& a, const Pose2& b) {
    auto* s = from->as<ob::SE2StateSpace::StateType>();
    s->setXY(a.x_m, a.y_m);
    s->setYaw(a.heading_rad);
    auto* t = to->as<ob::SE2StateSpace::StateType>();
    t->setXY(b.x_m, b.y_m);
    t->setYaw(b.heading_rad);
  }
  ob::ReedsSheppStateSpace space;
  ob::State* from;
  ob::State* to;
};

int RsPath::cusps() const {
  int n = 0;
  for (size_t i = 1; i < segments.size(); ++i) {
    if ((segments[i].length_m < 0.0) != (segments[i - 1].length_m < 0.0)) ++n;
  }
  return n;
}

ReedsShepp::ReedsShepp(double turning_radius_m)
    : radius_m_(turning_radius_m), ompl_(std::make_unique<Ompl>(turning_radius_m)) {}

ReedsShepp::~ReedsShepp() = default;

double ReedsShepp::distance_m(const Pose2& from, const Pose2& to) const {
  ompl_->set(from, to);
  return ompl_->space.distance(ompl_->from, ompl_->to);
}

RsPath ReedsShepp::path(const Pose2& from, const Pose2& to) const {
  ompl_->set(from, to);
  const ob::ReedsSheppStateSpace::ReedsSheppPath p = ompl_->space.reedsShepp(ompl_->from, ompl_->to);
  RsPath out;
  out.word = static_cast<int>((p.type_ - ob::ReedsSheppStateSpace::reedsSheppPathType[0]) / 5);
  for (int i = 0; i < 5; ++i) {
    // OMPL gives lengths in turning radii.
    const double len_m = p.length_[i] * radius_m_;
    if (p.type_[i] == ob::ReedsSheppStateSpace::RS_NOP || std::abs(len_m) < 1e-9) continue;
    const RsSegmentKind kind = p.type_[i] == ob::ReedsSheppStateSpace::RS_LEFT       ? RsSegmentKind::kLeft
                               : p.type_[i] == ob::ReedsSheppStateSpace::RS_RIGHT    ? RsSegmentKind::kRight
                                                                                    : RsSegmentKind::kStraight;
    out.segments.push_back({kind, len_m});
    out.length_m += std::abs(len_m);
  }
  return out;
}

Pose2 arc_advance(const Pose2& p, double kappa_per_m, double d_m) {
  Pose2 q = p;
  const double dphi = kappa_per_m * d_m;
  if (std::abs(dphi) < 1e-9) {
    q.x_m += d_m * std::cos(p.heading_rad);
    q.y_m += d_m * std::sin(p.heading_rad);
    return q;
  }
  const double r = 1.0 / kappa_per_m;
  q.x_m += r * (std::sin(p.heading_rad + dphi) - std::sin(p.heading_rad));
  q.y_m += r * (std::cos(p.heading_rad) - std::cos(p.heading_rad + dphi));
  q.heading_rad = wrap_angle_rad(p.heading_rad + dphi);
  return q;
}

Pose2 rs_advance(const Pose2& from, const RsSegment& seg, double s_m, double radius_m) {
  // Left and right arcs turn the heading either way, in either gear.
  const double kappa = seg.kind == RsSegmentKind::kStraight ? 0.0
                       : seg.kind == RsSegmentKind::kLeft   ? 1.0 / radius_m
                                                            : -1.0 / radius_m;
  return arc_advance(from, kappa, seg.length_m < 0.0 ? -s_m : s_m);
}

void rs_sample(const Pose2& from, const RsPath& path, double radius_m, double step_m, std::vector<GearPose>* out) {
  Pose2 at = from;
  for (const RsSegment& seg : path.segments) {
    const double len = std::abs(seg.length_m);
    const int n = std::max(1, static_cast<int>(std::ceil(len / step_m)));
    const int gear = seg.length_m < 0.0 ? -1 : 1;
    for (int i = 1; i <= n; ++i) out->push_back({rs_advance(at, seg, len * i / n, radius_m), gear});
    at = rs_advance(at, seg, len, radius_m);
  }
}

}  // namespace parkrl
