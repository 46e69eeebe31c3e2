// World::Impl: the ODE handles behind a World. Private to src/sim (it pulls
// in ODE's headers); the ray scanner reads the static space through it.
#pragma once

#include <ode/ode.h>
#include <ode/threading_impl.h>

#include <array>
#include <memory>
#include <optional>
#include <vector>

#include "sim/world.h"

namespace parkrl {

// RAII for ODE handles.
struct WorldDeleter {
  void operator()(dxWorld* w) const { dWorldDestroy(w); }
};
struct SpaceDeleter {
  void operator()(dxSpace* s) const { dSpaceDestroy(s); }
};
struct JointGroupDeleter {
  void operator()(dxJointGroup* g) const { dJointGroupDestroy(g); }
};
struct ThreadingDeleter {
  void operator()(dxThreadingImplementation* t) const { dThreadingFreeImplementation(t); }
};
struct GeomDeleter {
  void operator()(dxGeom* g) const { dGeomDestroy(g); }
};
using GeomPtr = std::unique_ptr<dxGeom, GeomDeleter>;

// Collision categories: statics and moving traffic meet the car's body and
// the rays; wheels meet only the ground.
enum CollisionBits : unsigned long {
  kStaticBit = 1u << 0,
  kBodyBit = 1u << 1,
  kWheelBit = 1u << 2,
  kRayBit = 1u << 3,
  kGroundBit = 1u << 4,
  kMovingBit = 1u << 5,
};

// Which static a geom is: its index into Scenario::statics, stored as
// geom data (index + 1, so that null means "not a static").
// A moving vehicle's geom holds its index into ScenarioTraffic::vehicles
// the same way.
inline int static_index_of(dGeomID g) { return static_cast<int>(reinterpret_cast<intptr_t>(dGeomGetData(g))) - 1; }
inline int moving_index_of(dGeomID g) { return static_index_of(g); }

// A contact found after a step, turned into a joint at the start of the next.
struct PendingContact {
  dContact contact;
  int static_index = -1; // -1: the ground or a moving vehicle
  int moving_index = -1; // into ScenarioTraffic::vehicles, -1: not one
};

struct World::Impl {
  Scenario scenario;
  VehicleParams vehicle;
  SimConfig config;

  // Each world steps on its own self-threaded implementation: ODE's default
  // one is shared by all worlds, and two threads stepping at once trip its
  // assertions (measured: "WaitWakeup() [threading_fake_sync.h:83]").
  std::unique_ptr<dxThreadingImplementation, ThreadingDeleter> threading;
  std::unique_ptr<dxWorld, WorldDeleter> world;
  std::unique_ptr<dxSpace, SpaceDeleter> static_space;  // hash space, static boxes only
  std::unique_ptr<dxJointGroup, JointGroupDeleter> contact_group;
  GeomPtr ground;  // plane z = 0, in no space
  std::vector<dGeomID> static_geoms;  // owned by static_space
  // Moving traffic: body-less boxes moved to their recorded poses before
  // every collision pass (kinematic: nothing pushes them).
  std::unique_ptr<dxSpace, SpaceDeleter> moving_space;  // simple space
  std::vector<dGeomID> moving_geoms;  // owned by moving_space, one per vehicle
  std::vector<TrafficNow> traffic_now;  // one per vehicle

  // The car: chassis and four wheels (WheelIndex order). Bodies and joints
  // belong to `world`; the car's geoms are in no space.
  dBodyID chassis = nullptr;
  GeomPtr chassis_geom;
  std::array<dBodyID, 4> wheels{};
  std::array<GeomPtr, 4> wheel_geoms;
  std::array<dJointID, 4> hinges{};
  double chassis_rest_z_m = 0.0;  // loaded rest height of the centre of mass

  static constexpr int kMaxContacts = 64;
  std::array<PendingContact, kMaxContacts> contacts{};
  int contact_count = 0;

  double steer_rad = 0.0;
  Gear gear = Gear::kForward;
  double time_s = 0.0;
  VehicleState state;
  SimEvents events;

  Impl(const Scenario& sc, const VehicleParams& v, const SimConfig& c);
  ~Impl();
  void build_statics();
  void build_traffic();
  // Every vehicle at track time 0 (reset), or its track time advanced by
  // dt_s unless it holds for the car (a physics step).
  void start_traffic();
  void advance_traffic(double dt_s);
  bool blocked_ahead(size_t vehicle, const OrientedBox& next) const;
  // Its footprint now (none: out of the lot) into traffic_now and its geom.
  void place_vehicle(size_t vehicle, const std::optional<OrientedBox>& box, bool holding);
  void build_car();
  void place_car(const Pose2& pose);
  void drive(const VehicleControl& u, double dt_s);
  void collide();
  void read_state();
  void update_events();
};

}  // namespace parkrl
