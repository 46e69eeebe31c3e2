#include "trainer/rl/sac.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "trainer/rl/policy_math.h"
#include "trainer/rl/side_by_side.h"
#include "trainer/rl/synced_stats.h"

namespace parkrl {

Sac::Sac(const SacConfig& config, int observation_size, int action_size, uint64_t seed)
    : config_(config),
      obs_size_(observation_size),
      act_size_(action_size),
      rng_(seed),
      actor_(mlp_sizes(observation_size, config.hidden_units, config.hidden_layers, 2 * action_size), Activation::kRelu),
      q1_(mlp_sizes(observation_size + action_size, config.hidden_units, config.hidden_layers, 1), Activation::kRelu),
      q2_(q1_.sizes(), Activation::kRelu),
      q1_target_(q1_.sizes(), Activation::kRelu),
      q2_target_(q1_.sizes(), Activation::kRelu),
      obs_rms_(observation_size),
      replay_(config.buffer_size, observation_size, action_size) {
  const int na = actor_.num_params(), nq = q1_.num_params();
  params_.assign(na + 2 * nq, 0.0f);
  grads_.assign(params_.size(), 0.0f);
  target_params_.assign(2 * nq, 0.0f);
  target_grads_.assign(2 * nq, 0.0f);
  bind_networks();
  actor_.init_orthogonal(rng_, std::sqrt(2.0), 0.01);
  q1_.init_orthogonal(rng_, std::sqrt(2.0), 1.0);
  q2_.init_orthogonal(rng_, std::sqrt(2.0), 1.0);
  std::copy(params_.begin() + na, params_.end(), target_params_.begin());
  log_alpha_ = static_cast<float>(std::log(config.init_alpha));
  const AdamConfig adam{0.9, 0.999, 1e-8};
  actor_adam_ = Adam(na, adam);
  critic_adam_ = Adam(2 * nq, adam);
  alpha_adam_ = Adam(1, adam);
}

void Sac::bind_networks() {
  const int na = actor_.num_params(), nq = q1_.num_params();
  actor_.bind(params_.data(), grads_.data());
  q1_.bind(params_.data() + na, grads_.data() + na);
  q2_.bind(params_.data() + na + nq, grads_.data() + na + nq);
  q1_target_.bind(target_params_.data(), target_grads_.data());
  q2_target_.bind(target_params_.data() + nq, target_grads_.data() + nq);
}

void Sac::set_params(const std::vector<float>& values) { copy_params_into(&params_, values, "Sac::set_params"); }
void Sac::set_target_params(const std::vector<float>& values) {
  copy_params_into(&target_params_, values, "Sac::set_target_params");
}

void Sac::broadcast_weights(Communicator& comm, int root) {
  comm.broadcast(params_.data(), params_.size(), root);
  comm.broadcast(target_params_.data(), target_params_.size(), root);
  comm.broadcast(&log_alpha_, 1, root);
}

void Sac::normalize(const float* raw, float* out, int n) const {
  obs_rms_.normalize_if(config_.normalize_observations, raw, out, n, config_.observation_clip);
}

const Sac::Matrix& Sac::actor_output(const float* raw_obs, int n) {
  norm_buf_.resize(static_cast<size_t>(n) * obs_size_);
  normalize(raw_obs, norm_buf_.data(), n);
  obs_mb_ = Eigen::Map<const Matrix>(norm_buf_.data(), obs_size_, n);
  return actor_.forward(obs_mb_);
}

void Sac::act_deterministic(const float* raw_obs, int n, float* actions) {
  const Matrix& out = actor_output(raw_obs, n);
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < act_size_; ++k) actions[i * act_size_ + k] = std::tanh(out(k, i));
}

void Sac::act_sampled(const float* raw_obs, int n, Rng& rng, float* actions) {
  const Matrix& out = actor_output(raw_obs, n);
  const float ls_min = static_cast<float>(config_.log_std_min), ls_max = static_cast<float>(config_.log_std_max);
  for (int i = 0; i < n; ++i) {
    for (int k = 0; k < act_size_; ++k) {
      const float sd = std::exp(squash_log_std(out(act_size_ + k, i), ls_min, ls_max));
      actions[i * act_size_ + k] = std::tanh(out(k, i) + sd * static_cast<float>(rng.normal()));
    }
  }
}

