// PPO (Schulman et al. 2017) for continuous actions, CleanRL's recipe
// plus SB3's bootstrap of V(final observation) on truncation: diagonal
// Gaussian policy with a state-independent log-std, separate actor and
// critic MLPs in one flat parameter vector, GAE(lambda), clipped surrogate,
// optional value clipping, entropy bonus, minibatch epochs, global gradient
// clipping, Adam. The keys where ML-Agents' PPO computes differently
// (initialisation, activation, action mapping, advantage normalisation,
// entropy, schedules' ends) are options; docs/rarlap/mlagents_fidelity.md
// says what each does and what it measured.
// Not thread-safe (the environment steps on its own threads; the update
// may use two of its own, set_threads).
#pragma once

#include <cstdint>
#include <vector>

#include "core/rng.h"
#include "trainer/rl/adam.h"
#include "trainer/rl/batch_env.h"
#include "trainer/rl/communicator.h"
#include "trainer/rl/gear_head.h"
#include "trainer/rl/mlp.h"
#include "trainer/rl/running_stats.h"
#include "trainer/rl/schedule.h"

namespace parkrl {

// Weight initialisation of the actor and critic.
//   cleanrl:  orthogonal, gain sqrt(2) hidden, 0.01 mean head, 1 value head;
//   mlagents: Kaiming-normal hidden layers (gain 1), Kaiming-normal mean head
//             with gain 0.2, Xavier-uniform value head (gain 1).
enum class PpoInit { kCleanRl, kMlAgents };
// Advantages normalised per minibatch (CleanRL) or once over the whole
// rollout buffer (ML-Agents).
enum class AdvantageNormalization { kMinibatch, kBuffer };
// The entropy bonus as the sum over action dimensions (the Gaussian's
// entropy) or their mean (ML-Agents).
enum class EntropyOverActions { kSum, kMean };
// When the observation normaliser learns: before every rollout step
// (CleanRL), or once from the whole rollout before the update, which then
// normalises the stored raw observations and re-estimates their values
// with the new statistics (ML-Agents, per trajectory).
enum class NormalizerUpdate { kStep, kRollout };
// What the actor's output is. kGaussian: the diagonal Gaussian's mean.
// kGear: the gear head (trainer/rl/gear_head.h) for full control's
// [steer, speed]: a gear classification with a steering and a speed per
// gear, cloned by likelihood. PPO's update has no gradient for it yet: with
// the gear head the updates train the critic only, the actor keeps its clone.
enum class ActorHead { kGaussian, kGear };
const char* to_string(ActorHead v);
const char* to_string(PpoInit v);
const char* to_string(NormalizerUpdate v);
const char* to_string(AdvantageNormalization v);
const char* to_string(EntropyOverActions v);

struct PpoConfig {
  int rollout_steps = 128;  // per environment and update (ML-Agents: buffer_size / envs)
  int minibatch_size = 512;
  int epochs = 4;
  double gamma = 0.99;
  double gae_lambda = 0.95;
  Schedule learning_rate{Schedule::Kind::kLinear, 3e-4, 0.0};
  Schedule clip{Schedule::Kind::kConstant, 0.2, 0.2};
  Schedule entropy_coef{Schedule::Kind::kConstant, 0.0, 0.0};
  double value_coef = 0.5;
  bool clip_value = false;
  double max_grad_norm = 0.5;
  int hidden_units = 64;
  int hidden_layers = 2;
  Activation activation = Activation::kTanh;
  bool normalize_observations = true;
  double observation_clip = 10.0;
  bool scale_rewards = true;  // divide by the std of the discounted return
  double reward_clip = 10.0;
  double init_log_std = 0.0;
  double adam_eps = 1e-5;
  PpoInit init = PpoInit::kCleanRl;
  // The environment receives clamp(a, -c, c) / c of the Gaussian sample a:
  // c = 1 clips to the action box, ML-Agents' c = 3 makes a standard
  // deviation of 1 act as 1/3. Log-probabilities are of the unclipped sample.
  double action_clip = 1.0;
  AdvantageNormalization advantage_normalization = AdvantageNormalization::kMinibatch;
  EntropyOverActions entropy_over_actions = EntropyOverActions::kSum;
  NormalizerUpdate normalizer_update = NormalizerUpdate::kStep;
  ActorHead actor_head = ActorHead::kGaussian;
  // The gear head's stand class: speed actions within +-this (the env's
  // stop dead band, env.full_stop_deadband; not a key of its own).
  double gear_stand_below = 0.15;
  bool operator==(const PpoConfig&) const = default;
};

struct EpisodeStats {
  int episodes = 0;
  double return_sum = 0.0;
  double length_sum = 0.0;
  int successes = 0;
  int collisions = 0;
  std::vector<EpisodeEnd> ends;  // every episode that ended

