// PPO on the probe environments (docs/peers.md): each finishes in well under a
// second and fails for a specific class of bug.
#include "trainer/rl/ppo.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "support/probe_envs.h"

namespace parkrl {
namespace {

PpoConfig probe_config(double gamma = 0.9) {
  PpoConfig c;
  c.rollout_steps = 32;
  c.minibatch_size = 64;
  c.epochs = 4;
  c.gamma = gamma;
  c.gae_lambda = 0.95;
  c.learning_rate = {Schedule::Kind::kConstant, 3e-3, 3e-3};
  c.hidden_units = 16;
  c.normalize_observations = false;  // the probes' observations are already O(1)
  c.scale_rewards = false;           // so that values are in reward units
  return c;
}

Ppo train(Probe probe, int iterations, PpoConfig cfg = probe_config(), int horizon = 10, int threads = 1) {
  ProbeEnv env(probe, 8, 11, horizon);
  Ppo ppo(cfg, 1, 1, 5);
  ppo.set_threads(threads);
  env.reset();
  for (int i = 0; i < iterations; ++i) ppo.iterate(env, static_cast<double>(i) / iterations, nullptr);
  return ppo;
}

float value_at(Ppo& ppo, float obs) {
  float v = 0.0f;
  ppo.values(&obs, 1, &v);
  return v;
}

float action_at(Ppo& ppo, float obs) {
  float a = 0.0f;
  ppo.act_deterministic(&obs, 1, &a);
  return a;
}

TEST(PpoProbeTest, ConstantRewardGivesValueOne) {
  Ppo ppo = train(Probe::kConstant, 30);
  EXPECT_NEAR(value_at(ppo, 0.0f), 1.0f, 0.05f);
}

TEST(PpoProbeTest, ValueTracksTheObservation) {
  Ppo ppo = train(Probe::kObsReward, 40);
  EXPECT_NEAR(value_at(ppo, 1.0f), 1.0f, 0.1f);
  EXPECT_NEAR(value_at(ppo, -1.0f), -1.0f, 0.1f);
}

TEST(PpoProbeTest, TwoStepsDiscountTheFinalReward) {
  Ppo ppo = train(Probe::kTwoStep, 60);
  EXPECT_NEAR(value_at(ppo, 0.0f), 0.9f, 0.08f);  // gamma
  EXPECT_NEAR(value_at(ppo, 1.0f), 1.0f, 0.08f);
}

TEST(PpoProbeTest, PolicyPicksTheBetterAction) {
  Ppo ppo = train(Probe::kActionReward, 40);
  EXPECT_GT(action_at(ppo, 0.0f), 0.3f);
}

TEST(PpoProbeTest, PolicyFollowsTheObservation) {
  Ppo ppo = train(Probe::kObsActionReward, 60);
  EXPECT_GT(action_at(ppo, 1.0f), 0.3f);
  EXPECT_LT(action_at(ppo, -1.0f), -0.3f);
}

TEST(PpoProbeTest, ContinuousIdentityReachesNinetyPercentOfTheOptimum) {
  PpoConfig cfg = probe_config();
  cfg.init_log_std = -0.5;
  Ppo ppo = train(Probe::kIdentity, 150, cfg);
  // Score (R - R_random) / (R_opt - R_random), R_opt = 0, R_random = -2/3.
  double r = 0.0;
  for (int i = 0; i <= 100; ++i) {
    const float x = -1.0f + 0.02f * i;
    const float a = action_at(ppo, x);
    r -= (a - x) * (a - x) / 101.0;
  }
  EXPECT_GE((r + 2.0 / 3.0) / (2.0 / 3.0), 0.9) << "mean reward " << r;
}

TEST(PpoProbeTest, TruncationIsBootstrappedInAnInfiniteHorizon) {
  // Reward 1 forever, cut every 10 steps: V = 1 / (1 - gamma) = 10 only if
  // the cut bootstraps V(final observation); without it V would average
  // the partial sums (about 6).
  Ppo ppo = train(Probe::kTimeout, 150);
  EXPECT_NEAR(value_at(ppo, 0.0f), 10.0f, 1.0f);
}

// Every ML-Agents option at once (docs/rarlap/mlagents_fidelity.md): the
// probes that test the critic and the policy still pass.
PpoConfig mlagents_probe_config() {
  PpoConfig c = probe_config();
  c.init = PpoInit::kMlAgents;
  c.activation = Activation::kSwish;
  c.action_clip = 3.0;
  c.advantage_normalization = AdvantageNormalization::kBuffer;
  c.entropy_over_actions = EntropyOverActions::kMean;
  c.clip = {Schedule::Kind::kLinear, 0.3, 0.1};
  c.value_coef = 1.0;
  c.clip_value = true;
  c.normalize_observations = true;
  c.normalizer_update = NormalizerUpdate::kRollout;
  c.observation_clip = 5.0;
  return c;
}

TEST(PpoProbeTest, MlAgentsModeLearnsValuesAndPolicies) {
  Ppo values = train(Probe::kTwoStep, 60, mlagents_probe_config());
  EXPECT_NEAR(value_at(values, 0.0f), 0.9f, 0.08f);
  EXPECT_NEAR(value_at(values, 1.0f), 1.0f, 0.08f);
  Ppo policy = train(Probe::kObsActionReward, 60, mlagents_probe_config());
  EXPECT_GT(action_at(policy, 1.0f), 0.3f);
  EXPECT_LT(action_at(policy, -1.0f), -0.3f);
}

// With action_clip 3 the environment receives clamp(a, -3, 3) / 3: at the
// initial sigma of 1 and a mean near 0 (head gain 0.2), the sampled actions'
// std is 1/3 (0.333 less the clamp's 0.001; tolerance 0.01 over 20,000).
TEST(PpoTest, ActionClipThreeScalesTheNoiseTheEnvironmentSees) {
  Ppo ppo(mlagents_probe_config(), 1, 1, 7);
  Rng rng(8);
  const float obs = 0.5f;
  double sum = 0.0, sq = 0.0, most = 0.0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    float a = 0.0f;
    ppo.act_sampled(&obs, 1, rng, &a);
    sum += a;
    sq += a * a;
    most = std::max(most, std::abs(static_cast<double>(a)));
  }
  const double mean = sum / n;
  EXPECT_NEAR(std::sqrt(sq / n - mean * mean), 1.0 / 3.0, 0.01);
  EXPECT_LE(most, 1.0);
  float det = 0.0f;
  ppo.act_deterministic(&obs, 1, &det);
  EXPECT_NEAR(det, mean, 0.02) << "the deterministic action is the mean mapped the same way";
}

// The networks view the learner's own storage: parameters set from outside
// act at once, without rebinding, and another size is refused.
TEST(PpoTest, SetParamsActsThroughTheNetworksAtOnce) {
  Ppo trained = train(Probe::kIdentity, 5);
  Ppo fresh = train(Probe::kIdentity, 0);
  fresh.obs_stats() = trained.obs_stats();
  fresh.set_params(std::vector<float>(trained.params().begin(), trained.params().end()));
  float obs = 0.5f, a = 0.0f, b = 0.0f;
  trained.act_deterministic(&obs, 1, &a);
  fresh.act_deterministic(&obs, 1, &b);
  EXPECT_EQ(a, b);
  EXPECT_THROW(fresh.set_params(std::vector<float>(3, 0.0f)), std::invalid_argument);
}

TEST(PpoTest, AFrozenActorLeavesThePolicyAndTrainsTheCritic) {
  ProbeEnv env(Probe::kObsActionReward, 8, 11, 10);
  Ppo ppo(probe_config(), 1, 1, 5);
  const std::vector<float> before(ppo.params().begin(), ppo.params().end());
  ppo.set_actor_frozen(true);
  env.reset();
  for (int i = 0; i < 40; ++i) ppo.iterate(env, 0.0, nullptr);
  const std::vector<float> after(ppo.params().begin(), ppo.params().end());
  // The actor and log-std, bit for bit; the critic moved and learned the
  // values of the random policy (reward +-1 with even odds: about 0).
  for (int i = 0; i < ppo.critic_offset(); ++i) ASSERT_EQ(after[i], before[i]) << "parameter " << i;
  EXPECT_NE(std::vector<float>(after.begin() + ppo.critic_offset(), after.end()),
            std::vector<float>(before.begin() + ppo.critic_offset(), before.end()));
  EXPECT_NEAR(value_at(ppo, 1.0f), 0.0f, 0.25f);
  // Thawed, the same learner follows the observation's sign.
  ppo.set_actor_frozen(false);
  for (int i = 0; i < 60; ++i) ppo.iterate(env, static_cast<double>(i) / 60, nullptr);
  EXPECT_GT(action_at(ppo, 1.0f), 0.0f);
  EXPECT_LT(action_at(ppo, -1.0f), 0.0f);
}

TEST(PpoTest, SameSeedGivesIdenticalWeights) {
  const Ppo a = train(Probe::kIdentity, 5);
  const Ppo b = train(Probe::kIdentity, 5);
  EXPECT_EQ(a.params(), b.params());
}

// The actor's and the critic's passes side by side on two threads compute
// what one thread does.
TEST(PpoTest, TwoUpdateThreadsGiveTheWeightsOfOne) {
  const Ppo one = train(Probe::kIdentity, 8, probe_config(), 10, 1);
  const Ppo two = train(Probe::kIdentity, 8, probe_config(), 10, 2);
  EXPECT_EQ(one.params(), two.params());
  EXPECT_NE(one.params(), train(Probe::kIdentity, 7, probe_config(), 10, 1).params());  // the updates do move them
}

}  // namespace
}  // namespace parkrl

