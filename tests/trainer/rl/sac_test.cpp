// SAC on probe environments: values, the better action, the identity task.
#include "trainer/rl/sac.h"

#include <gtest/gtest.h>

#include "support/probe_envs.h"

namespace parkrl {
namespace {

SacConfig probe_config() {
  SacConfig c;
  c.learning_rate = 3e-3;
  c.batch_size = 64;
  c.buffer_size = 5000;
  c.learning_starts = 256;
  c.gamma = 0.9;
  c.hidden_units = 32;
  c.normalize_observations = false;
  c.init_alpha = 0.1;
  return c;
}

Sac train(Probe probe, int env_steps, SacConfig cfg = probe_config(), int threads = 1) {
  ProbeEnv env(probe, 8, 3);
  Sac sac(cfg, 1, 1, 9);
  sac.set_threads(threads);
  env.reset();
  for (int64_t t = 0; t < env_steps; t += env.num_envs()) sac.iterate(env, t, nullptr);
  return sac;
}

float action_at(Sac& sac, float obs) {
  float a = 0.0f;
  sac.act_deterministic(&obs, 1, &a);
  return a;
}

TEST(SacProbeTest, PolicyPicksTheBetterAction) {
  Sac sac = train(Probe::kActionReward, 3000);
  EXPECT_GT(action_at(sac, 0.0f), 0.3f);
}

TEST(SacProbeTest, PolicyFollowsTheObservation) {
  Sac sac = train(Probe::kObsActionReward, 4000);
  EXPECT_GT(action_at(sac, 1.0f), 0.3f);
  EXPECT_LT(action_at(sac, -1.0f), -0.3f);
}

TEST(SacProbeTest, ContinuousIdentityReachesNinetyPercentOfTheOptimum) {
  SacConfig cfg = probe_config();
  cfg.init_alpha = 0.01;
  Sac sac = train(Probe::kIdentity, 6000, cfg);
  double r = 0.0;
  for (int i = 0; i <= 100; ++i) {
    const float x = -1.0f + 0.02f * i;
    const float a = action_at(sac, x);
    r -= (a - x) * (a - x) / 101.0;
  }
  EXPECT_GE((r + 2.0 / 3.0) / (2.0 / 3.0), 0.9) << "mean reward " << r;
}

TEST(SacProbeTest, TruncationIsBootstrappedInAnInfiniteHorizon) {
  // Reward 1 forever, cut every 10 steps, gamma 0.9: Q = 10 with the
  // bootstrap (the cut is not terminal), about 6 without.
  SacConfig cfg = probe_config();
  cfg.autotune_alpha = false;
  cfg.init_alpha = 1e-4;  // no entropy bonus in the value
  ProbeEnv env(Probe::kTimeout, 8, 3, 10);
  Sac sac(cfg, 1, 1, 9);
  env.reset();
  for (int64_t t = 0; t < 8000; t += env.num_envs()) sac.iterate(env, t, nullptr);
  Mlp<float> q = sac.q1();
  Mlp<float>::Matrix in(2, 1);
  in << 0.0f, action_at(sac, 0.0f);
  std::vector<float> params(sac.params().begin() + sac.critic_offset(), sac.params().end());
  std::vector<float> grads(q.num_params());
  q.bind(params.data(), grads.data());
  EXPECT_NEAR(q.forward(in)(0, 0), 10.0f, 1.0f);
}

TEST(SacTest, SameSeedGivesIdenticalWeights) {
  Sac a = train(Probe::kIdentity, 600);
  Sac b = train(Probe::kIdentity, 600);
  EXPECT_EQ(a.params(), b.params());
}

// The twin critics side by side on two threads compute what one thread does.
TEST(SacTest, TwoUpdateThreadsGiveTheWeightsOfOne) {
  Sac one = train(Probe::kIdentity, 800, probe_config(), 1);
  Sac two = train(Probe::kIdentity, 800, probe_config(), 2);
  EXPECT_EQ(one.params(), two.params());
  EXPECT_EQ(one.target_params(), two.target_params());
}

}  // namespace
}  // namespace parkrl
