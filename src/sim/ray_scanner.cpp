#include "sim/ray_scanner.h"

#include <algorithm>
#include <cmath>

#include "sim/ode_runtime.h"

#include "world_internal.h"

namespace parkrl {

int Scan::hit_count() const {
  int n = 0;
  for (size_t i = 0; i < range_m.size(); ++i) n += hit(i) ? 1 : 0;
  return n;
}

double Scan::min_range_m() const {
  double best = max_range_m;
  for (double r : range_m) best = std::min(best, r);
  return best;
}

namespace {

struct NearestHit {
  double depth_m;
  int static_index;  // or the moving vehicle's index, in the moving space
};

// The nearest contact over every geom of a space the ray's bounding box
// meets. Ties go to the lower index, so the answer does not depend on the
// space's order.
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
  dGeomSetCollideBits(ray_, kStaticBit | kMovingBit);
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
  out->hit_moving.resize(n);
  out->radial_velocity_m_s.resize(n);
  const std::vector<TrafficNow>& vehicles = world.traffic();
  out->max_range_m = layout_.max_range_m;
  const Pose2& pose = world.state().pose;
  const Vec2 fwd = heading_dir(pose.heading_rad);
  const Vec2 left(-fwd.y(), fwd.x());
  const double z = layout_.mount_height_m;
  dGeomID space = reinterpret_cast<dGeomID>(world.impl().static_space.get());
  dGeomID moving = reinterpret_cast<dGeomID>(world.impl().moving_space.get());
  const bool traffic = !world.impl().moving_geoms.empty();
  for (size_t i = 0; i < n; ++i) {
    const RaySpec& ray = layout_.rays[i];
    const Vec2 origin = Vec2(pose.x_m, pose.y_m) + ray.x_m * fwd + ray.y_m * left;
    const Vec2 dir = heading_dir(pose.heading_rad + ray.angle_rad);
    dGeomRaySet(ray_, origin.x(), origin.y(), z, dir.x(), dir.y(), 0.0);
    NearestHit best{layout_.max_range_m, -1};
    dSpaceCollide2(ray_, space, &best, near_ray);
    NearestHit vehicle{layout_.max_range_m, -1};
    if (traffic) dSpaceCollide2(ray_, moving, &vehicle, near_ray);
    // A moving vehicle nearer than every static is the hit (a tie is the static's).
    const bool on_vehicle = vehicle.static_index >= 0 && vehicle.depth_m < best.depth_m;
    double range = on_vehicle ? vehicle.depth_m : best.depth_m;
    int hit = on_vehicle ? -1 : best.static_index;
    int hit_vehicle = on_vehicle ? vehicle.static_index : -1;
    if (layout_.dropout > 0.0 && rng_.bernoulli(layout_.dropout)) {
      range = layout_.max_range_m;
      hit = -1;
      hit_vehicle = -1;
    } else if ((hit >= 0 || hit_vehicle >= 0) && layout_.noise_std_m > 0.0) {
      range = std::clamp(range + rng_.normal(0.0, layout_.noise_std_m), 0.0, layout_.max_range_m);
    }
    out->range_m[i] = range;
    out->hit_static[i] = hit;
    out->hit_moving[i] = hit_vehicle;
    out->radial_velocity_m_s[i] =
        hit_vehicle < 0 ? 0.0 : vehicles[hit_vehicle].velocity_m_s.dot(dir);
    const Vec2 dir_car = heading_dir(ray.angle_rad);
    out->point_car_m[i] = {ray.x_m + range * dir_car.x(), ray.y_m + range * dir_car.y(), z};
  }
}

}  // namespace parkrl