namespace parkrl {
namespace {

// Behaviour cloning fits an expert: a fixed nonlinear map of 4 observations
// to 2 actions in [-1, 1], learned from 4096 samples to a small error on
// fresh samples; the optimiser starts afresh afterwards.
TEST(PpoBehaviourCloning, FitsAScriptedExpert) {
  PpoConfig cfg;
  cfg.hidden_units = 32;
  cfg.minibatch_size = 256;
  Ppo ppo(cfg, 4, 2, 9);
  Rng rng(3);
  auto expert = [](const float* o, float* a) {
    a[0] = std::tanh(1.5f * o[0] - 0.5f * o[2]);
    a[1] = std::tanh(o[1] * o[3] + 0.3f);
  };
  const int n = 4096;
  std::vector<float> obs(n * 4), act(n * 2);
  for (int i = 0; i < n; ++i) {
    for (int k = 0; k < 4; ++k) obs[i * 4 + k] = static_cast<float>(rng.uniform(-2.0, 2.0)) + (k == 2 ? 5.0f : 0.0f);
    expert(&obs[i * 4], &act[i * 2]);
  }
  const double first = ppo.behaviour_clone(obs.data(), act.data(), n, 1, 3e-3);
  const double last = ppo.behaviour_clone(obs.data(), act.data(), n, 60, 3e-3);
  EXPECT_LT(last, 0.2 * first);
  // Held-out samples: the deterministic action is the clipped mean.
  double sq = 0.0;
  for (int i = 0; i < 256; ++i) {
    float o[4], want[2], got[2];
    for (int k = 0; k < 4; ++k) o[k] = static_cast<float>(rng.uniform(-2.0, 2.0)) + (k == 2 ? 5.0f : 0.0f);
    expert(o, want);
    ppo.act_deterministic(o, 1, got);
    sq += (got[0] - want[0]) * (got[0] - want[0]) + (got[1] - want[1]) * (got[1] - want[1]);
  }
  EXPECT_LT(sq / 512, 0.01) << "held-out mean squared error";
}

// With action_clip 3 the mean is fitted to 3 x the expert's action, so the
// action the environment receives is the expert's.
TEST(PpoBehaviourCloning, FitsTheExpertThroughTheActionClip) {
  PpoConfig cfg;
  cfg.hidden_units = 32;
  cfg.minibatch_size = 256;
  cfg.action_clip = 3.0;
  Ppo ppo(cfg, 1, 1, 9);
  const int n = 2048;
  std::vector<float> obs(n), act(n);
  Rng rng(4);
  for (int i = 0; i < n; ++i) {
    obs[i] = static_cast<float>(rng.uniform(-1.0, 1.0));
    act[i] = 0.8f * obs[i];
  }
  ppo.behaviour_clone(obs.data(), act.data(), n, 80, 3e-3);
  for (float o : {-0.9f, 0.0f, 0.6f}) {
    float a = 0.0f;
    ppo.act_deterministic(&o, 1, &a);
    EXPECT_NEAR(a, 0.8f * o, 0.05f) << "observation " << o;
  }
}

}  // namespace
}  // namespace parkrl
