#include "trainer/agent.h"

#include <nlohmann/json.hpp>

#include <cmath>

#include "core/error.h"
#include "core/json_text.h"
#include "core/threads.h"
#include "trainer/io/checkpoint.h"
#include "trainer/io/crc32c.h"

namespace parkrl {

namespace {

using Json = nlohmann::json;

// An MLP's layers as named row-major tensors (Python users read
// weight[out, in] as PyTorch does).
void put_mlp(TensorMap* t, const std::string& prefix, const Mlp<float>& net) {
  for (int l = 0; l < net.layers(); ++l) {
    const Eigen::MatrixXf w = net.weight(l);
    const Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> rm = w;
    (*t)[prefix + "." + std::to_string(l) + ".weight"] = Tensor::f32({w.rows(), w.cols()}, rm.data());
    const Eigen::VectorXf b = net.bias(l);
    (*t)[prefix + "." + std::to_string(l) + ".bias"] = Tensor::f32({b.size()}, b.data());
  }
}

const Tensor& need(const TensorMap& t, const std::string& name, std::vector<int64_t> shape, const std::string& file) {
  const auto it = t.find(name);
  if (it == t.end()) throw_input_error(file, 0, "tensor '" + name + "' is missing");
  if (it->second.shape != shape) {
    std::string want, got;
    for (int64_t d : shape) want += (want.empty() ? "" : "x") + std::to_string(d);
    for (int64_t d : it->second.shape) got += (got.empty() ? "" : "x") + std::to_string(d);
    throw_input_error(file, 0, "tensor '" + name + "' has shape " + got + ", the configuration needs " + want +
                                   " (another observation size or network?)");
  }
  if (it->second.dtype != "F32" && it->second.dtype != "F64") throw_input_error(file, 0, "tensor '" + name + "': bad dtype");
  return it->second;
}

// The layers of `net` from the tensors into `params`, the net's span of a
// copy of the learner's parameters.
void get_mlp(const TensorMap& t, const std::string& prefix, const Mlp<float>& net, float* params, const std::string& file) {
  for (int l = 0; l < net.layers(); ++l) {
    const int rows = net.sizes()[l + 1], cols = net.sizes()[l];
    const std::vector<float> w = need(t, prefix + "." + std::to_string(l) + ".weight", {rows, cols}, file).as_f32();
    const std::vector<float> b = need(t, prefix + "." + std::to_string(l) + ".bias", {rows}, file).as_f32();
    net.store_layer(params, l, w.data(), b.data());
  }
}

void put_vec(TensorMap* t, const std::string& name, const std::vector<float>& v) {
  (*t)[name] = Tensor::f32({static_cast<int64_t>(v.size())}, v.data());
}
void put_vec(TensorMap* t, const std::string& name, const AlignedFloats& v) {
  (*t)[name] = Tensor::f32({static_cast<int64_t>(v.size())}, v.data());
}
void put_vec(TensorMap* t, const std::string& name, const std::vector<double>& v) {
  (*t)[name] = Tensor::f64({static_cast<int64_t>(v.size())}, v.data());
}
std::vector<float> get_f32(const TensorMap& t, const std::string& name, size_t n, const std::string& file) {
  return need(t, name, {static_cast<int64_t>(n)}, file).as_f32();
}
std::vector<double> get_f64(const TensorMap& t, const std::string& name, size_t n, const std::string& file) {
  return need(t, name, {static_cast<int64_t>(n)}, file).as_f64();
}

Json rng_json(const Rng& r) {
  const auto s = r.state();
  // As strings: JSON numbers above 2^53 lose bits in other readers.
  return Json::array({std::to_string(s[0]), std::to_string(s[1]), std::to_string(s[2]), std::to_string(s[3])});
}
void rng_from(Rng& r, const Json& j, const std::string& state_file) {
  std::array<uint64_t, 4> s{};
  for (int i = 0; i < 4; ++i) s[i] = u64_from_string(j.at(i), state_file, "agent rng");
  r.set_state(s);
}

void put_stats(TensorMap* t, const std::string& name, const RunningMeanStd& s) {
  put_vec(t, name + ".mean", s.mean());
  put_vec(t, name + ".var", s.var());
}
void get_stats(const TensorMap& t, const std::string& name, RunningMeanStd& s, double count, const std::string& file) {
  s.set(get_f64(t, name + ".mean", s.size(), file), get_f64(t, name + ".var", s.size(), file), count);
}

bool all_finite(const AlignedFloats& v) {
  for (float x : v)
    if (!std::isfinite(x)) return false;
  return true;
}

// ---- PPO -------------------------------------------------------------

class PpoAgent : public Agent {
 public:
  PpoAgent(const TrainConfig& cfg, int obs, int act)
      : ppo_(cfg.ppo, obs, act, cfg.seed), critic_warmup_steps_(cfg.imitation.critic_warmup_steps) {
    ppo_.set_threads(resolve_threads(cfg.threads));
  }

