// The synced statistics without MPI: a communicator whose "other rank" holds
// the same batch (sums double) must give the statistics of the batch twice.
#include "trainer/rl/synced_stats.h"

#include <gtest/gtest.h>

#include "support/probe_envs.h"
#include "trainer/rl/ppo.h"

namespace parkrl {
namespace {

class Twin final : public Communicator {
 public:
  int sums = 0;          // allreduce calls
  size_t floats = 0;     // float values in them (gradients)
  int rank() const override { return 0; }
  int size() const override { return 2; }
  void sum(float* d, size_t n) override {
    ++sums;
    floats += n;
    for (size_t i = 0; i < n; ++i) d[i] *= 2;
  }
  void sum(double* d, size_t n) override {
    ++sums;
    for (size_t i = 0; i < n; ++i) d[i] *= 2;
  }
  void max(double*, size_t) override {}
  void broadcast(float*, size_t, int) override {}
  void broadcast(std::string*, int) override {}
  std::vector<std::string> all_gather(const std::string& b) override { return {b, b}; }
  std::vector<std::string> gather(const std::string& b, int) override { return {b, b}; }
};

TEST(SyncedStats, TwoRanksEqualOneProcessWithBothBatches) {
  const std::vector<float> a = {1.0f, 10.0f, 2.0f, 20.0f, 4.0f, 25.0f};  // 3 rows of 2
  std::vector<float> both = a;
  both.insert(both.end(), a.begin(), a.end());
  RunningMeanStd one(2), two(2);
  one.update(a.data(), 3);  // some history first
  two.update(a.data(), 3);
  Twin twin;
  one.update(both.data(), 6);
  update_synced(two, a.data(), 3, twin);
  EXPECT_DOUBLE_EQ(two.count(), one.count());
  for (int k = 0; k < 2; ++k) {
    EXPECT_NEAR(two.mean()[k], one.mean()[k], 1e-12);
    EXPECT_NEAR(two.var()[k], one.var()[k], 1e-9);
  }
  // The mean over ranks of a gradient is the gradient when both are equal.
  std::vector<float> g = {0.5f, -2.0f};
  twin.mean(g.data(), g.size());
  EXPECT_EQ(g, (std::vector<float>{0.5f, -2.0f}));
}

TEST(SyncedStats, PpoCommunicatesWhatTheReadmeSays) {
  // README (MPI): per update, epochs x minibatches gradient allreduces of
  // every parameter, and per rollout step two small ones (observation and
  // return statistics).
  PpoConfig c;
  c.rollout_steps = 64;
  c.minibatch_size = 512;
  c.epochs = 3;
  c.hidden_units = 128;
  ProbeEnv env(Probe::kIdentity, 16, 1);
  Ppo ppo(c, 1, 1, 1);
  Twin twin;
  ppo.set_communicator(&twin);
  env.reset();
  ppo.iterate(env, 0.0, nullptr);
  const int gradient_allreduces = 3 * (64 * 16 / 512);
  EXPECT_EQ(twin.sums, gradient_allreduces + 2 * 64);
  EXPECT_EQ(twin.floats, static_cast<size_t>(gradient_allreduces) * ppo.params().size());
}

}  // namespace
}  // namespace parkrl
