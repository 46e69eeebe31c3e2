#include "env/parking_env.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.h"
#include "env/action_map.h"
#include "env/action_mask.h"
#include "env/map_lines.h"
#include "env/map_slot_edge.h"
#include "env/observation.h"
#include "env/reward.h"
#include "env/route_guide.h"
#include "env/standing_traffic.h"
#include "scenario/vehicle_presets.h"

namespace parkrl {

const char* to_string(ControlMode v) { return v == ControlMode::kRarlap ? "rarlap" : "full"; }
const char* to_string(ObservationKind v) {
  switch (v) {
    case ObservationKind::kRarlap: return "rarlap";
    case ObservationKind::kEgo: return "ego";
    case ObservationKind::kGuided: return "guided";
    case ObservationKind::kSlot: return "slot";
  }
  return "?";
}
const char* to_string(RewardKind v) {
  switch (v) {
    case RewardKind::kGor: return "gor";
    case RewardKind::kDpr: return "dpr";
    case RewardKind::kMar: return "mar";
    case RewardKind::kPose: return "pose";
  }
  return "?";
}
RewardKind parse_reward_kind(const std::string& name, const std::string& where) {
  for (RewardKind k : {RewardKind::kGor, RewardKind::kDpr, RewardKind::kMar, RewardKind::kPose}) {
    if (name == to_string(k)) return k;
  }
  throw InputError(where + ": unknown reward '" + name + "' (known: gor, dpr, mar, pose)");
}

const char* to_string(SteerInput v) { return v == SteerInput::kAngle ? "angle" : "rate"; }
const char* to_string(SpeedInput v) { return v == SpeedInput::kSpeed ? "speed" : "accel"; }

EnvConfig rarlap_env_config(RewardKind reward) {
  EnvConfig c;
  c.control = ControlMode::kRarlap;
  c.observation = ObservationKind::kRarlap;
  c.reward = reward;
  c.ray_collision_m = 0.2;  // docs/rarlap/paper.md: F_C when a reading minus 2 m is <= 0.2 m
  c.max_steps = 400;
  return c;
}

ParkingEnv::ParkingEnv(const EnvConfig& config, std::shared_ptr<const ScenarioSampler> sampler, uint64_t seed,
                       uint64_t env_id)
    : config_(config), sampler_(std::move(sampler)), rng_(Rng::stream(seed, env_id)) {
  vehicle_ = vehicle_preset(driven_vehicle(config_, sampler_->vehicle_preset()), "env");
  layout_ = ray_layout_preset(config_.sensor.empty() ? sampler_->sensor_preset() : config_.sensor, "env");
  const double ratio = config_.control_period_s / config_.sim.step_s;
  physics_steps_per_decision_ = static_cast<int>(std::lround(ratio));
  if (physics_steps_per_decision_ < 1 || std::abs(ratio - physics_steps_per_decision_) > 1e-9) {
    throw InputError("env: control_period_s " + std::to_string(config_.control_period_s) +
                     " must be a whole multiple of the physics step " + std::to_string(config_.sim.step_s));
  }
  if (config_.max_steps < 1) throw InputError("env: max_steps must be >= 1");
  const int rays = static_cast<int>(layout_.rays.size());
  spec_.action_size = config_.control == ControlMode::kRarlap ? 1 : 2;
  spec_.action_low.assign(spec_.action_size, -1.0f);
  spec_.action_high.assign(spec_.action_size, 1.0f);
  spec_.observation_size = observation_size(config_.observation, rays, spec_.action_size);
  observation_bounds(config_.observation, rays, spec_.action_size, layout_.max_range_m, &spec_.observation_low,
                     &spec_.observation_high);
  extra_inputs_at_ = spec_.observation_size;
  const bool extra_inputs = config_.ray_velocities || !config_.pose_history_steps.empty();
  if (extra_inputs && config_.observation == ObservationKind::kRarlap) {
    throw InputError(std::string("env: ") + (config_.ray_velocities ? "ray_velocities" : "pose_history_steps") +
                     " extends the ego, guided and slot observations, not the paper's rarlap one");
  }
  int history_depth = 0;
  for (int back : config_.pose_history_steps) {
    if (back < 1) throw InputError("env: pose_history_steps must be >= 1, found " + std::to_string(back));
    history_depth = std::max(history_depth, back);
  }
  pose_history_ = PoseHistory(history_depth);
  const int extra = (config_.ray_velocities ? rays : 0) +
                    kPoseHistoryFeatures * static_cast<int>(config_.pose_history_steps.size());
  spec_.observation_size += extra;
  spec_.observation_low.insert(spec_.observation_low.end(), extra, -1.0f);
  spec_.observation_high.insert(spec_.observation_high.end(), extra, 1.0f);
  spec_.control_period_s = config_.control_period_s;
  spec_.max_steps = config_.max_steps;
  action_.assign(spec_.action_size, 0.0);
  scanner_ = std::make_unique<RayScanner>(layout_);
  if (config_.observation == ObservationKind::kGuided) {
    if (config_.control != ControlMode::kFull) {
      throw InputError("env: observation 'guided' needs control 'full' (the route has reverse segments)");
    }
    if (config_.guide.max_replans < 0 || config_.guide.max_expansions < 1) {
      throw InputError("env: guide.max_replans must be >= 0 and guide.max_expansions >= 1");
    }
    guide_ = std::make_unique<RouteGuide>(vehicle_, config_.guide);
  }
}

ParkingEnv::~ParkingEnv() = default;

void ParkingEnv::scan() {
  scanner_->scan(*world_, &scan_);
  const Scenario& sc = world_->scenario();
  if (draws_map_slot_edge(config_, sc.target)) {
    draw_slot_back_edge(sc.target, world_->state().pose, layout_, config_.sim.curb_height_m, &scan_);
  }
  if (config_.map_lot_bounds && (config_.map_lot_bounds_at_parallel || !is_parallel_slot(sc.target))) {
    draw_lot_bounds(sc.bounds, sc.target.box, config_.map_lot_bounds_within_m, world_->state().pose, layout_, &scan_);
  }
}

void ParkingEnv::prepare_next_episode() {
  std::unique_lock<std::mutex> lock(next_mutex_);
  if (next_) return;
  next_.emplace();
  next_->rng_before = rng_.state();
  next_->seed = rng_.next_u64();
  next_->ticket = ++next_tickets_;
  const uint64_t seed = next_->seed, ticket = next_->ticket;
  lock.unlock();
  int64_t choice = 0;
  std::optional<Scenario> scenario;
  std::exception_ptr error;
  try {
    choice = sampler_->choose(seed);
    scenario = sampler_->draw(choice, seed);
  } catch (...) {
    error = std::current_exception();
  }
  lock.lock();
  // Kept only if no reset has taken the seed meanwhile (it then made its own).
  if (!next_ || next_->ticket != ticket) return;
  next_->made = true;
  next_->choice = choice;
  next_->scenario = std::move(scenario);
  next_->error = error;
}

PreparedEpisode ParkingEnv::take_next_episode() {
  std::lock_guard<std::mutex> lock(next_mutex_);
  PreparedEpisode next;
  if (next_) {
    next = std::move(*next_);
    next_.reset();
  } else {
    next.seed = rng_.next_u64();
  }
  return next;
}

void ParkingEnv::reset(float* observation) {
  // A scenario still being made is not waited for: the reset makes its own.
  PreparedEpisode next = take_next_episode();
  // Made ahead under a choice the sampler still gives: the same scenario as
  // made now (ScenarioSampler::choose). Else, or when nothing was made, now.
  const int64_t choice = sampler_->choose(next.seed);
  const bool made = next.made && next.choice == choice;
  if (made && next.error) std::rethrow_exception(next.error);
  start_episode(made ? *next.scenario : sampler_->draw(choice, next.seed), next.seed, observation);
}

std::array<uint64_t, 4> ParkingEnv::rng_state() const {
  std::lock_guard<std::mutex> lock(next_mutex_);
  return next_ ? next_->rng_before : rng_.state();
}

void ParkingEnv::set_rng_state(const std::array<uint64_t, 4>& s) {
  std::lock_guard<std::mutex> lock(next_mutex_);
  next_.reset();
  rng_.set_state(s);
}

void ParkingEnv::reset_to(const Scenario& scenario, uint64_t scenario_seed, float* observation) {
  start_episode(scenario, scenario_seed, observation);
}

void ParkingEnv::start_episode(const Scenario& scenario, uint64_t scenario_seed, float* observation) {
  if (!world_) {
    world_ = std::make_unique<World>(scenario, vehicle_, config_.sim);
  } else {
    world_->set_scenario(scenario);
  }
  world_->reset(scenario.start);
  last_stop_ = world_->state().pose;
  pose_history_.reset(last_stop_);
  scanner_->reseed(scenario_seed ^ 0x5ca9'5eedULL);
  scan();
  if (guide_) {
    guide_->begin(scenario_to_plan_on(world_->scenario(), world_->traffic(), &guide_scenario_), world_->state(),
                  config_.control_period_s);
  }
  scenario_seed_ = scenario_seed;
  std::fill(action_.begin(), action_.end(), 0.0);
  steer_command_rad_ = 0.0;
  speed_command_m_s_ = 0.0;
  potential_ = potential();
  return_ = 0.0;
  length_ = 0;
  episode_ = Episode{};
  episode_.scenario_seed = scenario_seed;
  episode_.spec_name = scenario.spec_name;
  episode_.with_traffic = !scenario.traffic.empty();
  episode_.with_pedestrians = has_pedestrians(scenario.traffic);
  if (recording_) episode_.rays = layout_;
  level_ = scenario.spec_name;
  if (recording_) record(0.0);
  observe(observation);
}

StepResult ParkingEnv::step(const float* action, float* observation) {
  // 1. The action, clipped to the spec's bounds (kept for the observation).
  for (int a = 0; a < spec_.action_size; ++a) {
    const float v = std::isfinite(action[a]) ? action[a] : 0.0f;
    action_[a] = std::clamp(v, spec_.action_low[a], spec_.action_high[a]);
  }
  // 2. Physics for one control period, or until the episode ends.
  simulate(control_from_action());
  // 3. Sensors, the route, events, reward, flags.
  scan();
  if (standing()) last_stop_ = world_->state().pose;
  pose_history_.push(world_->state().pose);
  if (guide_) guide_->update(world_->state(), config_.control_period_s);
  const SimEvents& e = world_->events();
  const bool ray_crash = config_.ray_collision_m >= 0.0 &&
                         scan_.min_range_m() - 0.5 * vehicle_.length_m <= config_.ray_collision_m;
  const bool success = succeeded(e);
  const bool crashed = !success && (e.collision || e.out_of_bounds || ray_crash);
  RewardInput in;
  in.success = success;
  in.crashed = crashed;
  in.distance_m = e.position_error_m;
  in.milestone_reached = e.milestone_reached;
  in.potential_before = potential_;
  potential_ = potential();
  in.potential_after = potential_;
  in.standing = standing();
  const double r = reward(config_.reward, config_.rewards, in);
  return_ += r;
  ++length_;

  StepResult out;
  out.reward = static_cast<float>(r);
  out.terminated = success || crashed;
  out.truncated = !out.terminated && length_ >= config_.max_steps;
  StepInfo& info = out.info;
  info.success = success;
  info.collision = e.collision || ray_crash;
  info.collision_moving = e.collision_moving;
  info.out_of_bounds = e.out_of_bounds;
  info.parked = e.parked;
  info.trigger_touched = e.trigger_touched;
  info.milestone_reached = e.milestone_reached;
  info.position_error_m = e.position_error_m;
  info.heading_error_deg = rad_to_deg(e.heading_error_rad);
  info.episode_return = return_;
  info.episode_length = length_;
  info.scenario_seed = scenario_seed_;
  info.level = level_;
  // 4. The observation and the record.
  observe(observation);
  if (recording_) {
    record(r);
    if (out.terminated || out.truncated) {
      episode_.outcome = success                ? EpisodeOutcome::kSuccess
                         : e.out_of_bounds      ? EpisodeOutcome::kOutOfBounds
                         : crashed              ? EpisodeOutcome::kCollision
                                                : EpisodeOutcome::kTimeout;
      episode_.episode_return = return_;
      episode_.final_position_error_m = e.position_error_m;
      episode_.final_heading_error_deg = info.heading_error_deg;
      episode_.parked = e.parked;
      episode_.trigger_touched = e.trigger_touched;
      episode_.milestone_reached = e.milestone_reached;
      episode_.collision_moving = crashed && e.collision_moving;
      const auto& traffic = world_->scenario().traffic.vehicles;
      episode_.collision_pedestrian = episode_.collision_moving && e.collision_vehicle >= 0 &&
                                      static_cast<size_t>(e.collision_vehicle) < traffic.size() &&
                                      traffic[static_cast<size_t>(e.collision_vehicle)].pedestrian;
    }
  }
  return out;
}

VehicleControl ParkingEnv::control_from_action() {
  VehicleControl u;
  const double dt = config_.control_period_s;
  if (config_.control == ControlMode::kRarlap) {
    // The paper's eq. 2-3: S_t = S_{t-1} + dS(a_t); constant forward speed.
    steer_command_rad_ = std::clamp(steer_command_rad_ + action_[0] * config_.rarlap_steer_step_rad,
                                    -vehicle_.max_steer_rad, vehicle_.max_steer_rad);
    u.steer_rad = steer_command_rad_;
    u.speed_m_s = config_.rarlap_speed_m_s;
    return u;
  }
  if (config_.steer_input == SteerInput::kAngle) {
    steer_command_rad_ = full_action_steer_rad(vehicle_, action_[0]);
  } else {
    steer_command_rad_ = std::clamp(steer_command_rad_ + action_[0] * vehicle_.steer_rate_rad_s * dt,
                                    -vehicle_.max_steer_rad, vehicle_.max_steer_rad);
  }
  const double a = action_[1];
  if (config_.speed_input == SpeedInput::kSpeed) {
    speed_command_m_s_ = full_action_speed_m_s(config_, a);
  } else {
    speed_command_m_s_ = std::clamp(speed_command_m_s_ + a * config_.full_max_accel_m_s2 * dt,
                                    -config_.full_max_reverse_m_s, config_.full_max_speed_m_s);
  }
  if (config_.action_mask.enabled) {
    const VehicleState& now = world_->state();
    const MaskedCommand m = mask_command_at(scan_, layout_, world_->scenario(), vehicle_, config_.action_mask, now,
                                            steer_command_rad_, speed_command_m_s_, dt);
    steer_command_rad_ = m.steer_rad;
    speed_command_m_s_ = m.speed_m_s;
  }
  u.steer_rad = steer_command_rad_;
  u.speed_m_s = speed_command_m_s_;
  return u;
}

void ParkingEnv::simulate(const VehicleControl& u) {
  for (int i = 0; i < physics_steps_per_decision_; ++i) {
    world_->step(u);
    const SimEvents& e = world_->events();
    if (e.collision || e.out_of_bounds || succeeded(e)) break;
  }
}

bool ParkingEnv::succeeded(const SimEvents& e) const {
  return config_.control == ControlMode::kRarlap ? e.trigger_touched : e.parked;
}

bool ParkingEnv::standing() const { return std::abs(world_->state().speed_m_s) < config_.standstill_m_s; }

double ParkingEnv::potential() const {
  const SimEvents& e = world_->events();
  return pose_potential(config_.rewards, e.position_error_m, e.heading_error_rad, e.inside_fraction,
                        world_->state().speed_m_s);
}

void ParkingEnv::observe(float* observation) const {
  ObservationInput in{&world_->state(), &world_->scenario().target, &scan_, &vehicle_, &config_, action_.data(),
                      spec_.action_size, &last_stop_};
  build_observation(config_.observation, in, observation);
  if (guide_) {
    const int ego = observation_size(ObservationKind::kEgo, static_cast<int>(scan_.range_m.size()), spec_.action_size);
    guide_->write_features(world_->state().pose, observation + ego);
  }
  write_extra_inputs(scan_, observation);
}

void ParkingEnv::write_extra_inputs(const Scan& scan, float* observation) const {
  float* extra = observation + extra_inputs_at_;
  if (config_.ray_velocities) {
    const size_t rays = scan.radial_velocity_m_s.size();
    for (size_t i = 0; i < rays; ++i) {
      extra[i] = static_cast<float>(std::clamp(scan.radial_velocity_m_s[i] / kMaxRayVelocityM_S, -1.0, 1.0));
    }
    extra += rays;
  }
  write_pose_history(world_->state().pose, pose_history_, config_.pose_history_steps, extra);
}

bool ParkingEnv::expert_action(float* action) const {
  if (!guide_) return false;
  command_to_full_action(config_, vehicle_, guide_->expert_steer_rad(), guide_->expert_speed_m_s(), action);
  return true;
}

void ParkingEnv::record(double reward) {
  const VehicleState& s = world_->state();
  EpisodeStep step;
  step.time_s = world_->time_s();
  step.pose = s.pose;
  step.speed_m_s = s.speed_m_s;
  step.steer_rad = s.steer_rad;
  step.gear = s.gear == Gear::kForward ? 1 : -1;
  step.action = length_ == 0 ? std::vector<double>(spec_.action_size, 0.0) : action_;
  step.reward = reward;
  step.min_range_m = scan_.min_range_m();
  step.ranges_m = scan_.range_m;
  if (world_->scenario().traffic.holds_for_car) {
    for (const TrafficNow& v : world_->traffic()) step.traffic_track_s.push_back(v.track_time_s);
  }
  // Clearance only when recording: O(statics) per step is fine for evaluation.
  const OrientedBox car{s.pose.position(), s.pose.heading_rad, vehicle_.length_m, vehicle_.width_m};
  step.clearance_m = 1000.0;  // finite for JSON when nothing is there; more than any lot
  for (const StaticBox& b : world_->scenario().statics) step.clearance_m = std::min(step.clearance_m, box_distance_m(car, b.box));
  episode_.steps.push_back(std::move(step));
}

}  // namespace parkrl
