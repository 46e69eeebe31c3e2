// EnvConfig: how a ParkingEnv turns actions into controls, what it observes,
// how it rewards and when an episode ends (docs/architecture.md: one definition
// struct, units in the names). Plain data; the trainer's YAML sets it.
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "sim/sim_config.h"

namespace parkrl {

enum class ControlMode {
  kRarlap,  // the paper: one action = a change of the steering angle, constant forward speed
  kFull,    // steering and signed speed: the policy can stop and reverse
};
enum class ObservationKind {
  kRarlap,  // the paper's eq. 1: agent position, target position, rays, distance
  kEgo,     // target pose in the car frame, speed, steering, scaled rays, previous action
  kGuided,  // ego, plus the planner's route ahead of the car (env/route_guide.h)
  kSlot,    // ego, plus the slot's corners and the last stop in the car frame: what a car knows without a planner
};
enum class RewardKind { kGor, kDpr, kMar, kPose };
enum class SteerInput { kAngle, kRate };     // full mode: action 0 sets the angle, or its rate
enum class SpeedInput { kSpeed, kAccel };    // full mode: action 1 sets the speed, or its change

const char* to_string(ControlMode v);
const char* to_string(ObservationKind v);
const char* to_string(RewardKind v);
const char* to_string(SteerInput v);
const char* to_string(SpeedInput v);
// "gor" | "dpr" | "mar" | "pose"; InputError "<where>: unknown reward ..." otherwise.
RewardKind parse_reward_kind(const std::string& name, const std::string& where);

// The paper's constants (docs/rarlap/paper.md, from the shipped script) and parkrl's
// choices where the paper gives none.
struct RewardConfig {
  double success = 3000.0;   // F_G
  double collision = -100.0; // F_C (also out of bounds)
  double living = -0.1;      // F_L
  // DPR = p_beta - p_alpha * D. Not published; chosen so that DPR equals the
  // living penalty's magnitude at the target and crosses zero 10 m away.
  double dpr_alpha_per_m = 0.01;
  double dpr_beta = 0.1;
  double mar_zeta = 13.0;  // MAR after the milestone: zeta - D
  // pose (full mode): potential-based shaping (Ng et al. 1999) on
  // phi = -distance - heading weight * heading error + inside weight * inside fraction
  //       - speed weight * |speed| * inside fraction,
  // plus a time cost, a bonus for the parked event and a penalty for a crash.
  double pose_success = 100.0;
  double pose_collision = -50.0;
  double pose_time_cost = 0.05;
  double pose_shaping_scale = 1.0;
  double pose_heading_weight_per_rad = 3.0;
  double pose_inside_weight = 5.0;
  // Slowing down inside the slot: -weight * |speed| * inside fraction in phi.
  double pose_speed_weight_per_m_s = 1.0;
  // The shaping's discount. 1, not the trainer's 0.99: with 0.99 and phi ~ -d,
  // standing still d metres away earns (1 - 0.99) d per step, more than the
  // time cost 20 m out. With 1 the shaping telescopes to phi(end) - phi(start).
  double pose_shaping_gamma = 1.0;
  // A cost per decision at which the car stands (below
  // EnvConfig::standstill_m_s after the step) without having parked, beyond
  // the time cost: a stall then costs more than driving on does
  // (docs/planner_free_parker.md, "A cost for standing"). 0: none.
  double pose_standing_cost = 0.0;
};

// The `guided` observation's route (env/route_guide.h).
struct GuideConfig {
  int max_replans = 5;          // per episode, when the car leaves the route
  int max_expansions = 60000;   // per search; a count, not a time, so that a seed gives the same route
  // The route's clearance to the statics, and in the slot (plan/planner_config.h).
  // Wider than the planner driver's outside the slot, so that a learner's
  // small errors stay clear; the driver's in the slot, where a wider one
  // makes the search wander in parallel lots (docs/learned_parker.md).
  double margin_m = 0.2;
  double slot_margin_m = 0.05;
};

// HOPE's action mask from the ray ranges (env/action_mask.h), on full
// control: the commanded speed is capped to what the car can brake from
// within the free travel that the sensed hits leave along its arc; with
// `redirect`, a command whose arc is blocked becomes the nearest arc (of
// `arcs` steering angles, either gear) that is not, as HOPE's mask does.
struct ActionMaskConfig {
  bool enabled = false;
  double margin_m = 0.1;     // the footprint's inflation against the sensed hits
  double brake_m_s2 = 2.5;   // the deceleration the cap assumes (the speed servo's, with room)
  double horizon_m = 2.5;    // how far along the arc it looks
  double step_m = 0.05;      // the arc's sampling
  bool redirect = false;
  double min_travel_m = 0.3;        // an arc with less (and less than its speed needs) is blocked
  int arcs = 21;                    // steering angles per gear that a blocked command may become
  double redirect_speed_m_s = 0.8;  // the speed of a redirected command, at most
  // Near the target slot (the body centre within slot_within_m of the slot's
  // box) the margin is slot_margin_m: a parallel slot leaves less room to its
  // neighbours and curb than margin_m, as the planner's slot margin does
  // (docs/planner_free_parker.md, "A tighter margin at the slot"). Negative:
  // margin_m everywhere.
  double slot_margin_m = -1.0;
  double slot_within_m = 1.5;
  bool slot_margin_parallel_only = false;  // only at a parallel slot (a bay keeps margin_m)
  // The margin grows by this (m per m/s) times the car's speed now, so that
  // a fast car keeps more room than a creeping one: a corner between two
  // rays is missed by more the further the car travels per decision
  // (docs/planner_free_parker.md, "The mask at evaluation"). 0: none.
  double speed_margin_s = 0.0;
  // Where slot_margin_m holds, slot_speed_margin_s instead (a bay's tight
  // turns need the room that a parallel slot's corners do not). Negative:
  // speed_margin_s there too.
  double slot_speed_margin_s = -1.0;
  // The mask also stops the car at the lot's bounds (Scenario::bounds, where
  // an episode ends out of bounds), drawn into its own copy of the scan
  // (env/map_lines.h); the observation's rays do not see them, unlike with
  // EnvConfig::map_lot_bounds.
  bool lot_bounds = false;
};

// The scale of EnvConfig::ray_velocities: a lot's traffic is slower.
inline constexpr double kMaxRayVelocityM_S = 10.0;

struct EnvConfig {
  ControlMode control = ControlMode::kFull;
  ObservationKind observation = ObservationKind::kEgo;
  RewardKind reward = RewardKind::kPose;
  double control_period_s = 0.1;  // one decision; the sim steps SimConfig::step_s within it
  int max_steps = 300;            // decisions per episode, then truncated
  // rarlap mode. The paper's throttle is not published: 2 m/s is walking pace
  // for a car in a lot. One action of +-1 changes the angle by +-0.1 rad.
  double rarlap_speed_m_s = 2.0;
  double rarlap_steer_step_rad = 0.1;
  // Collision as the paper's script checks it: any ray reading, after
  // subtracting the car's half length, at or below this (docs/rarlap/paper.md: 0.2 m).
  // Negative: only the physical contact counts.
  double ray_collision_m = -1.0;
  // rarlap observation: put the heading (rad) in the agent position's third
  // component, which is the constant height in the paper's 3-D frame.
  bool rarlap_observe_heading = false;
  // full mode.
  SteerInput steer_input = SteerInput::kAngle;
  SpeedInput speed_input = SpeedInput::kSpeed;
  double full_max_speed_m_s = 2.5;       // HOPE's +-2.5 m/s (docs/peers.md)
  double full_max_reverse_m_s = 2.5;
  double full_max_accel_m_s2 = 2.0;      // kAccel: speed change per second at action 1
  // kSpeed: |action| below this commands a stop (the brake pedal), so that a
  // stochastic policy can stand still; above it the speed grows from 0.
  double full_stop_deadband = 0.15;
  // ego observation: the target's offset is clipped to this.
  double max_target_distance_m = 40.0;
  // Below this speed the car stands: the slot layout remembers the pose of
  // the last decision it stood at (its own odometry).
  double standstill_m_s = 0.05;
  // Every observation layout but rarlap: one more value per ray after the
  // layout's own, the hit moving vehicle's velocity along the ray
  // (Scan::radial_velocity_m_s) / kMaxRayVelocityM_S, clipped to [-1, 1]:
  // how the car can tell moving traffic from parked cars (docs/traffic.md).
  bool ray_velocities = false;
  // Every observation layout but rarlap: after the ray velocities, the
  // car's pose this many decisions ago, for each entry, in its body frame
  // now (env/pose_history.h, kPoseHistoryFeatures values each): its own
  // history, so that a policy can tell a car that has stood for seconds
  // from one that has just arrived. Empty: none.
  std::vector<int> pose_history_steps;
  // A parallel target slot's back edge (the side away from its aisle end),
  // taken from the map, drawn into the rays as a curb (env/map_slot_edge.h):
  // the rays below curb height and the action mask see it as they would the
  // curb a street has there. A street without curbs then looks like the
  // template's street (docs/planner_free_parker.md, "Streets without
  // curbs"). Bays keep what the rays see: behind a bay there may be room.
  bool map_slot_edge = false;
  // The lot's bounds (Scenario::bounds) drawn into every ray as a wall
  // (env/map_lines.h): the episode ends out of bounds there, and in open
  // ground (a yard's bays with nothing behind them) the rays see nothing
  // there and the mask does not stop the car (docs/planner_free_parker.md,
  // "The lot's bounds drawn").
  bool map_lot_bounds = false;
  // Only the sides of the bounds that come within this distance of the
  // target slot are drawn (infinity: all four), so that a lot with walls
  // looks as it did without the key but for the sides near the slot.
  double map_lot_bounds_within_m = std::numeric_limits<double>::infinity();
  // false: not at a parallel target slot, where map_slot_edge draws the
  // slot's back edge and the street looks as it did without the key.
  bool map_lot_bounds_at_parallel = true;
  RewardConfig rewards;
  GuideConfig guide;  // observation: guided
  ActionMaskConfig action_mask;
  SimConfig sim;
  std::string vehicle;  // a preset name overriding the scenario's; empty: the scenario's
  std::string sensor;   // a preset name overriding the scenario's; empty: the scenario's
};

// The vehicle preset an env drives: the config's override, else the
// scenario's (what a checkpoint records and eval checks against).
inline std::string driven_vehicle(const EnvConfig& config, const std::string& scenario_vehicle) {
  return config.vehicle.empty() ? scenario_vehicle : config.vehicle;
}

// The paper's setting: rarlap control, observation and rays; the chosen
// reward; the ray collision check of its script.
EnvConfig rarlap_env_config(RewardKind reward);

}  // namespace parkrl
