// Finite-difference checks of the hand-written gradients, in double
// (central differences, h = 1e-6; tolerance 1e-6 relative to max(1, |g|)).
#include <gtest/gtest.h>

#include <numbers>

#include "trainer/rl/adam.h"
#include "trainer/rl/gae.h"
#include "trainer/rl/mlp.h"
#include "trainer/rl/policy_math.h"
#include "trainer/rl/running_stats.h"

namespace parkrl {
namespace {

using MatD = Mat<double>;
using VecD = Vec<double>;

MatD random_matrix(Rng& rng, int r, int c, double scale = 1.0) {
  MatD m(r, c);
  for (int i = 0; i < r; ++i)
    for (int j = 0; j < c; ++j) m(i, j) = scale * rng.normal();
  return m;
}

void expect_close(double analytic, double numeric, const std::string& what) {
  EXPECT_NEAR(analytic, numeric, 1e-6 * std::max(1.0, std::abs(numeric))) << what;
}

TEST(MlpTest, GradientsMatchFiniteDifferences) {
  for (Activation act : {Activation::kTanh, Activation::kRelu, Activation::kSwish}) {
    Rng rng(1);
    Mlp<double> net({3, 5, 4, 2}, act);
    std::vector<double> p(net.num_params()), g(net.num_params(), 0.0);
    net.bind(p.data(), g.data());
    net.init_orthogonal(rng, std::sqrt(2.0), 1.0);
    for (double& v : p) v += 0.1 * rng.normal();  // non-zero biases too
    const MatD x = random_matrix(rng, 3, 6);
    const MatD w = random_matrix(rng, 2, 6);  // loss = sum(w .* out)
    auto loss = [&] { return (net.forward(x).array() * w.array()).sum(); };
    loss();
    MatD d_in;
    net.backward(w, &d_in);
    for (size_t k = 0; k < p.size(); ++k) {
      const double keep = p[k];
      p[k] = keep + 1e-6;
      const double up = loss();
      p[k] = keep - 1e-6;
      const double down = loss();
      p[k] = keep;
      expect_close(g[k], (up - down) / 2e-6, "param " + std::to_string(k));
    }
    MatD xp = x;
    for (int i = 0; i < 3; ++i) {
      xp(i, 2) = x(i, 2) + 1e-6;
      const double up = (net.forward(xp).array() * w.array()).sum();
      xp(i, 2) = x(i, 2) - 1e-6;
      const double down = (net.forward(xp).array() * w.array()).sum();
      xp(i, 2) = x(i, 2);
      expect_close(d_in(i, 2), (up - down) / 2e-6, "input " + std::to_string(i));
    }
  }
}

TEST(MlpTest, InputGradientEqualsBackwardsAndLeavesTheParameterGradients) {
  for (Activation act : {Activation::kTanh, Activation::kRelu, Activation::kSwish}) {
    Rng rng(2);
    Mlp<double> net({3, 5, 4, 2}, act);
    std::vector<double> p(net.num_params()), g(net.num_params(), 0.0);
    net.bind(p.data(), g.data());
    net.init_orthogonal(rng, std::sqrt(2.0), 1.0);
    const MatD x = random_matrix(rng, 3, 6);
    const MatD w = random_matrix(rng, 2, 6);
    net.forward(x);
    MatD full, only;
    net.backward(w, &full);
    const std::vector<double> after_backward = g;
    net.input_gradient(w, &only);
    EXPECT_EQ(g, after_backward);  // not one parameter gradient touched
    ASSERT_EQ(only.rows(), 3);
    ASSERT_EQ(only.cols(), 6);
    EXPECT_EQ(only, full);  // the same operations: bit for bit
  }
}

TEST(MlpTest, OrthogonalInitHasOrthonormalRowsTimesTheGain) {
  Rng rng(2);
  Mlp<double> net({8, 4}, Activation::kTanh);
  std::vector<double> p(net.num_params()), g(net.num_params());
  net.bind(p.data(), g.data());
  net.init_orthogonal(rng, 1.0, 0.5);
  const MatD w = net.weight(0);
  EXPECT_NEAR(((w * w.transpose()) - 0.25 * MatD::Identity(4, 4)).norm(), 0.0, 1e-12);
}

// ML-Agents' schemes: Kaiming-normal weights have std gain / sqrt(fan_in)
// (sample std of 256 x 400 draws within 2 %), Xavier-uniform ones lie in
// +-gain sqrt(6 / (fan_in + fan_out)) with the uniform's std a / sqrt(3).
TEST(MlpTest, KaimingAndXavierInitHaveTheirScales) {
  Rng rng(4);
  Mlp<double> net({400, 256, 3}, Activation::kSwish);
  std::vector<double> p(net.num_params()), g(net.num_params());
  net.bind(p.data(), g.data());
  for (double& v : p) v = 1.0;
  net.init(rng, WeightInit::kKaimingNormal, 1.0, WeightInit::kXavierUniform, 0.5);
  const MatD w0 = net.weight(0), w1 = net.weight(1);
  const double sd0 = std::sqrt(w0.array().square().mean());
  EXPECT_NEAR(sd0, 1.0 / std::sqrt(400.0), 0.02 / std::sqrt(400.0));
  const double a = 0.5 * std::sqrt(6.0 / (256 + 3));
  EXPECT_LE(w1.cwiseAbs().maxCoeff(), a);
  EXPECT_NEAR(std::sqrt(w1.array().square().mean()), a / std::sqrt(3.0), 0.1 * a);
  EXPECT_EQ(net.bias(0).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ(net.bias(1).cwiseAbs().maxCoeff(), 0.0);
}

TEST(PpoLossTest, PolicyLossGradientsMatchFiniteDifferences) {
  Rng rng(3);
  const int dims = 2, m = 7;
  MatD mean = random_matrix(rng, dims, m, 0.5);
  VecD log_std = VecD::Constant(dims, -0.3);
  log_std(1) = 0.2;
  const MatD actions = mean + random_matrix(rng, dims, m, 0.7);
  VecD old_lp(m), adv(m);
  for (int j = 0; j < m; ++j) {
    // Old log-probs around the current ones: some ratios inside the clip range, some outside.
    old_lp(j) = gaussian_log_prob(actions.col(j).data(), mean.col(j).data(), log_std.data(), dims) + 0.3 * rng.normal();
    adv(j) = rng.normal();
  }
  MatD d_mean, dm;
  VecD d_log_std, dl;
  const double clip = 0.2, ent = 0.01;
  ppo_policy_loss(mean, log_std, actions, old_lp, adv, clip, ent, &d_mean, &d_log_std);
  auto loss = [&] { return ppo_policy_loss(mean, log_std, actions, old_lp, adv, clip, ent, &dm, &dl); };
  for (int k = 0; k < dims; ++k)
    for (int j = 0; j < m; ++j) {
      const double keep = mean(k, j);
      mean(k, j) = keep + 1e-6;
      const double up = loss();
      mean(k, j) = keep - 1e-6;
      const double down = loss();
      mean(k, j) = keep;
      expect_close(d_mean(k, j), (up - down) / 2e-6, "mean");
    }
  for (int k = 0; k < dims; ++k) {
    const double keep = log_std(k);
    log_std(k) = keep + 1e-6;
    const double up = loss();
    log_std(k) = keep - 1e-6;
    const double down = loss();
    log_std(k) = keep;
    expect_close(d_log_std(k), (up - down) / 2e-6, "log_std");
  }
}

TEST(PpoLossTest, ValueLossGradientsMatchFiniteDifferences) {
  Rng rng(4);
  const int m = 9;
  VecD v(m), ret(m), old(m);
  for (int j = 0; j < m; ++j) {
    v(j) = rng.normal();
    ret(j) = rng.normal();
    old(j) = v(j) + 0.4 * rng.normal();
  }
  for (bool clip_value : {false, true}) {
    VecD d, scratch;
    ppo_value_loss(v, ret, old, 0.2, clip_value, &d);
    for (int j = 0; j < m; ++j) {
      const double keep = v(j);
      v(j) = keep + 1e-6;
      const double up = ppo_value_loss(v, ret, old, 0.2, clip_value, &scratch);
      v(j) = keep - 1e-6;
      const double down = ppo_value_loss(v, ret, old, 0.2, clip_value, &scratch);
      v(j) = keep;
      expect_close(d(j), (up - down) / 2e-6, "value");
    }
  }
}

TEST(SacMathTest, SquashedGaussianLogProbAndGradientsMatchFiniteDifferences) {
  Rng rng(5);
  const int dims = 2, m = 5;
  MatD mean = random_matrix(rng, dims, m, 0.5);
  MatD raw = random_matrix(rng, dims, m, 0.5);
  const MatD eps = random_matrix(rng, dims, m);
  const MatD w = random_matrix(rng, dims, m);  // L = sum(w .* a) + sum(c .* logp)
  const VecD c = random_matrix(rng, m, 1);
  SquashedSample<double> s;
  auto loss = [&] {
    squashed_gaussian(mean, raw, eps, -5.0, 2.0, &s);
    return (w.array() * s.action.array()).sum() + c.dot(s.log_prob);
  };
  loss();
  // The log-prob equals the change of variables of the Gaussian density.
  for (int j = 0; j < m; ++j) {
    double lp = 0.0;
    for (int k = 0; k < dims; ++k) {
      const double sd = std::exp(s.log_std(k, j));
      const double u = mean(k, j) + sd * eps(k, j);
      lp += -0.5 * eps(k, j) * eps(k, j) - std::log(sd) - 0.5 * std::log(2 * std::numbers::pi) -
            std::log(1.0 - std::tanh(u) * std::tanh(u) + 1e-6);
    }
    EXPECT_NEAR(s.log_prob(j), lp, 1e-12);
  }
  MatD d_mean, d_raw;
  squashed_gaussian_backward(raw, eps, -5.0, 2.0, s, w, c, &d_mean, &d_raw);
  for (MatD* x : {&mean, &raw}) {
    const MatD& analytic = x == &mean ? d_mean : d_raw;
    for (int k = 0; k < dims; ++k)
      for (int j = 0; j < m; ++j) {
        const double keep = (*x)(k, j);
        (*x)(k, j) = keep + 1e-6;
        const double up = loss();
        (*x)(k, j) = keep - 1e-6;
        const double down = loss();
        (*x)(k, j) = keep;
        expect_close(analytic(k, j), (up - down) / 2e-6, x == &mean ? "mean" : "log_std_raw");
      }
  }
}

TEST(GaeTest, MatchesAHandComputationWithEpisodeBoundaries) {
  // One env, 4 steps; the episode ends at step 1; gamma 0.9, lambda 0.5.
  const std::vector<float> r{1, 2, 3, 4}, v{0.5f, 1, 1.5f, 2}, done{0, 1, 0, 0}, last{3};
  std::vector<float> adv, ret;
  compute_gae(r, v, done, last, 4, 1, 0.9, 0.5, &adv, &ret);
  const double d3 = 4 + 0.9 * 3 - 2;        // 4.7
  const double d2 = 3 + 0.9 * 2 - 1.5;      // 3.3
  const double d1 = 2 - 1;                  // episode end: no bootstrap
  const double d0 = 1 + 0.9 * 1 - 0.5;      // 1.4
  const double a3 = d3, a2 = d2 + 0.45 * a3, a1 = d1, a0 = d0 + 0.45 * a1;
  EXPECT_NEAR(adv[3], a3, 1e-5);
  EXPECT_NEAR(adv[2], a2, 1e-5);
  EXPECT_NEAR(adv[1], a1, 1e-5);
  EXPECT_NEAR(adv[0], a0, 1e-5);
  EXPECT_NEAR(ret[0], a0 + 0.5, 1e-5);
}

TEST(RunningStatsTest, ParallelMergeEqualsOneBatch) {
  Rng rng(6);
  std::vector<float> rows(2 * 50);
  for (float& x : rows) x = static_cast<float>(3.0 + 2.0 * rng.normal());
  RunningMeanStd all(2), a(2), b(2);
  all.update(rows.data(), 50);
  a.update(rows.data(), 20);
  b.update(rows.data() + 40, 30);
  a.merge(b.mean(), b.var(), b.count());
  // Equal but for the 1e-4 prior count each set starts with (tolerance 1e-4).
  for (int k = 0; k < 2; ++k) {
    EXPECT_NEAR(a.mean()[k], all.mean()[k], 1e-4);
    EXPECT_NEAR(a.var()[k], all.var()[k], 1e-4);
  }
  EXPECT_NEAR(a.mean()[0], 3.0, 0.8);
}

TEST(AdamTest, FirstStepMovesEachParameterByTheLearningRate) {
  Adam adam(3, AdamConfig{0.9, 0.999, 1e-8});
  std::vector<float> p{1, 2, 3};
  const std::vector<float> g{0.5f, -2.0f, 1e-3f};
  adam.step(p.data(), g.data(), 0.1);
  // Bias-corrected: m/sqrt(v) = sign(g) on the first step.
  EXPECT_NEAR(p[0], 0.9f, 1e-5);
  EXPECT_NEAR(p[1], 2.1f, 1e-5);
  EXPECT_NEAR(p[2], 2.9f, 1e-4);
  std::vector<float> big{3.0f, 4.0f};
  EXPECT_NEAR(clip_grad_norm(big.data(), 2, 1.0), 5.0, 1e-9);
  EXPECT_NEAR(std::hypot(big[0], big[1]), 1.0, 1e-5);
}

}  // namespace
}  // namespace parkrl