  int64_t iterate(BatchEnv& env, int64_t steps_done, double progress, EpisodeStats* episodes, LogRow* log) override {
    // Decided by the step count alone, so a resumed run freezes the same updates.
    ppo_.set_actor_frozen(steps_done < critic_warmup_steps_);
    const PpoUpdateStats s = ppo_.iterate(env, progress, episodes);
    *log = {{"policy_loss", s.policy_loss}, {"value_loss", s.value_loss},     {"entropy", s.entropy},
            {"approx_kl", s.approx_kl},     {"clip_fraction", s.clip_fraction}, {"explained_variance", s.explained_variance},
            {"grad_norm", s.grad_norm},     {"learning_rate", s.learning_rate}};
    return static_cast<int64_t>(ppo_.config().rollout_steps) * env.num_envs();
  }
  void act_deterministic(const float* obs, int n, float* actions) override { ppo_.act_deterministic(obs, n, actions); }
  void act_sampled(const float* obs, int n, Rng& rng, float* actions) override { ppo_.act_sampled(obs, n, rng, actions); }
  TensorMap tensors() override {
    TensorMap t;
    put_mlp(&t, "actor", ppo_.actor());
    put_mlp(&t, "critic", ppo_.critic());
    std::vector<float> log_std(ppo_.params().begin() + ppo_.log_std_offset(), ppo_.params().begin() + ppo_.critic_offset());
    put_vec(&t, "log_std", log_std);
    put_vec(&t, "adam.m", ppo_.adam().m());
    put_vec(&t, "adam.v", ppo_.adam().v());
    put_stats(&t, "obs_stats", ppo_.obs_stats());
    put_stats(&t, "return_stats", ppo_.return_stats());
    return t;
  }
  std::string state_json() override {
    Json j;
    j["algo"] = "ppo";
    j["adam_t"] = ppo_.adam().t();
    j["obs_count"] = ppo_.obs_stats().count();
    j["return_count"] = ppo_.return_stats().count();
    j["rng"] = rng_json(ppo_.rng());
    return j.dump();
  }
  void restore(const TensorMap& t, const std::string& state, const std::string& file,
               const std::string& state_file) override {
    read_state_fields(state_file, [&] { restore_impl(t, state, file, state_file); });
  }
  void restore_impl(const TensorMap& t, const std::string& state, const std::string& file, const std::string& state_file) {
    const Json j = Json::parse(state);
    std::vector<float> params(ppo_.params().begin(), ppo_.params().end());
    get_mlp(t, "actor", ppo_.actor(), params.data() + ppo_.actor_offset(), file);
    get_mlp(t, "critic", ppo_.critic(), params.data() + ppo_.critic_offset(), file);
    const std::vector<float> log_std = get_f32(t, "log_std", ppo_.action_size(), file);
    std::copy(log_std.begin(), log_std.end(), params.begin() + ppo_.log_std_offset());
    ppo_.set_params(params);
    ppo_.adam().m() = get_f32(t, "adam.m", ppo_.params().size(), file);
    ppo_.adam().v() = get_f32(t, "adam.v", ppo_.params().size(), file);
    ppo_.adam().t() = integer_at<int64_t>(j, "adam_t", state_file);
    get_stats(t, "obs_stats", ppo_.obs_stats(), j.at("obs_count").get<double>(), file);
    get_stats(t, "return_stats", ppo_.return_stats(), j.at("return_count").get<double>(), file);
    rng_from(ppo_.rng(), j.at("rng"), state_file);
  }
  void on_env_reset() override { std::fill(ppo_.running_returns().begin(), ppo_.running_returns().end(), 0.0); }
  bool finite() override { return all_finite(ppo_.params()); }
  void set_communicator(Communicator* comm) override { ppo_.set_communicator(comm); }
  void reseed_local(uint64_t seed) override { ppo_.rng() = Rng(seed); }
  void broadcast_weights(Communicator& comm) override { ppo_.broadcast_params(comm, 0); }
  uint32_t weights_checksum() override { return crc32c(ppo_.params().data(), ppo_.params().size() * sizeof(float)); }
  Ppo* ppo() override { return &ppo_; }

