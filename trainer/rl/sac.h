// SAC (Haarnoja et al. 2018) for continuous actions, CleanRL's recipe
// (docs/peers.md): tanh-squashed Gaussian actor with the log-det correction and
// log-std bounds, twin Q networks with Polyak-averaged targets, automatically
// tuned temperature with target entropy -|A|, replay buffer, random warm-up
// steps, a configurable number of env steps per gradient step, truncation
// bootstrapped (the replay stores the true final observation). The twin
// critics' passes run side by side on two threads when set_threads(2) is
// given; each network's arithmetic is the same on either thread, so the
// weights do not depend on the thread count. Not thread-safe.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "core/rng.h"
#include "trainer/rl/adam.h"
#include "trainer/rl/batch_env.h"
#include "trainer/rl/communicator.h"
#include "trainer/rl/mlp.h"
#include "trainer/rl/policy_math.h"
#include "trainer/rl/ppo.h"
#include "trainer/rl/replay_buffer.h"
#include "trainer/rl/running_stats.h"

namespace parkrl {

struct SacConfig {
  double learning_rate = 3e-4;
  int batch_size = 256;
  int buffer_size = 1000000;
  int learning_starts = 5000;   // env steps of uniform random actions first
  double tau = 0.005;           // Polyak factor of the targets
  double gamma = 0.99;
  double steps_per_update = 1.0;  // env steps (over all envs) per gradient step
  double init_alpha = 1.0;
  bool autotune_alpha = true;
  int hidden_units = 256;
  int hidden_layers = 2;
  bool normalize_observations = true;
  double observation_clip = 10.0;
  double reward_scale = 1.0;
  double log_std_min = -5.0;
  double log_std_max = 2.0;
  bool operator==(const SacConfig&) const = default;
};

struct SacUpdateStats {
  int updates = 0;
  double q_loss = 0.0;
  double actor_loss = 0.0;
  double alpha = 0.0;
  double entropy = 0.0;  // -mean log pi
  double q_mean = 0.0;
};

class Sac {
 public:
  Sac(const SacConfig& config, int observation_size, int action_size, uint64_t seed);

  // One step of every env, then the gradient steps now due. `env_steps` is
  // the number of env steps taken before this call (for the warm-up).
  SacUpdateStats iterate(BatchEnv& env, int64_t env_steps, EpisodeStats* episodes);
  void act_deterministic(const float* raw_obs, int n, float* actions);
  // Actions sampled from the squashed Gaussian with `rng`.
  void act_sampled(const float* raw_obs, int n, Rng& rng, float* actions);

  const SacConfig& config() const { return config_; }
  int observation_size() const { return obs_size_; }
  int action_size() const { return act_size_; }
  // Checkpoint state: [actor | q1 | q2], targets [q1 | q2], log alpha. The
  // parameters are owned here and the networks view them: the setters copy
  // into that storage (std::invalid_argument for another size).
  const AlignedFloats& params() const { return params_; }
  const AlignedFloats& target_params() const { return target_params_; }
  void set_params(const std::vector<float>& values);
  void set_target_params(const std::vector<float>& values);
  // Rank `root`'s parameters, targets and temperature on every rank.
  void broadcast_weights(Communicator& comm, int root);
  float& log_alpha() { return log_alpha_; }
  Adam& actor_adam() { return actor_adam_; }
  Adam& critic_adam() { return critic_adam_; }
  Adam& alpha_adam() { return alpha_adam_; }
  RunningMeanStd& obs_stats() { return obs_rms_; }
  Rng& rng() { return rng_; }
  // Data-parallel training: gradients and statistics are averaged over its
  // ranks (default: one process). Not owned.
  void set_communicator(Communicator* comm) { comm_ = comm; }
  // Threads for the update (1 or 2: the twin critics side by side).
  void set_threads(int threads) { threads_ = threads >= 2 ? 2 : 1; }
  double& pending_updates() { return pending_updates_; }
  const Mlp<float>& actor() const { return actor_; }
  const Mlp<float>& q1() const { return q1_; }
  int critic_offset() const { return actor_.num_params(); }
  ReplayBuffer& replay() { return replay_; }

 private:
  // Points the networks at their spans of params_ and target_params_ (once: the storage never moves).
  void bind_networks();
  using Matrix = Mlp<float>::Matrix;
  // One gradient step: a minibatch, the critics, the actor, the
  // temperature, the targets.
  void update(SacUpdateStats* stats);
  void sample_minibatch();
  void draw_noise();  // eps_: a standard normal per action and sample
  void critic_step(float alpha, SacUpdateStats* stats);
  void actor_step(float alpha, SacUpdateStats* stats);
  void temperature_step();
  void polyak_step();
  void normalize(const float* raw, float* out, int n) const;
  // The actor's output (means, raw log-stds) for raw observations.
  const Matrix& actor_output(const float* raw_obs, int n);

  SacConfig config_;
  int obs_size_, act_size_;
  Rng rng_;
  Communicator* comm_ = &single_process();
  Mlp<float> actor_, q1_, q2_, q1_target_, q2_target_;
  AlignedFloats params_, grads_, target_params_, target_grads_;
  float log_alpha_ = 0.0f;
  Adam actor_adam_, critic_adam_, alpha_adam_;
  RunningMeanStd obs_rms_;
  ReplayBuffer replay_;
  double pending_updates_ = 0.0;
  int threads_ = 1;
  // Scratch, sized on the first update and reused.
  std::vector<float> step_obs_, step_actions_, norm_buf_;
  Matrix obs_mb_, next_mb_, q_in_, q_next_in_, eps_, d_out_;
  Vec<float> rewards_mb_, terminated_mb_, y_, target_q1_, target_q2_, q1_mb_, q2_mb_, c1_, c2_, d_log_prob_;
  Matrix d1_, d2_, dq1_in_, dq2_in_, d_action_, d_mean_, d_raw_;
  SquashedSample<float> next_, cur_;
};

}  // namespace parkrl