  void add(const EpisodeEnd& e) {
    ++episodes;
    return_sum += e.episode_return;
    length_sum += e.length;
    successes += e.success;
    collisions += e.collision;
    ends.push_back(e);
  }
};

struct PpoUpdateStats {
  double policy_loss = 0.0;
  double value_loss = 0.0;
  double entropy = 0.0;
  double approx_kl = 0.0;
  double clip_fraction = 0.0;
  double explained_variance = 0.0;
  double grad_norm = 0.0;
  double learning_rate = 0.0;
};

class Ppo {
 public:
  Ppo(const PpoConfig& config, int observation_size, int action_size, uint64_t seed);

  // Collects rollout_steps x num_envs transitions (the env must have been
  // reset), then updates. `progress` in [0, 1] drives the schedules.
  PpoUpdateStats iterate(BatchEnv& env, double progress, EpisodeStats* episodes);
  // Deterministic actions (the mean, mapped as the samples are: clamp(m, -c, c) / c; the gear head: its
  // likeliest gear's action) for raw observations.
  void act_deterministic(const float* raw_obs, int n, float* actions);
  // Actions sampled from the policy with `rng` (mapped to [-1, 1] by action_clip).
  void act_sampled(const float* raw_obs, int n, Rng& rng, float* actions);
  // The critic's value of raw observations (in scaled-reward units).
  void values(const float* raw_obs, int n, float* out);
  // Behaviour cloning, a warm start from demonstrations (a planner's): the
  // observations update the normaliser, then `epochs` passes of Adam on the
  // mean squared error between the policy's mean and the expert's actions
  // (row-major, n rows each; in the environment's [-1, 1], so the mean's
  // target is action_clip times them). The optimiser is reset afterwards, so that
  // PPO starts with fresh moments. Returns the last epoch's mean loss. With
  // the gear head, the gears' cross-entropy plus the label gear's squared
  // errors is minimised, and the returned figure is the squared error of
  // the deterministic action (comparable with the Gaussian's);
  // last_gear_stats() holds the last epoch's cross-entropy and accuracy.
  double behaviour_clone(const float* raw_obs, const float* expert_actions, int n, int epochs, double learning_rate);
  const GearCloneStats& last_gear_stats() const { return gear_stats_; }
  bool gear_head() const { return config_.actor_head == ActorHead::kGear; }
  // Every action's log standard deviation (construction; after imitation, PPO's exploration).
  void set_log_std(double log_std);
  // While frozen, updates train the critic only: the actor and its log-std
  // get no gradient, so with the fresh Adam moments cloning leaves they do
  // not move. For a critic warm-up after imitation (the critic has never
  // seen a return); measured on the learned parker, it did not help
  // (docs/learned_parker.md).
  void set_actor_frozen(bool frozen) { actor_frozen_ = frozen; }