SacUpdateStats Sac::iterate(BatchEnv& env, int64_t env_steps, EpisodeStats* episodes) {
  const int n = env.num_envs();
  step_obs_.assign(env.observations(), env.observations() + static_cast<size_t>(n) * obs_size_);
  step_actions_.resize(static_cast<size_t>(n) * act_size_);
  if (config_.normalize_observations) update_synced(obs_rms_, step_obs_.data(), n, *comm_);
  // 1. Act: uniform random during the warm-up, else a sample of the policy.
  if (env_steps < config_.learning_starts) {
    for (float& a : step_actions_) a = static_cast<float>(rng_.uniform(-1.0, 1.0));
  } else {
    norm_buf_.resize(step_obs_.size());
    normalize(step_obs_.data(), norm_buf_.data(), n);
    obs_mb_ = Eigen::Map<const Matrix>(norm_buf_.data(), obs_size_, n);
    const Matrix& out = actor_.forward(obs_mb_);
    Mat<float> eps(act_size_, n);
    for (int i = 0; i < n; ++i)
      for (int k = 0; k < act_size_; ++k) eps(k, i) = static_cast<float>(rng_.normal());
    SquashedSample<float> s;
    squashed_gaussian<float>(out.topRows(act_size_), out.bottomRows(act_size_), eps,
                             static_cast<float>(config_.log_std_min), static_cast<float>(config_.log_std_max), &s);
    std::copy(s.action.data(), s.action.data() + step_actions_.size(), step_actions_.data());
  }
  // 2. Step and store; a truncated episode's next observation is its true final one.
  env.step(step_actions_.data());
  for (int i = 0; i < n; ++i) {
    const bool terminated = env.terminated()[i], truncated = env.truncated()[i];
    const float* next = (terminated || truncated) ? env.final_observation(i)
                                                  : env.observations() + static_cast<size_t>(i) * obs_size_;
    replay_.add(step_obs_.data() + static_cast<size_t>(i) * obs_size_, step_actions_.data() + i * act_size_,
                static_cast<float>(env.rewards()[i] * config_.reward_scale), next, terminated);
    if ((terminated || truncated) && episodes != nullptr) episodes->add(env.episode_end(i));
  }
  // 3. The gradient steps now due.
  SacUpdateStats stats;
  if (env_steps + n >= config_.learning_starts && replay_.size() >= config_.batch_size) {
    pending_updates_ += n / config_.steps_per_update;
    while (pending_updates_ >= 1.0) {
      update(&stats);
      pending_updates_ -= 1.0;
    }
  }
  if (stats.updates > 0) {
    stats.q_loss /= stats.updates;
    stats.actor_loss /= stats.updates;
    stats.entropy /= stats.updates;
    stats.q_mean /= stats.updates;
  }
  stats.alpha = std::exp(log_alpha_);
  return stats;
}

void Sac::update(SacUpdateStats* stats) {
  sample_minibatch();
  const float alpha = std::exp(log_alpha_);
  critic_step(alpha, stats);
  actor_step(alpha, stats);
  if (config_.autotune_alpha) temperature_step();
  polyak_step();
  ++stats->updates;
}

void Sac::sample_minibatch() {
  const int b = config_.batch_size, o = obs_size_, a = act_size_;
  obs_mb_.resize(o, b);
  next_mb_.resize(o, b);
  q_in_.resize(o + a, b);
  q_next_in_.resize(o + a, b);
  rewards_mb_.resize(b);
  terminated_mb_.resize(b);
  for (int j = 0; j < b; ++j) {
    const int i = static_cast<int>(rng_.uniform_index(replay_.size()));
    normalize(replay_.obs(i), obs_mb_.col(j).data(), 1);  // with the current statistics
    normalize(replay_.next_obs(i), next_mb_.col(j).data(), 1);
    q_in_.col(j).head(o) = obs_mb_.col(j);
    q_in_.col(j).tail(a) = Eigen::Map<const Eigen::VectorXf>(replay_.action(i), a);
    rewards_mb_(j) = replay_.reward(i);
    terminated_mb_(j) = replay_.terminated(i);
  }
}

void Sac::draw_noise() {
  eps_.resize(act_size_, config_.batch_size);
  for (int j = 0; j < eps_.cols(); ++j)
    for (int k = 0; k < act_size_; ++k) eps_(k, j) = static_cast<float>(rng_.normal());
}

