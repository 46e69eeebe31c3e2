// ParkingEnv: one parking environment with Gymnasium semantics (reset, step
// -> observation, reward, terminated, truncated, info). Owns its World, its
// scanner and its RNG (seeded from (seed, env id)); draws every episode's
// Scenario from a shared ScenarioSampler. One thread at a time per env,
// except prepare_next_episode(), which another thread may call meanwhile.
#pragma once

#include <array>
#include <cstdint>
#include <exception>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include "core/rng.h"
#include "env/env_config.h"
#include "env/env_spec.h"
#include "env/pose_history.h"
#include "env/scenario_sampler.h"
#include "scenario/episode.h"
#include "sim/ray_scanner.h"
#include "sim/world.h"

namespace parkrl {

class RouteGuide;

struct StepInfo {
  bool success = false;  // the mode's success: the paper's trigger (rarlap) or parked (full)
  bool collision = false;
  bool collision_moving = false;  // the collision was with moving traffic
  bool out_of_bounds = false;
  bool parked = false;
  bool trigger_touched = false;
  bool milestone_reached = false;
  double position_error_m = 0.0;  // = distance to the slot centre
  double heading_error_deg = 0.0;
  double episode_return = 0.0;
  int episode_length = 0;
  uint64_t scenario_seed = 0;
  std::string level;  // the scenario spec's name (the curriculum's level)
};

struct StepResult {
  float reward = 0.0f;
  bool terminated = false;  // success, collision, out of bounds
  bool truncated = false;   // the step limit (trainers bootstrap here)
  StepInfo info;
};

// The next episode of a ParkingEnv, drawn ahead by prepare_next_episode().
// (Outside the class: a nested struct with member initialisers is not yet
// default-constructible inside it, for clang.)
struct PreparedEpisode {
  std::array<uint64_t, 4> rng_before{};  // the env RNG's state before the seed's draw
  uint64_t seed = 0;
  uint64_t ticket = 0;  // which prepare_next_episode() call drew it
  bool made = false;    // choice, scenario and error are set
  int64_t choice = 0;
  std::optional<Scenario> scenario;
  std::exception_ptr error;  // what making it threw, thrown by the reset that takes it up
};

class ParkingEnv {
 public:
  ParkingEnv(const EnvConfig& config, std::shared_ptr<const ScenarioSampler> sampler, uint64_t seed,
             uint64_t env_id = 0);
  ~ParkingEnv();

  const EnvSpec& spec() const { return spec_; }
  const EnvConfig& config() const { return config_; }

  // A new episode on a scenario drawn with the env's RNG; writes the observation.
  void reset(float* observation);
  // Draws the next episode's seed and makes its scenario now, ahead of the
  // reset that takes them up: the same episode as without, with the costly
  // part done earlier, on any thread (VecEnv's prefetch). Nothing when the
  // next episode is already drawn. reset() makes the scenario itself when
  // it is still being made, or when the sampler has since sent the seed
  // elsewhere (ScenarioSampler::choose).
  void prepare_next_episode();
  // A new episode on a given scenario (evaluation on held-out seeds).
  void reset_to(const Scenario& scenario, uint64_t scenario_seed, float* observation);
  // One decision: the action (clipped to the bounds) held for control_period_s.
  StepResult step(const float* action, float* observation);

  // Recording of the episode's steps (off by default: training does not need it).
  void set_recording(bool on) { recording_ = on; }
  const Episode& episode() const { return episode_; }

  // The RNG that draws the scenarios, for exact resumption of training.
  // A next episode drawn ahead does not count: the state is the one before its draw.
  std::array<uint64_t, 4> rng_state() const;
  void set_rng_state(const std::array<uint64_t, 4>& s);

  // The planner's route (observation `guided`), else nullptr.
  const RouteGuide* guide() const { return guide_.get(); }
  // The guide's expert action for the current state (full mode); false
  // without a guide.
  bool expert_action(float* action) const;

  // The last action, clipped to the bounds (zeros after a reset): what the
  // observation shows as the previous action.
  const std::vector<double>& last_action() const { return action_; }
  // Whether the car stands still (|speed| below env.standstill_m_s).
  bool standing() const;
  // The car's pose at the last decision it stood still at (the episode's
  // start at first): the slot layout's memory.
  const Pose2& last_stop_pose() const { return last_stop_; }
  // The inputs after the layout's own (and the guide's route): the ray
  // velocities of `scan`, then the pose history (EnvConfig's ray_velocities
  // and pose_history_steps), written at their place in `observation`.
  void write_extra_inputs(const Scan& scan, float* observation) const;

  const World& world() const { return *world_; }
  const Scan& scan() const { return scan_; }
  const VehicleParams& vehicle() const { return vehicle_; }

 private:
  void start_episode(const Scenario& scenario, uint64_t scenario_seed, float* observation);
  VehicleControl control_from_action();
  // The rays from the car's pose (with the map's slot edge drawn in when configured).
  void scan();
  void simulate(const VehicleControl& u);
  void observe(float* observation) const;
  double potential() const;
  // The mode's success: the paper's trigger (rarlap) or the parked event (full).
  bool succeeded(const SimEvents& e) const;
  void record(double reward);

  // The next episode's seed, and its scenario when already made.
  PreparedEpisode take_next_episode();

  EnvConfig config_;
  std::shared_ptr<const ScenarioSampler> sampler_;
  // rng_, next_ and next_tickets_ are shared with prepare_next_episode() on another thread.
  mutable std::mutex next_mutex_;
  std::optional<PreparedEpisode> next_;
  uint64_t next_tickets_ = 0;
  Rng rng_;
  VehicleParams vehicle_;
  RayLayout layout_;
  EnvSpec spec_;
  int physics_steps_per_decision_ = 5;
  std::unique_ptr<World> world_;
  std::string level_;
  std::unique_ptr<RayScanner> scanner_;
  Scan scan_;
  std::unique_ptr<RouteGuide> guide_;
  Scenario guide_scenario_;  // what the guide plans on where the lot has traffic

  // Episode state.
  uint64_t scenario_seed_ = 0;
  std::vector<double> action_;  // the last action, clipped
  double steer_command_rad_ = 0.0;
  double speed_command_m_s_ = 0.0;
  double potential_ = 0.0;
  Pose2 last_stop_;
  PoseHistory pose_history_;  // EnvConfig::pose_history_steps
  int extra_inputs_at_ = 0;    // where the ray velocities, then the pose history, start
  double return_ = 0.0;
  int length_ = 0;
  bool recording_ = false;
  Episode episode_;
};

}  // namespace parkrl