  const PpoConfig& config() const { return config_; }
  int observation_size() const { return obs_size_; }
  int action_size() const { return act_size_; }
  // The state a checkpoint saves. The parameters [actor | log-std | critic]
  // are owned here and the networks view them: set_params copies into that
  // storage (std::invalid_argument for another size).
  const AlignedFloats& params() const { return params_; }
  void set_params(const std::vector<float>& values);
  // Rank `root`'s parameters on every rank.
  void broadcast_params(Communicator& comm, int root);
  Adam& adam() { return adam_; }
  RunningMeanStd& obs_stats() { return obs_rms_; }
  RunningMeanStd& return_stats() { return ret_rms_; }
  std::vector<double>& running_returns() { return running_returns_; }
  Rng& rng() { return rng_; }
  // Data-parallel training: gradients and statistics are averaged over its
  // ranks (default: one process). Not owned.
  void set_communicator(Communicator* comm) { comm_ = comm; }
  // With 2 or more, the update runs the actor's and the critic's passes on
  // two threads (trainer/rl/side_by_side.h); the bytes are the same.
  void set_threads(int threads) { threads_ = threads >= 2 ? 2 : 1; }
  // Parameter offsets: actor, log-std, critic.
  int actor_offset() const { return 0; }
  int log_std_offset() const { return actor_.num_params(); }
  int critic_offset() const { return actor_.num_params() + act_size_; }
  const Mlp<float>& actor() const { return actor_; }
  const Mlp<float>& critic() const { return critic_; }

 private:
  using Matrix = Mlp<float>::Matrix;
  void normalize(const float* raw, float* out, int n);
  // The actor's mean for raw observations (normalised first).
  const Matrix& actor_mean(const float* raw_obs, int n);
  PpoUpdateStats update(double progress);
  // iterate()'s stages: the rollout buffers for n envs; step t's actions
  // (sampled) and values; step t's rewards (scaled, truncations
  // bootstrapped) and episode ends; the per-rollout normaliser's update
  // and the values estimated again with it.
  void resize_rollout(int n);
  void act_in_rollout(int t, int n, const Matrix& mean, const Matrix& value);
  void record_step(int t, const BatchEnv& env, EpisodeStats* episodes);
  void renormalize_rollout();
  // A fresh optimiser for every parameter (construction, and after cloning).
  void reset_adam();
  // What the environment receives for a Gaussian sample or mean.
  float env_action(float a) const;
  // The gear head's env action for column i of `out`: the likeliest gear
  // and no noise, or (rng given) a gear drawn from its probabilities and
  // the log-std's noise.
  void gear_env_action(const Matrix& out, int i, Rng* rng, float* action) const;
  // Buffer-wide advantage normalisation (over every rank's rollout).
  void normalize_advantages();
  // 0 .. n-1 in an order drawn from the agent's RNG (minibatches).
  void shuffle_order(int n, std::vector<int>* order);

  PpoConfig config_;
  int obs_size_, act_size_;
  Rng rng_;
  Communicator* comm_ = &single_process();
  int threads_ = 1;
  Mlp<float> actor_, critic_;
  AlignedFloats params_, grads_;
  Adam adam_;
  RunningMeanStd obs_rms_, ret_rms_;
  std::vector<double> running_returns_;  // per env, for reward scaling

  // Rollout storage, T x N rows.
  int rows_ = 0;
  std::vector<float> raw_obs_;  // normalizer_update: rollout
  std::vector<float> obs_, actions_, log_probs_, values_, rewards_, dones_, advantages_, returns_;
  std::vector<float> last_values_;
  // Scratch, reused every step and minibatch.
  // Separate batches for the rollout (N columns), the minibatches (M) and
  // single queries, so that none of them is resized back and forth.
  Matrix obs_batch_, rollout_obs_, minibatch_obs_, dvalue_;
  std::vector<float> step_actions_, clipped_actions_, norm_buf_;
  std::vector<int> order_;
  bool actor_frozen_ = false;
  GearCloneStats gear_stats_;
};

}  // namespace parkrl
