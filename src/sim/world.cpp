#include "sim/world.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>

#include "sim/ackermann.h"
#include "sim/ode_runtime.h"
#include "sim/parking_check.h"

#include "world_internal.h"

namespace parkrl {

const char* to_string(Gear g) { return g == Gear::kForward ? "forward" : "reverse"; }

namespace {

// Signs of ODE's hinge2 (docs/toolchain.md): with axis 2 = the car's +y, a
// positive dParamVel2 turns the wheel so that the car rolls towards -x.
constexpr double kRollForwardSign = -1.0;

// Spring and damper -> ERP and CFM for a step of dt (ODE manual, "Soft
// constraint and constraint force mixing").
struct ErpCfm {
  double erp;
  double cfm;
};
ErpCfm erp_cfm(double stiffness_n_m, double damping_n_s_m, double dt_s) {
  const double denom = dt_s * stiffness_n_m + damping_n_s_m;
  return {dt_s * stiffness_n_m / denom, 1.0 / denom};
}

void set_yaw(dBodyID body, double heading_rad) {
  dMatrix3 r;
  dRFromAxisAndAngle(r, 0.0, 0.0, 1.0, heading_rad);
  dBodySetRotation(body, r);
}

double static_height_m(StaticKind kind, const SimConfig& c) {
  switch (kind) {
    case StaticKind::kWall: return c.wall_height_m;
    case StaticKind::kCurb: return c.curb_height_m;
    case StaticKind::kPillar: return c.pillar_height_m;
    case StaticKind::kParkedCar: return c.parked_car_height_m;
  }
  return c.wall_height_m;
}

// Wheel centre in the car frame (x forward, y left, z from the ground at rest).
Vec2 wheel_offset_m(int wheel, const VehicleParams& v) {
  const double x = (wheel == kFrontLeft || wheel == kFrontRight) ? 0.5 * v.wheelbase_m : -0.5 * v.wheelbase_m;
  const double y = (wheel == kFrontLeft || wheel == kRearLeft) ? 0.5 * v.track_m : -0.5 * v.track_m;
  return {x, y};
}

bool is_driven(int wheel, DriveAxle axle) {
  const bool front = wheel == kFrontLeft || wheel == kFrontRight;
  return axle == DriveAxle::kAll || (front ? axle == DriveAxle::kFront : axle == DriveAxle::kRear);
}

}  // namespace

// ---- construction -------------------------------------------------------

World::Impl::Impl(const Scenario& sc, const VehicleParams& v, const SimConfig& c)
    : scenario(sc), vehicle(v), config(c) {
  ensure_ode_thread();
  threading.reset(dThreadingAllocateSelfThreadedImplementation());
  world.reset(dWorldCreate());
  dWorldSetStepThreadingImplementation(world.get(), dThreadingImplementationGetFunctions(threading.get()),
                                       threading.get());
  dWorldSetGravity(world.get(), 0.0, 0.0, -config.gravity_m_s2);
  // Joint softness comes from each joint's own ERP/CFM; these are ODE's
  // defaults for everything else.
  dWorldSetERP(world.get(), 0.2);
  dWorldSetCFM(world.get(), 1e-9);
  static_space.reset(dHashSpaceCreate(nullptr));
  moving_space.reset(dSimpleSpaceCreate(nullptr));
  contact_group.reset(dJointGroupCreate(0));
  ground.reset(dCreatePlane(nullptr, 0.0, 0.0, 1.0, 0.0));
  dGeomSetCategoryBits(ground.get(), kGroundBit);
  dGeomSetCollideBits(ground.get(), kWheelBit);
  build_statics();
  build_traffic();
  build_car();
}

World::Impl::~Impl() = default;

namespace {

// Grows or shrinks a pool of box geoms in `space` to n: a new scenario
// reuses the boxes of the last one.
void resize_boxes(std::vector<dGeomID>& boxes, dSpaceID space, size_t n, unsigned long category) {
  while (boxes.size() > n) {
    dGeomDestroy(boxes.back());  // also leaves the space
    boxes.pop_back();
  }
  while (boxes.size() < n) {
    dGeomID g = dCreateBox(space, 1.0, 1.0, 1.0);
    dGeomSetCategoryBits(g, category);
    dGeomSetCollideBits(g, kBodyBit | kRayBit);
    boxes.push_back(g);
  }
}

// Stands a box geom of height_m on the ground at a ground-frame box's pose.
void set_box_pose(dGeomID g, const OrientedBox& b, double height_m) {
  dGeomSetPosition(g, b.centre_m.x(), b.centre_m.y(), 0.5 * height_m);
  dMatrix3 r;
  dRFromAxisAndAngle(r, 0.0, 0.0, 1.0, b.heading_rad);
  dGeomSetRotation(g, r);
}

// ... and sizes it first. ODE aborts the process on a box it refuses; the
// generator and the scenario reader never make one, so this is a bug,
// reported as one.
void set_box(dGeomID g, const std::string& what, const OrientedBox& b, double height_m) {
  if (!(b.length_m > 0.0 && b.width_m > 0.0)) {
    throw std::logic_error(what + " has a box of " + std::to_string(b.length_m) + " x " + std::to_string(b.width_m) +
                           " m; ODE needs positive sizes");
  }
  dGeomBoxSetLengths(g, b.length_m, b.width_m, height_m);
  set_box_pose(g, b, height_m);
}

}  // namespace

void World::Impl::build_statics() {
  const size_t n = scenario.statics.size();
  resize_boxes(static_geoms, static_space.get(), n, kStaticBit);
  for (size_t i = 0; i < n; ++i) {
    const StaticBox& s = scenario.statics[i];
    set_box(static_geoms[i], "static '" + s.id + "'", s.box, static_height_m(s.kind, config));
    dGeomSetData(static_geoms[i], reinterpret_cast<void*>(static_cast<intptr_t>(i + 1)));
  }
}

void World::Impl::build_traffic() {
  const size_t n = scenario.traffic.vehicles.size();
  resize_boxes(moving_geoms, moving_space.get(), n, kMovingBit);
  traffic_now.assign(n, TrafficNow{});
  for (size_t i = 0; i < n; ++i) {
    const TrafficVehicle& v = scenario.traffic.vehicles[i];
    // Sized here, once; place_vehicle() moves it.
    set_box(moving_geoms[i], "traffic vehicle '" + v.id + "'", {Vec2::Zero(), 0.0, v.length_m, v.width_m},
            config.parked_car_height_m);
    dGeomSetData(moving_geoms[i], reinterpret_cast<void*>(static_cast<intptr_t>(i + 1)));
  }
}

void World::Impl::start_traffic() {
  traffic_now.assign(moving_geoms.size(), TrafficNow{});
  const ScenarioTraffic& traffic = scenario.traffic;
  for (size_t i = 0; i < moving_geoms.size(); ++i) {
    place_vehicle(i, traffic_box_at(traffic.vehicles[i], traffic.period_s, 0.0), false);
  }
}

void World::Impl::advance_traffic(double dt_s) {
  const ScenarioTraffic& traffic = scenario.traffic;
  for (size_t i = 0; i < moving_geoms.size(); ++i) {
    TrafficNow& now = traffic_now[i];
    const std::optional<OrientedBox> next =
        traffic_box_at(traffic.vehicles[i], traffic.period_s, now.track_time_s + dt_s);
    if (traffic.holds_for_car && next && blocked_ahead(i, *next)) {
      // Held: where it is, at the track time it has.
      place_vehicle(i, now.present ? std::optional<OrientedBox>(now.box) : std::nullopt, true);
      continue;
    }
    now.track_time_s += dt_s;
    place_vehicle(i, next, false);
  }
}

// The vehicle's next footprint, grown kHoldGapM the way it moves (forwards,
// or backwards for one that reverses out of a space), meets the car or
// another vehicle: a driver would stop there. Sideways it does not look:
// a car that drives into a vehicle's side is hit.
bool World::Impl::blocked_ahead(size_t i, const OrientedBox& next) const {
  constexpr double kHoldGapM = 1.0;
  const TrafficNow& now = traffic_now[i];
  const double way = now.present && (next.centre_m - now.box.centre_m).dot(heading_dir(next.heading_rad)) < 0.0 ? -1.0 : 1.0;
  const OrientedBox ahead{next.centre_m + way * 0.5 * kHoldGapM * heading_dir(next.heading_rad), next.heading_rad,
                          next.length_m + kHoldGapM, next.width_m};
  if (overlaps(ahead, state.footprint)) return true;
  for (size_t j = 0; j < traffic_now.size(); ++j) {
    if (j != i && traffic_now[j].present && overlaps(ahead, traffic_now[j].box)) return true;
  }
  return false;
}

void World::Impl::place_vehicle(size_t i, const std::optional<OrientedBox>& box, bool holding) {
  const ScenarioTraffic& traffic = scenario.traffic;
  TrafficNow& now = traffic_now[i];
  now.present = box.has_value();
  dGeomID g = moving_geoms[i];
  if (!box) {  // not in the lot now: neither the body nor the rays meet it
    now.velocity_m_s = Vec2::Zero();
    dGeomDisable(g);
    return;
  }
  now.box = *box;
  now.velocity_m_s = holding ? Vec2::Zero() : traffic_velocity_at(traffic.vehicles[i], traffic.period_s, now.track_time_s);
  dGeomEnable(g);
  set_box_pose(g, *box, config.parked_car_height_m);
}

void World::Impl::build_car() {
  const VehicleParams& v = vehicle;
  const double dt = config.step_s / config.substeps;
  // The centre of mass rests lower than unloaded by the sag of the springs.
  const double sag_m = (v.chassis_mass_kg * config.gravity_m_s2 / 4.0) / v.suspension_stiffness_n_m;
  chassis_rest_z_m = v.com_height_m;
  const double unloaded_z_m = v.com_height_m + sag_m;

  chassis = dBodyCreate(world.get());
  dMass m;
  dMassSetBoxTotal(&m, v.chassis_mass_kg, v.length_m, v.width_m, v.height_m);
  dBodySetMass(chassis, &m);
  dBodySetPosition(chassis, 0.0, 0.0, unloaded_z_m);
  // ODE wants the centre of mass at the body origin, so the box is offset up.
  // Its bottom goes down to body_collision_bottom_m so that curbs count.
  const double bottom_m = std::min(config.body_collision_bottom_m, v.ground_clearance_m);
  const double box_h_m = v.ground_clearance_m + v.height_m - bottom_m;
  chassis_geom.reset(dCreateBox(nullptr, v.length_m, v.width_m, box_h_m));
  dGeomSetBody(chassis_geom.get(), chassis);
  dGeomSetOffsetPosition(chassis_geom.get(), 0.0, 0.0, bottom_m + 0.5 * box_h_m - v.com_height_m);
  dGeomSetCategoryBits(chassis_geom.get(), kBodyBit);
  dGeomSetCollideBits(chassis_geom.get(), kStaticBit | kMovingBit);

  const ErpCfm susp = erp_cfm(v.suspension_stiffness_n_m, v.suspension_damping_n_s_m, dt);
  const dReal up[3] = {0.0, 0.0, 1.0};
  const dReal axle[3] = {0.0, 1.0, 0.0};
  for (int w = 0; w < 4; ++w) {
    const Vec2 p = wheel_offset_m(w, v);
    wheels[w] = dBodyCreate(world.get());
    dMass wm;
    dMassSetSphereTotal(&wm, v.wheel_mass_kg, v.wheel_radius_m);
    dBodySetMass(wheels[w], &wm);
    dBodySetPosition(wheels[w], p.x(), p.y(), v.wheel_radius_m);
    wheel_geoms[w].reset(dCreateSphere(nullptr, v.wheel_radius_m));
    dGeomSetBody(wheel_geoms[w].get(), wheels[w]);
    dGeomSetCategoryBits(wheel_geoms[w].get(), kWheelBit);
    dGeomSetCollideBits(wheel_geoms[w].get(), kGroundBit);

    dJointID j = dJointCreateHinge2(world.get(), nullptr);
    dJointAttach(j, chassis, wheels[w]);
    dJointSetHinge2Anchor(j, p.x(), p.y(), v.wheel_radius_m);
    dJointSetHinge2Axes(j, up, axle);
    dJointSetHinge2Param(j, dParamSuspensionERP, susp.erp);
    dJointSetHinge2Param(j, dParamSuspensionCFM, susp.cfm);
    // Steering: rear wheels locked straight; front wheels by a position
    // servo (drive()). A stop at the geometric limit keeps them sane.
    const bool front = w == kFrontLeft || w == kFrontRight;
    const double limit_rad = front ? std::min(1.2, 1.3 * v.max_steer_rad + 0.1) : 0.0;
    dJointSetHinge2Param(j, dParamHiStop, limit_rad);
    dJointSetHinge2Param(j, dParamLoStop, -limit_rad);
    dJointSetHinge2Param(j, dParamStopERP, 0.8);
    dJointSetHinge2Param(j, dParamFMax, front ? 5.0e4 : 0.0);
    hinges[w] = j;
  }
}

// ---- reset --------------------------------------------------------------

void World::Impl::place_car(const Pose2& pose) {
  const Vec2 c(pose.x_m, pose.y_m);
  const Vec2 fwd = heading_dir(pose.heading_rad);
  const Vec2 left(-fwd.y(), fwd.x());
  auto reset_body = [&](dBodyID b, double x, double y, double z) {
    dBodySetPosition(b, x, y, z);
    set_yaw(b, pose.heading_rad);
    dBodySetLinearVel(b, 0.0, 0.0, 0.0);
    dBodySetAngularVel(b, 0.0, 0.0, 0.0);
    dBodySetForce(b, 0.0, 0.0, 0.0);
    dBodySetTorque(b, 0.0, 0.0, 0.0);
  };
  reset_body(chassis, c.x(), c.y(), chassis_rest_z_m);
  for (int w = 0; w < 4; ++w) {
    const Vec2 off = wheel_offset_m(w, vehicle);
    const Vec2 p = c + off.x() * fwd + off.y() * left;
    reset_body(wheels[w], p.x(), p.y(), vehicle.wheel_radius_m);
  }
}

// ---- stepping -----------------------------------------------------------

void World::Impl::drive(const VehicleControl& u, double dt_s) {
  const VehicleParams& v = vehicle;
  // Steering actuator: rate-limited towards the clamped target.
  const double target = std::clamp(u.steer_rad, -v.max_steer_rad, v.max_steer_rad);
  const double max_delta = v.steer_rate_rad_s * dt_s;
  steer_rad += std::clamp(target - steer_rad, -max_delta, max_delta);
  const FrontWheelAngles ack = ackermann_angles(steer_rad, v.wheelbase_m, v.track_m);
  const double wheel_target[4] = {ack.left_rad, ack.right_rad, 0.0, 0.0};

  if (u.mode == DriveMode::kSpeed && u.speed_m_s > 0.0) gear = Gear::kForward;
  if (u.mode == DriveMode::kSpeed && u.speed_m_s < 0.0) gear = Gear::kReverse;
  if (u.mode == DriveMode::kTorque && u.torque_n_m > 0.0) gear = Gear::kForward;
  if (u.mode == DriveMode::kTorque && u.torque_n_m < 0.0) gear = Gear::kReverse;
  const double speed_target = std::clamp(u.speed_m_s, -v.max_reverse_speed_m_s, v.max_speed_m_s);
  const double brake = std::clamp(u.brake, 0.0, 1.0);

  for (int w = 0; w < 4; ++w) {
    dJointID j = hinges[w];
    if (w == kFrontLeft || w == kFrontRight) {
      // Position servo: close the angle error within one step. ODE's
      // Angle1 grows clockwise seen from above (docs/toolchain.md), so the
      // counter-clockwise target enters with a minus sign.
      const double error = -wheel_target[w] - dJointGetHinge2Angle1(j);
      dJointSetHinge2Param(j, dParamVel, error / dt_s);
    }
    double vel2 = 0.0;
    double fmax2 = v.rolling_torque_n_m;
    if (brake > 0.0) {
      fmax2 += brake * v.max_brake_torque_n_m;
    } else if (is_driven(w, v.drive)) {
      if (u.mode == DriveMode::kSpeed) {
        vel2 = kRollForwardSign * speed_target / v.wheel_radius_m;
        fmax2 = v.max_drive_torque_n_m;
      } else {
        const double torque = std::clamp(u.torque_n_m, -v.max_drive_torque_n_m, v.max_drive_torque_n_m);
        dJointAddHinge2Torques(j, 0.0, kRollForwardSign * torque);
      }
    }
    dJointSetHinge2Param(j, dParamVel2, vel2);
    dJointSetHinge2Param(j, dParamFMax2, fmax2);
  }
}

namespace {

// The body's contacts with one geom, each marked with the static or the
// moving vehicle it touched (-1 for the other).
void add_body_contacts(World::Impl& w, dGeomID o1, dGeomID o2, int static_index, int moving_index) {
  constexpr int kPerPair = 4;
  dContactGeom found[kPerPair];
  const int n = dCollide(o1, o2, kPerPair, found, sizeof(dContactGeom));
  for (int i = 0; i < n && w.contact_count < World::Impl::kMaxContacts; ++i) {
    PendingContact& pc = w.contacts[w.contact_count++];
    pc.contact = dContact{};
    pc.contact.geom = found[i];
    pc.static_index = static_index;
    pc.moving_index = moving_index;
  }
}

void near_static(void* data, dGeomID o1, dGeomID o2) {
  const dGeomID stat = static_index_of(o1) >= 0 ? o1 : o2;
  add_body_contacts(*static_cast<World::Impl*>(data), o1, o2, static_index_of(stat), -1);
}

void near_moving(void* data, dGeomID o1, dGeomID o2) {
  const dGeomID vehicle = (dGeomGetCategoryBits(o1) & kMovingBit) ? o1 : o2;
  add_body_contacts(*static_cast<World::Impl*>(data), o1, o2, -1, moving_index_of(vehicle));
}

// Insertion sort of contacts [first, last) by key: a handful of contacts,
// and no allocation in the step.
template <typename Key>
void sort_contacts(std::array<PendingContact, World::Impl::kMaxContacts>& c, int first, int last, Key key) {
  for (int i = first + 1; i < last; ++i) {
    for (int k = i; k > first && key(c[k - 1]) > key(c[k]); --k) std::swap(c[k - 1], c[k]);
  }
}

}  // namespace

void World::Impl::collide() {
  contact_count = 0;
  const double dt = config.step_s / config.substeps;
  // Wheels on the ground, in wheel order.
  const ErpCfm tyre = erp_cfm(config.tyre_stiffness_n_m, config.tyre_damping_n_s_m, dt);
  for (int w = 0; w < 4; ++w) {
    dContactGeom g;
    const bool touching = dCollide(wheel_geoms[w].get(), ground.get(), 1, &g, sizeof(g)) > 0;
    state.wheel_contact[w] = touching;
    if (!touching) continue;
    PendingContact& pc = contacts[contact_count++];
    pc.contact = dContact{};
    pc.contact.geom = g;
    pc.contact.surface.mode = dContactApprox1 | dContactSoftERP | dContactSoftCFM;
    pc.contact.surface.mu = vehicle.tyre_friction;
    pc.contact.surface.soft_erp = tyre.erp;
    pc.contact.surface.soft_cfm = tyre.cfm;
    pc.static_index = -1;
    pc.moving_index = -1;
  }
  const int ground_contacts = contact_count;
  // The body against the statics, then against the moving traffic.
  dSpaceCollide2(chassis_geom.get(), reinterpret_cast<dGeomID>(static_space.get()), this, near_static);
  const int static_contacts = contact_count;
  if (!moving_geoms.empty()) {
    dSpaceCollide2(chassis_geom.get(), reinterpret_cast<dGeomID>(moving_space.get()), this, near_moving);
  }
  // The hash space hands pairs over in an order that depends on the history
  // of moves; sorting by index makes the physics independent of it.
  sort_contacts(contacts, ground_contacts, static_contacts, [](const PendingContact& c) { return c.static_index; });
  sort_contacts(contacts, static_contacts, contact_count, [](const PendingContact& c) { return c.moving_index; });
  const ErpCfm hard = erp_cfm(config.obstacle_stiffness_n_m, config.obstacle_damping_n_s_m, dt);
  for (int i = ground_contacts; i < contact_count; ++i) {
    PendingContact& pc = contacts[i];
    pc.contact.surface.mode = dContactApprox1 | dContactSoftERP | dContactSoftCFM;
    pc.contact.surface.mu = config.obstacle_friction;
    pc.contact.surface.soft_erp = hard.erp;
    pc.contact.surface.soft_cfm = hard.cfm;
    if (pc.moving_index >= 0) {
      if (!events.collision_moving) events.collision_vehicle = pc.moving_index;
      events.collision_moving = true;
    } else if (!events.collision) {
      events.collision_static = pc.static_index;
    }
    events.collision = true;
  }
}

void World::Impl::read_state() {
  const dReal* p = dBodyGetPosition(chassis);
  const dReal* r = dBodyGetRotation(chassis);  // 3x4, row-major
  const dReal* v = dBodyGetLinearVel(chassis);
  const dReal* w = dBodyGetAngularVel(chassis);
  state.pose = {p[0], p[1], std::atan2(r[4], r[0])};
  state.velocity_m_s = {v[0], v[1]};
  state.speed_m_s = state.velocity_m_s.dot(heading_dir(state.pose.heading_rad));
  state.yaw_rate_rad_s = w[2];
  state.steer_rad = steer_rad;
  state.gear = gear;
  state.footprint = {{p[0], p[1]}, state.pose.heading_rad, vehicle.length_m, vehicle.width_m};
}

void World::Impl::update_events() {
  const ParkingCheck pc = check_parking(state.footprint, state.speed_m_s, scenario.target, config.parking);
  events.inside_fraction = pc.inside_fraction;
  events.position_error_m = pc.position_error_m;
  events.heading_error_rad = pc.heading_error_rad;
  events.trigger_touched = pc.trigger_touched;
  events.parked = pc.parked;
  // The paper's milestone is a Unity trigger: it fires when the car's body
  // overlaps it (docs/rarlap/paper.md), so the footprint, not the centre, must come
  // within the radius.
  if (state.footprint.distance_m(scenario.milestone_m) <= scenario.milestone_radius_m) events.milestone_reached = true;
  events.out_of_bounds = false;
  for (const Vec2& corner : state.footprint.corners()) {
    if (!scenario.bounds.contains(corner)) events.out_of_bounds = true;
  }
}

// ---- World --------------------------------------------------------------

World::World(const Scenario& scenario, const VehicleParams& vehicle, const SimConfig& config)
    : impl_(std::make_unique<Impl>(scenario, vehicle, config)) {
  reset(scenario.start);
}

World::~World() = default;

void World::set_scenario(const Scenario& scenario) {
  ensure_ode_thread();
  impl_->scenario = scenario;
  impl_->build_statics();
  impl_->build_traffic();
}

void World::reset(const Pose2& start) {
  ensure_ode_thread();
  Impl& m = *impl_;
  m.place_car(start);
  m.steer_rad = 0.0;
  m.gear = Gear::kForward;
  m.time_s = 0.0;
  m.events = SimEvents{};
  dJointGroupEmpty(m.contact_group.get());
  m.start_traffic();
  m.collide();
  m.read_state();
  m.update_events();
}

void World::step(const VehicleControl& control) {
  if (!std::isfinite(control.steer_rad) || !std::isfinite(control.speed_m_s) || !std::isfinite(control.torque_n_m) ||
      !std::isfinite(control.brake)) {
    throw std::invalid_argument("World::step: a non-finite control");
  }
  ensure_ode_thread();  // a pool may move a World between threads
  Impl& m = *impl_;
  const double dt = m.config.step_s / m.config.substeps;
  const bool milestone = m.events.milestone_reached;
  m.events = SimEvents{};
  m.events.milestone_reached = milestone;
  for (int s = 0; s < m.config.substeps; ++s) {
    m.drive(control, dt);
    for (int i = 0; i < m.contact_count; ++i) {
      PendingContact& pc = m.contacts[i];
      dJointID c = dJointCreateContact(m.world.get(), m.contact_group.get(), &pc.contact);
      dJointAttach(c, dGeomGetBody(pc.contact.geom.g1), dGeomGetBody(pc.contact.geom.g2));
    }
    dWorldStep(m.world.get(), dt);
    dJointGroupEmpty(m.contact_group.get());
    m.advance_traffic(dt);
    m.collide();
  }
  m.time_s += m.config.step_s;
  m.read_state();
  m.update_events();
}

const VehicleState& World::state() const { return impl_->state; }
const std::vector<TrafficNow>& World::traffic() const { return impl_->traffic_now; }
const SimEvents& World::events() const { return impl_->events; }
double World::time_s() const { return impl_->time_s; }
const Scenario& World::scenario() const { return impl_->scenario; }
const VehicleParams& World::vehicle() const { return impl_->vehicle; }
const SimConfig& World::config() const { return impl_->config; }

}  // namespace parkrl
