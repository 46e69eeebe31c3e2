#include "sim/ray_scanner.h"

#include <algorithm>
#include <cmath>

#include "sim/ode_runtime.h"

#include "world_internal.h"

namespace parkrl {

int Scan::hit_count() const {
  return static_cast<int>(std::count_if(hit_static.begin(), hit_static.end(), [](int h) { return h >= 0; }));
}

double Scan::min_range_m() const {
  double best = max_range_m;
  for (double r : range_m) best = std::min(best, r);
  return best;
}

namespace {

struct NearestHit {
  double depth_m;
  int static_index;
};

// The nearest contact over every static the ray's bounding box meets. Ties go
// to the lower static index, so the answer does not depend on the space's order.
void near_ray(void* data, dGeomID o1, dGeomID o2) {
  auto* best = static_cast<NearestHit*>(data);
  dContactGeom c;
  if (dCollide(o1, o2, 1, &c, sizeof(c)) == 0) return;
  const int index = std::max(static_index_of(o1), static_index_of(o2));
  if (c.depth < best->depth_m || (c.depth == best->depth_m && index < best->static_index)) {
    best->depth_m = c.depth;
    best->static_index = index;
  }
}

}  // namespace

RayScanner::RayScanner(RayLayout layout, uint64_t noise_seed) : layout_(std::move(layout)), rng_(noise_seed) {
  ensure_ode_thread();
  ray_ = dCreateRay(nullptr, layout_.max_range_m);
  dGeomSetCategoryBits(ray_, kRayBit);
  dGeomSetCollideBits(ray_, kStaticBit);
  // Every contact, front faces and back faces: a box entry point is what we want.
  dGeomRaySetFirstContact(ray_, 0);
  dGeomRaySetBackfaceCull(ray_, 0);
  dGeomRaySetClosestHit(ray_, 1);
}

RayScanner::~RayScanner() { dGeomDestroy(ray_); }

void RayScanner::scan(const World& world, Scan* out) {
  const size_t n = layout_.rays.size();
  out->range_m.resize(n);
  out->hit_static.resize(n);
  out->point_car_m.resize(n);
  out->max_range_m = layout_.max_range_m;
  const Pose2& pose = world.state().pose;
  const Vec2 fwd = heading_dir(pose.heading_rad);
  const Vec2 left(-fwd.y(), fwd.x());
  const double z = layout_.mount_height_m;
  dGeomID space = reinterpret_cast<dGeomID>(world.impl().static_space.get());
  for (size_t i = 0; i < n; ++i) {
    const RaySpec& ray = layout_.rays[i];
    const Vec2 origin = Vec2(pose.x_m, pose.y_m) + ray.x_m * fwd + ray.y_m * left;
    const Vec2 dir = heading_dir(pose.heading_rad + ray.angle_rad);
    dGeomRaySet(ray_, origin.x(), origin.y(), z, dir.x(), dir.y(), 0.0);
    NearestHit best{layout_.max_range_m, -1};
    dSpaceCollide2(ray_, space, &best, near_ray);
    double range = best.depth_m;
    int hit = best.static_index;
    if (layout_.dropout > 0.0 && rng_.bernoulli(layout_.dropout)) {
      range = layout_.max_range_m;
      hit = -1;
    } else if (hit >= 0 && layout_.noise_std_m > 0.0) {
      range = std::clamp(range + rng_.normal(0.0, layout_.noise_std_m), 0.0, layout_.max_range_m);
    }
    out->range_m[i] = range;
    out->hit_static[i] = hit;
    const Vec2 dir_car = heading_dir(ray.angle_rad);
    out->point_car_m[i] = {ray.x_m + range * dir_car.x(), ray.y_m + range * dir_car.y(), z};
  }
}

}  // namespace parkrl