void Sac::critic_step(float alpha, SacUpdateStats* stats) {
  const int b = config_.batch_size, o = obs_size_, a = act_size_;
  const float ls_min = static_cast<float>(config_.log_std_min), ls_max = static_cast<float>(config_.log_std_max);
  // Targets: y = r + gamma (1 - terminated) (min Q'(s', a') - alpha log pi(a'|s')).
  draw_noise();
  {
    const Matrix& out = actor_.forward(next_mb_);
    squashed_gaussian<float>(out.topRows(a), out.bottomRows(a), eps_, ls_min, ls_max, &next_);
  }
  q_next_in_.topRows(o) = next_mb_;
  q_next_in_.bottomRows(a) = next_.action;
  side_by_side(threads_, [&] { target_q1_ = q1_target_.forward(q_next_in_).row(0).transpose(); },
               [&] { target_q2_ = q2_target_.forward(q_next_in_).row(0).transpose(); });
  const float gamma = static_cast<float>(config_.gamma);
  y_ = rewards_mb_.array() + gamma * (1.0f - terminated_mb_.array()) *
                                 (target_q1_.array().min(target_q2_.array()) - alpha * next_.log_prob.array());
  // 0.5 mean((Q - y)^2) for each Q; the two critics' gradient spans are disjoint.
  std::fill(grads_.begin(), grads_.end(), 0.0f);
  side_by_side(threads_,
      [&] {
        q1_mb_ = q1_.forward(q_in_).row(0).transpose();
        d1_ = ((q1_mb_ - y_) / static_cast<float>(b)).transpose();
        q1_.backward(d1_);
      },
      [&] {
        q2_mb_ = q2_.forward(q_in_).row(0).transpose();
        d2_ = ((q2_mb_ - y_) / static_cast<float>(b)).transpose();
        q2_.backward(d2_);
      });
  comm_->mean(grads_.data() + critic_offset(), grads_.size() - critic_offset());  // data-parallel mean
  critic_adam_.step(params_.data() + critic_offset(), grads_.data() + critic_offset(), config_.learning_rate);
  stats->q_loss += 0.5 * ((q1_mb_ - y_).squaredNorm() + (q2_mb_ - y_).squaredNorm()) / b;
  stats->q_mean += q1_mb_.mean();
}

void Sac::actor_step(float alpha, SacUpdateStats* stats) {
  const int b = config_.batch_size, a = act_size_;
  const float ls_min = static_cast<float>(config_.log_std_min), ls_max = static_cast<float>(config_.log_std_max);
  // mean(alpha log pi(a|s) - min Q(s, a)), the action reparameterised.
  draw_noise();
  const Matrix& actor_out = actor_.forward(obs_mb_);  // kept by the actor until its backward
  squashed_gaussian<float>(actor_out.topRows(a), actor_out.bottomRows(a), eps_, ls_min, ls_max, &cur_);
  q_in_.bottomRows(a) = cur_.action;
  std::fill(grads_.begin(), grads_.begin() + critic_offset(), 0.0f);  // the critics' span is not used here
  side_by_side(threads_, [&] { c1_ = q1_.forward(q_in_).row(0).transpose(); },
               [&] { c2_ = q2_.forward(q_in_).row(0).transpose(); });
  // dL/dQ_k is -1/B for the smaller Q of each sample, 0 for the other.
  d1_.resize(1, b);
  d2_.resize(1, b);
  for (int j = 0; j < b; ++j) {
    const bool first = c1_(j) <= c2_(j);
    d1_(0, j) = first ? -1.0f / b : 0.0f;
    d2_(0, j) = first ? 0.0f : -1.0f / b;
  }
  // Each critic's activations are still those of its c; only the gradient
  // with respect to the action is needed, not the critics' own.
  side_by_side(threads_, [&] { q1_.input_gradient(d1_, &dq1_in_); }, [&] { q2_.input_gradient(d2_, &dq2_in_); });
  d_action_ = dq1_in_.bottomRows(a) + dq2_in_.bottomRows(a);
  d_log_prob_.setConstant(b, alpha / b);
  squashed_gaussian_backward<float>(actor_out.bottomRows(a), eps_, ls_min, ls_max, cur_, d_action_, d_log_prob_,
                                    &d_mean_, &d_raw_);
  d_out_.resize(2 * a, b);
  d_out_.topRows(a) = d_mean_;
  d_out_.bottomRows(a) = d_raw_;
  actor_.backward(d_out_);
  comm_->mean(grads_.data(), static_cast<size_t>(critic_offset()));
  actor_adam_.step(params_.data(), grads_.data(), config_.learning_rate);
  stats->actor_loss += (alpha * cur_.log_prob.array() - c1_.array().min(c2_.array())).mean();
  stats->entropy += -cur_.log_prob.mean();
}

void Sac::temperature_step() {
  // Minimise -log_alpha (log pi + target entropy) over the actor step's samples, target -|A|.
  const float target_entropy = -static_cast<float>(act_size_);
  float g = -(cur_.log_prob.array() + target_entropy).mean();
  comm_->mean(&g, 1);
  alpha_adam_.step(&log_alpha_, &g, config_.learning_rate);
}

void Sac::polyak_step() {
  const float tau = static_cast<float>(config_.tau);
  const float* online = params_.data() + critic_offset();
  for (size_t i = 0; i < target_params_.size(); ++i) target_params_[i] += tau * (online[i] - target_params_[i]);
}

}  // namespace parkrl
