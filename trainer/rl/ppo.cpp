#include "trainer/rl/ppo.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

#include "trainer/rl/gae.h"
#include "trainer/rl/policy_math.h"
#include "trainer/rl/side_by_side.h"
#include "trainer/rl/synced_stats.h"

namespace parkrl {

namespace {

int actor_outputs(const PpoConfig& config, int action_size) {
  if (config.actor_head == ActorHead::kGaussian) return action_size;
  if (action_size != 2) {
    throw std::invalid_argument("Ppo: the gear head drives [steer, speed] (2 actions), not " + std::to_string(action_size));
  }
  return kGearHeadOutputs;
}

}  // namespace

const char* to_string(ActorHead v) { return v == ActorHead::kGaussian ? "gaussian" : "gear"; }
const char* to_string(PpoInit v) { return v == PpoInit::kCleanRl ? "cleanrl" : "mlagents"; }
const char* to_string(NormalizerUpdate v) { return v == NormalizerUpdate::kStep ? "step" : "rollout"; }
const char* to_string(AdvantageNormalization v) { return v == AdvantageNormalization::kMinibatch ? "minibatch" : "buffer"; }
const char* to_string(EntropyOverActions v) { return v == EntropyOverActions::kSum ? "sum" : "mean"; }

Ppo::Ppo(const PpoConfig& config, int observation_size, int action_size, uint64_t seed)
    : config_(config),
      obs_size_(observation_size),
      act_size_(action_size),
      rng_(seed),
      actor_(mlp_sizes(observation_size, config.hidden_units, config.hidden_layers, actor_outputs(config, action_size)),
             config.activation),
      critic_(mlp_sizes(observation_size, config.hidden_units, config.hidden_layers, 1), config.activation),
      obs_rms_(observation_size),
      ret_rms_(1) {
  const int n = actor_.num_params() + action_size + critic_.num_params();
  params_.assign(n, 0.0f);
  grads_.assign(n, 0.0f);
  actor_.bind(params_.data(), grads_.data());
  critic_.bind(params_.data() + critic_offset(), grads_.data() + critic_offset());
  if (config.init == PpoInit::kMlAgents) {
    actor_.init(rng_, WeightInit::kKaimingNormal, 1.0, WeightInit::kKaimingNormal, 0.2);
    critic_.init(rng_, WeightInit::kKaimingNormal, 1.0, WeightInit::kXavierUniform, 1.0);
  } else {
    actor_.init_orthogonal(rng_, std::sqrt(2.0), 0.01);
    critic_.init_orthogonal(rng_, std::sqrt(2.0), 1.0);
  }
  set_log_std(config.init_log_std);
  reset_adam();
}

void Ppo::set_params(const std::vector<float>& values) { copy_params_into(&params_, values, "Ppo::set_params"); }

void Ppo::broadcast_params(Communicator& comm, int root) { comm.broadcast(params_.data(), params_.size(), root); }

void Ppo::set_log_std(double log_std) {
  std::fill(params_.begin() + log_std_offset(), params_.begin() + critic_offset(), static_cast<float>(log_std));
}

void Ppo::reset_adam() { adam_ = Adam(static_cast<int>(params_.size()), AdamConfig{0.9, 0.999, config_.adam_eps}); }

float Ppo::env_action(float a) const {
  const float c = static_cast<float>(config_.action_clip);
  return std::clamp(a, -c, c) / c;
}

void Ppo::shuffle_order(int n, std::vector<int>* order) {
  order->resize(n);
  std::iota(order->begin(), order->end(), 0);
  for (int i = n - 1; i > 0; --i) std::swap((*order)[i], (*order)[rng_.uniform_index(i + 1)]);
}

void Ppo::normalize(const float* raw, float* out, int n) {
  obs_rms_.normalize_if(config_.normalize_observations, raw, out, n, config_.observation_clip);
}

const Ppo::Matrix& Ppo::actor_mean(const float* raw_obs, int n) {
  norm_buf_.resize(static_cast<size_t>(n) * obs_size_);
  normalize(raw_obs, norm_buf_.data(), n);
  obs_batch_ = Eigen::Map<const Matrix>(norm_buf_.data(), obs_size_, n);
  return actor_.forward(obs_batch_);
}

void Ppo::gear_env_action(const Matrix& out, int i, Rng* rng, float* action) const {
  const float* o = &out(0, i);
  const float band = static_cast<float>(config_.gear_stand_below);
  if (rng == nullptr) {
    gear_action(o, likeliest_gear(o), band, static_cast<const float*>(nullptr), action);
    return;
  }
  float p[3];
  gear_probabilities(o, p);
  const double u = rng->uniform01();
  const GearClass g = u < p[0] ? GearClass::kForward : u < p[0] + p[1] ? GearClass::kStand : GearClass::kReverse;
  float noise[2];
  for (int k = 0; k < 2; ++k) noise[k] = std::exp(params_[log_std_offset() + k]) * static_cast<float>(rng->normal());
  gear_action(o, g, band, noise, action);
}

void Ppo::act_deterministic(const float* raw_obs, int n, float* actions) {
  const Matrix& mean = actor_mean(raw_obs, n);
  if (gear_head()) {
    for (int i = 0; i < n; ++i) gear_env_action(mean, i, nullptr, actions + i * act_size_);
    return;
  }
  for (int i = 0; i < n * act_size_; ++i) actions[i] = env_action(mean.data()[i]);
}

void Ppo::act_sampled(const float* raw_obs, int n, Rng& rng, float* actions) {
  const Matrix& mean = actor_mean(raw_obs, n);
  if (gear_head()) {
    for (int i = 0; i < n; ++i) gear_env_action(mean, i, &rng, actions + i * act_size_);
    return;
  }
  for (int i = 0; i < n; ++i) {
    for (int k = 0; k < act_size_; ++k) {
      const float sd = std::exp(params_[log_std_offset() + k]);
      actions[i * act_size_ + k] = env_action(mean(k, i) + sd * static_cast<float>(rng.normal()));
    }
  }
}

void Ppo::values(const float* raw_obs, int n, float* out) {
  norm_buf_.resize(static_cast<size_t>(n) * obs_size_);
  normalize(raw_obs, norm_buf_.data(), n);
  obs_batch_ = Eigen::Map<const Matrix>(norm_buf_.data(), obs_size_, n);
  const Matrix& v = critic_.forward(obs_batch_);
  std::copy(v.data(), v.data() + n, out);
}

void Ppo::resize_rollout(int n) {
  rows_ = config_.rollout_steps * n;
  obs_.resize(static_cast<size_t>(rows_) * obs_size_);
  actions_.resize(static_cast<size_t>(rows_) * act_size_);
  log_probs_.resize(rows_);
  values_.resize(rows_);
  rewards_.resize(rows_);
  dones_.resize(rows_);
  advantages_.resize(rows_);
  returns_.resize(rows_);
  last_values_.resize(n);
  step_actions_.resize(static_cast<size_t>(n) * act_size_);
  clipped_actions_.resize(step_actions_.size());
  running_returns_.resize(n, 0.0);
  if (config_.normalize_observations && config_.normalizer_update != NormalizerUpdate::kStep) raw_obs_.resize(obs_.size());
}

void Ppo::act_in_rollout(int t, int n, const Matrix& mean, const Matrix& value) {
  const Eigen::Map<const Eigen::VectorXf> log_std(params_.data() + log_std_offset(), act_size_);
  const Eigen::VectorXf std_dev = log_std.array().exp();
  float* act_t = actions_.data() + static_cast<size_t>(t) * n * act_size_;
  for (int i = 0; i < n; ++i) {
    values_[t * n + i] = value(0, i);
    if (gear_head()) {
      // No log-probability: the update trains the critic only (ActorHead).
      gear_env_action(mean, i, &rng_, clipped_actions_.data() + i * act_size_);
      std::copy_n(clipped_actions_.data() + i * act_size_, act_size_, act_t + i * act_size_);
      log_probs_[t * n + i] = 0.0f;
      continue;
    }
    for (int k = 0; k < act_size_; ++k) {
      const float a = mean(k, i) + std_dev(k) * static_cast<float>(rng_.normal());
      act_t[i * act_size_ + k] = a;  // stored raw
      clipped_actions_[i * act_size_ + k] = env_action(a);
    }
    log_probs_[t * n + i] = gaussian_log_prob(act_t + i * act_size_, &mean(0, i), log_std.data(), act_size_);
  }
}

void Ppo::record_step(int t, const BatchEnv& env, EpisodeStats* episodes) {
  const int n = env.num_envs();
  const float* r = env.rewards();
  // Over several ranks, the return statistics take this step's returns of
  // every rank before any reward is scaled (one process: one at a time).
  const bool synced_scaling = config_.scale_rewards && comm_->size() > 1;
  if (synced_scaling) {
    for (int i = 0; i < n; ++i) running_returns_[i] = running_returns_[i] * config_.gamma + r[i];
    update_synced(ret_rms_, running_returns_.data(), n, *comm_);
  }
  std::vector<float> final_value(1);
  for (int i = 0; i < n; ++i) {
    const bool terminated = env.terminated()[i], truncated = env.truncated()[i];
    double reward = r[i];
    if (config_.scale_rewards) {
      if (!synced_scaling) {
        running_returns_[i] = running_returns_[i] * config_.gamma + reward;
        ret_rms_.update_one(running_returns_[i]);
      }
      reward = std::clamp(reward / std::sqrt(ret_rms_.var()[0] + 1e-8), -config_.reward_clip, config_.reward_clip);
    }
    if (truncated && !terminated) {
      // The episode did not end, it was cut: bootstrap V(final observation).
      values(env.final_observation(i), 1, final_value.data());
      reward += config_.gamma * final_value[0];
    }
    rewards_[t * n + i] = static_cast<float>(reward);
    dones_[t * n + i] = (terminated || truncated) ? 1.0f : 0.0f;
    if (terminated || truncated) {
      running_returns_[i] = 0.0;
      if (episodes != nullptr) episodes->add(env.episode_end(i));
    }
  }
}

void Ppo::renormalize_rollout() {
  // ML-Agents: the normaliser learns from the trajectory, then the values
  // for GAE and value clipping are estimated again with it. (Truncated
  // episodes keep the bootstrap of the statistics they were cut with.)
  update_synced(obs_rms_, raw_obs_.data(), rows_, *comm_);
  normalize(raw_obs_.data(), obs_.data(), rows_);
  rollout_obs_ = Eigen::Map<const Matrix>(obs_.data(), obs_size_, rows_);
  const Matrix& v = critic_.forward(rollout_obs_);
  std::copy(v.data(), v.data() + rows_, values_.data());
}

PpoUpdateStats Ppo::iterate(BatchEnv& env, double progress, EpisodeStats* episodes) {
  const int n = env.num_envs();
  const int t_max = config_.rollout_steps;
  resize_rollout(n);
  const bool learn_per_step = config_.normalize_observations && config_.normalizer_update == NormalizerUpdate::kStep;
  const bool learn_per_rollout = config_.normalize_observations && !learn_per_step;

  // 1. Roll out: observe, act, step; rewards scaled, truncations bootstrapped.
  for (int t = 0; t < t_max; ++t) {
    const float* raw = env.observations();
    if (learn_per_step) update_synced(obs_rms_, raw, n, *comm_);
    if (learn_per_rollout) {
      std::copy(raw, raw + static_cast<size_t>(n) * obs_size_, raw_obs_.data() + static_cast<size_t>(t) * n * obs_size_);
    }
    float* obs_t = obs_.data() + static_cast<size_t>(t) * n * obs_size_;
    normalize(raw, obs_t, n);
    rollout_obs_ = Eigen::Map<const Matrix>(obs_t, obs_size_, n);
    const Matrix& mean = actor_.forward(rollout_obs_);
    const Matrix& value = critic_.forward(rollout_obs_);
    act_in_rollout(t, n, mean, value);
    env.step(clipped_actions_.data());
    record_step(t, env, episodes);
  }
  if (learn_per_rollout) renormalize_rollout();
  values(env.observations(), n, last_values_.data());

  // 2. GAE(lambda).
  compute_gae(rewards_, values_, dones_, last_values_, t_max, n, config_.gamma, config_.gae_lambda, &advantages_,
              &returns_);
  if (config_.advantage_normalization == AdvantageNormalization::kBuffer) normalize_advantages();
  // 3. Update.
  return update(progress);
}

namespace {

// 1 - Var(returns - values) / Var(returns) over the buffer: how much of the
// returns the values the rollout used explain (0 when the returns are constant).
double explained_variance(const float* returns, const float* values, int rows) {
  double mr = 0.0, mres = 0.0;
  for (int i = 0; i < rows; ++i) {
    mr += returns[i];
    mres += returns[i] - values[i];
  }
  mr /= rows;
  mres /= rows;
  double var_r = 0.0, var_res = 0.0;
  for (int i = 0; i < rows; ++i) {
    var_r += (returns[i] - mr) * (returns[i] - mr);
    const double res = returns[i] - values[i] - mres;
    var_res += res * res;
  }
  return var_r > 0.0 ? 1.0 - var_res / var_r : 0.0;
}

}  // namespace

void Ppo::normalize_advantages() {
  // ML-Agents: (A - mean) / (std + 1e-10) over the update buffer, population std.
  double moments[3] = {0.0, 0.0, static_cast<double>(rows_)};
  for (int i = 0; i < rows_; ++i) {
    moments[0] += advantages_[i];
    moments[1] += static_cast<double>(advantages_[i]) * advantages_[i];
  }
  comm_->sum(moments, 3);
  const double mean = moments[0] / moments[2];
  const double std_dev = std::sqrt(std::max(0.0, moments[1] / moments[2] - mean * mean));
  for (int i = 0; i < rows_; ++i) advantages_[i] = static_cast<float>((advantages_[i] - mean) / (std_dev + 1e-10));
}

PpoUpdateStats Ppo::update(double progress) {
  const int m = std::min(config_.minibatch_size, rows_);
  const int minibatches = std::max(1, rows_ / m);
  const float clip = static_cast<float>(config_.clip.at(progress));
  // The mean over action dimensions is the sum's coefficient divided by their number.
  const float ent = static_cast<float>(config_.entropy_coef.at(progress) /
                                       (config_.entropy_over_actions == EntropyOverActions::kMean ? act_size_ : 1));
  const double lr = config_.learning_rate.at(progress);
  PpoUpdateStats stats;
  stats.learning_rate = lr;
  Mat<float> mean_mb, act_mb, dmean;
  Vec<float> old_lp(m), adv(m), ret(m), old_v(m), v(m), dv, dlog_std;
  minibatch_obs_.resize(obs_size_, m);
  act_mb.resize(act_size_, m);
  int updates = 0;
  for (int epoch = 0; epoch < config_.epochs; ++epoch) {
    shuffle_order(rows_, &order_);
    for (int b = 0; b < minibatches; ++b) {
      for (int j = 0; j < m; ++j) {
        const int row = order_[b * m + j];
        minibatch_obs_.col(j) = Eigen::Map<const Eigen::VectorXf>(obs_.data() + static_cast<size_t>(row) * obs_size_, obs_size_);
        act_mb.col(j) = Eigen::Map<const Eigen::VectorXf>(actions_.data() + static_cast<size_t>(row) * act_size_, act_size_);
        old_lp(j) = log_probs_[row];
        adv(j) = advantages_[row];
        ret(j) = returns_[row];
        old_v(j) = values_[row];
      }
      if (config_.advantage_normalization == AdvantageNormalization::kMinibatch) {
        const float adv_mean = adv.mean();
        const float adv_std = std::sqrt((adv.array() - adv_mean).square().sum() / std::max(1, m - 1));
        adv = (adv.array() - adv_mean) / (adv_std + 1e-8f);
      }

      std::fill(grads_.begin(), grads_.end(), 0.0f);
      const Eigen::Map<Eigen::VectorXf> log_std(params_.data() + log_std_offset(), act_size_);
      PpoPolicyStats ps;
      float pl = 0.0f, vl = 0.0f;
      // The actor's and the critic's gradients fill their own parts of grads_.
      side_by_side(
          threads_,
          [&] {
            if (gear_head()) return;
            mean_mb = actor_.forward(minibatch_obs_);
            pl = ppo_policy_loss<float>(mean_mb, log_std, act_mb, old_lp, adv, clip, ent, &dmean, &dlog_std, &ps);
            if (actor_frozen_) return;
            actor_.backward(dmean);
            Eigen::Map<Eigen::VectorXf>(grads_.data() + log_std_offset(), act_size_) += dlog_std;
          },
          [&] {
            v = critic_.forward(minibatch_obs_).row(0).transpose();
            vl = ppo_value_loss<float>(v, ret, old_v, clip, config_.clip_value, &dv);
            dvalue_ = (static_cast<float>(config_.value_coef) * dv).transpose();
            critic_.backward(dvalue_);
          });
      comm_->mean(grads_.data(), grads_.size());  // data-parallel: every rank steps with the mean gradient
      stats.grad_norm += clip_grad_norm(grads_.data(), grads_.size(), config_.max_grad_norm);
      // The actor and its log-std come before the critic (critic_offset).
      adam_.step(params_.data(), grads_.data(), lr, actor_frozen_ ? static_cast<size_t>(critic_offset()) : 0);

      stats.policy_loss += pl;
      stats.value_loss += vl;
      stats.approx_kl += ps.approx_kl;
      stats.clip_fraction += ps.clip_fraction;
      ++updates;
    }
  }
  stats.policy_loss /= updates;
  stats.value_loss /= updates;
  stats.approx_kl /= updates;
  stats.clip_fraction /= updates;
  stats.grad_norm /= updates;
  stats.entropy = gaussian_entropy<float>(Eigen::Map<const Eigen::VectorXf>(params_.data() + log_std_offset(), act_size_));
  stats.explained_variance = explained_variance(returns_.data(), values_.data(), rows_);
  return stats;
}

double Ppo::behaviour_clone(const float* raw_obs, const float* expert_actions, int n, int epochs,
                            double learning_rate) {
  if (n <= 0 || epochs <= 0) return 0.0;
  if (config_.normalize_observations) update_synced(obs_rms_, raw_obs, n, *comm_);
  std::vector<float> norm(static_cast<size_t>(n) * obs_size_);
  normalize(raw_obs, norm.data(), n);
  const int m = std::min(config_.minibatch_size, n);
  const int minibatches = std::max(1, n / m);
  std::vector<int> order;
  Matrix obs_mb(obs_size_, m), act_mb(act_size_, m), dout;
  const float target_scale = static_cast<float>(config_.action_clip);  // the mean that env_action maps to the expert's
  const float band = static_cast<float>(config_.gear_stand_below);
  double loss = 0.0;
  for (int epoch = 0; epoch < epochs; ++epoch) {
    shuffle_order(n, &order);
    loss = 0.0;
    GearCloneStats gear;
    for (int b = 0; b < minibatches; ++b) {
      for (int j = 0; j < m; ++j) {
        const int row = order[b * m + j];
        obs_mb.col(j) = Eigen::Map<const Eigen::VectorXf>(norm.data() + static_cast<size_t>(row) * obs_size_, obs_size_);
        act_mb.col(j) = Eigen::Map<const Eigen::VectorXf>(expert_actions + static_cast<size_t>(row) * act_size_, act_size_);
      }
      std::fill(grads_.begin(), grads_.end(), 0.0f);
      const Matrix& out = actor_.forward(obs_mb);
      if (gear_head()) {
        GearCloneStats s;
        gear_clone_loss<float>(out, act_mb, band, &dout, &s);
        loss += s.action_mse;
        gear.cross_entropy += s.cross_entropy;
        gear.accuracy += s.accuracy;
      } else {
        dout = out - target_scale * act_mb;
        loss += dout.squaredNorm() / (static_cast<double>(m) * act_size_ * target_scale * target_scale);
        dout *= 2.0f / (static_cast<float>(m) * act_size_);
      }
      actor_.backward(dout);
      comm_->mean(grads_.data(), grads_.size());
      clip_grad_norm(grads_.data(), grads_.size(), config_.max_grad_norm);
      adam_.step(params_.data(), grads_.data(), learning_rate);
    }
    loss /= minibatches;
    if (gear_head()) gear_stats_ = {gear.cross_entropy / minibatches, gear.accuracy / minibatches, loss};
  }
  reset_adam();
  return loss;
}

}  // namespace parkrl