 private:
  Ppo ppo_;
  int64_t critic_warmup_steps_;
};

// ---- SAC -------------------------------------------------------------

class SacAgent : public Agent {
 public:
  SacAgent(const TrainConfig& cfg, int obs, int act) : sac_(cfg.sac, obs, act, cfg.seed) {
    sac_.set_threads(resolve_threads(cfg.threads));
  }

  int64_t iterate(BatchEnv& env, int64_t steps_done, double, EpisodeStats* episodes, LogRow* log) override {
    const SacUpdateStats s = sac_.iterate(env, steps_done, episodes);
    if (s.updates > 0) {
      sum_q_ += s.q_loss;
      sum_actor_ += s.actor_loss;
      sum_entropy_ += s.entropy;
      sum_q_mean_ += s.q_mean;
      ++logged_;
    }
    const double k = std::max(1, logged_);
    *log = {{"q_loss", sum_q_ / k}, {"actor_loss", sum_actor_ / k}, {"entropy", sum_entropy_ / k},
            {"q_mean", sum_q_mean_ / k}, {"alpha", s.alpha}};
    return env.num_envs();
  }
  void act_deterministic(const float* obs, int n, float* actions) override { sac_.act_deterministic(obs, n, actions); }
  void act_sampled(const float* obs, int n, Rng& rng, float* actions) override { sac_.act_sampled(obs, n, rng, actions); }
  TensorMap tensors() override {
    TensorMap t;
    put_mlp(&t, "actor", sac_.actor());
    put_vec(&t, "params", sac_.params());
    put_vec(&t, "target_params", sac_.target_params());
    put_vec(&t, "actor_adam.m", sac_.actor_adam().m());
    put_vec(&t, "actor_adam.v", sac_.actor_adam().v());
    put_vec(&t, "critic_adam.m", sac_.critic_adam().m());
    put_vec(&t, "critic_adam.v", sac_.critic_adam().v());
    put_vec(&t, "alpha_adam.m", sac_.alpha_adam().m());
    put_vec(&t, "alpha_adam.v", sac_.alpha_adam().v());
    put_stats(&t, "obs_stats", sac_.obs_stats());
    // The replay, so that a resumed run samples the same minibatches.
    const ReplayBuffer& r = sac_.replay();
    const int64_t n = r.size(), o = sac_.observation_size(), a = sac_.action_size();
    t["replay.obs"] = Tensor::f32({n, o}, r.obs_rows().data());
    t["replay.next_obs"] = Tensor::f32({n, o}, r.next_obs_rows().data());
    t["replay.actions"] = Tensor::f32({n, a}, r.action_rows().data());
    t["replay.rewards"] = Tensor::f32({n}, r.reward_rows().data());
    t["replay.terminated"] = Tensor::f32({n}, r.terminated_rows().data());
    return t;
  }
  std::string state_json() override {
    Json j;
    j["algo"] = "sac";
    j["log_alpha"] = sac_.log_alpha();
    j["pending_updates"] = sac_.pending_updates();
    j["actor_adam_t"] = sac_.actor_adam().t();
    j["critic_adam_t"] = sac_.critic_adam().t();
    j["alpha_adam_t"] = sac_.alpha_adam().t();
    j["obs_count"] = sac_.obs_stats().count();
    j["rng"] = rng_json(sac_.rng());
    j["replay_size"] = sac_.replay().size();
    j["replay_next"] = sac_.replay().next();
    return j.dump();
  }
  void restore(const TensorMap& t, const std::string& state, const std::string& file,
               const std::string& state_file) override {
    read_state_fields(state_file, [&] { restore_impl(t, state, file, state_file); });
  }
  void restore_impl(const TensorMap& t, const std::string& state, const std::string& file, const std::string& state_file) {
    const Json j = Json::parse(state);
    sac_.set_params(get_f32(t, "params", sac_.params().size(), file));
    sac_.set_target_params(get_f32(t, "target_params", sac_.target_params().size(), file));
    sac_.actor_adam().m() = get_f32(t, "actor_adam.m", sac_.actor_adam().m().size(), file);
    sac_.actor_adam().v() = get_f32(t, "actor_adam.v", sac_.actor_adam().v().size(), file);
    sac_.critic_adam().m() = get_f32(t, "critic_adam.m", sac_.critic_adam().m().size(), file);
    sac_.critic_adam().v() = get_f32(t, "critic_adam.v", sac_.critic_adam().v().size(), file);
    sac_.alpha_adam().m() = get_f32(t, "alpha_adam.m", 1, file);
    sac_.alpha_adam().v() = get_f32(t, "alpha_adam.v", 1, file);
    sac_.actor_adam().t() = integer_at<int64_t>(j, "actor_adam_t", state_file);
    sac_.critic_adam().t() = integer_at<int64_t>(j, "critic_adam_t", state_file);
    sac_.alpha_adam().t() = integer_at<int64_t>(j, "alpha_adam_t", state_file);
    const double log_alpha = j.at("log_alpha").get<double>();
    if (!(std::abs(log_alpha) <= 100.0)) throw_input_error(state_file, 0, "'log_alpha' must be in [-100, 100]");
    sac_.log_alpha() = static_cast<float>(log_alpha);
    sac_.pending_updates() = j.at("pending_updates").get<double>();
    get_stats(t, "obs_stats", sac_.obs_stats(), j.at("obs_count").get<double>(), file);
    rng_from(sac_.rng(), j.at("rng"), state_file);
    const int n = integer_at<int>(j, "replay_size", state_file);
    const int64_t o = sac_.observation_size(), a = sac_.action_size();
    if (!sac_.replay().restore(n, integer_at<int>(j, "replay_next", state_file), need(t, "replay.obs", {n, o}, file).as_f32(),
                               need(t, "replay.next_obs", {n, o}, file).as_f32(),
                               need(t, "replay.actions", {n, a}, file).as_f32(),
                               need(t, "replay.rewards", {n}, file).as_f32(),
                               need(t, "replay.terminated", {n}, file).as_f32())) {
      throw_input_error(file, 0, "the replay buffer does not fit the configured buffer_size");
    }
  }
  bool finite() override { return all_finite(sac_.params()) && std::isfinite(sac_.log_alpha()); }
  void set_communicator(Communicator* comm) override { sac_.set_communicator(comm); }
  void reseed_local(uint64_t seed) override { sac_.rng() = Rng(seed); }
  void broadcast_weights(Communicator& comm) override { sac_.broadcast_weights(comm, 0); }
  uint32_t weights_checksum() override {
    Crc32c crc;
    crc.update(sac_.params().data(), sac_.params().size() * sizeof(float));
    crc.update(sac_.target_params().data(), sac_.target_params().size() * sizeof(float));
    crc.update(&sac_.log_alpha(), sizeof(float));
    return crc.value();
  }

 private:
  Sac sac_;
  double sum_q_ = 0.0, sum_actor_ = 0.0, sum_entropy_ = 0.0, sum_q_mean_ = 0.0;
  int logged_ = 0;
};

}  // namespace

std::unique_ptr<Agent> make_agent(const TrainConfig& cfg, int observation_size, int action_size) {
  if (cfg.algo == Algo::kPpo) return std::make_unique<PpoAgent>(cfg, observation_size, action_size);
  return std::make_unique<SacAgent>(cfg, observation_size, action_size);
}

}  // namespace parkrl
