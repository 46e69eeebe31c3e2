// The losses of PPO and SAC written once, templated on the scalar, with
// their hand-derived gradients - float in training, double in the
// finite-difference tests. Column j of each matrix is sample j.
#pragma once

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace parkrl {

template <typename S>
using Mat = Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic>;
template <typename S>
using Vec = Eigen::Matrix<S, Eigen::Dynamic, 1>;

// log N(a; mean, exp(log_std)) summed over the action dimensions, per sample.
template <typename S>
S gaussian_log_prob(const S* a, const S* mean, const S* log_std, int dims) {
  const S half_log_2pi = S(0.5 * std::log(2.0 * std::numbers::pi));
  S lp = 0;
  for (int k = 0; k < dims; ++k) {
    const S z = (a[k] - mean[k]) / std::exp(log_std[k]);
    lp += S(-0.5) * z * z - log_std[k] - half_log_2pi;
  }
  return lp;
}

// Entropy of the diagonal Gaussian (state-independent log-std).
template <typename S>
S gaussian_entropy(const Vec<S>& log_std) {
  const S c = S(0.5 * (1.0 + std::log(2.0 * std::numbers::pi)));
  return log_std.sum() + c * static_cast<S>(log_std.size());
}

struct PpoPolicyStats {
  double approx_kl = 0.0;      // mean((r - 1) - log r), Schulman's estimator
  double clip_fraction = 0.0;  // share of samples with |r - 1| > clip
};

// PPO's clipped surrogate minus the entropy bonus, averaged over the
// minibatch (Schulman et al. 2017; CleanRL's form):
//   L = mean(max(-A r, -A clip(r, 1-e, 1+e))) - c_ent * H,  r = exp(logp - logp_old).
// Writes dL/dmean (dims x M) and dL/dlog_std (dims).
template <typename S>
S ppo_policy_loss(const Mat<S>& mean, const Vec<S>& log_std, const Mat<S>& actions, const Vec<S>& old_log_prob,
                  const Vec<S>& advantages, S clip, S entropy_coef, Mat<S>* d_mean, Vec<S>* d_log_std,
                  PpoPolicyStats* stats = nullptr) {
  const int dims = static_cast<int>(mean.rows());
  const int m = static_cast<int>(mean.cols());
  d_mean->resize(dims, m);
  d_log_std->setZero(dims);
  S loss = 0;
  double kl = 0.0, clipped = 0.0;
  for (int j = 0; j < m; ++j) {
    const S lp = gaussian_log_prob(actions.col(j).data(), mean.col(j).data(), log_std.data(), dims);
    const S ratio = std::exp(lp - old_log_prob(j));
    const S adv = advantages(j);
    const S unclipped = -adv * ratio;
    const S clipped_term = -adv * std::clamp(ratio, S(1) - clip, S(1) + clip);
    loss += std::max(unclipped, clipped_term);
    // The gradient flows through the unclipped term when it is the max.
    const S d_lp = unclipped >= clipped_term ? -adv * ratio / S(m) : S(0);
    for (int k = 0; k < dims; ++k) {
      const S inv_var = std::exp(S(-2) * log_std(k));
      const S diff = actions(k, j) - mean(k, j);
      (*d_mean)(k, j) = d_lp * diff * inv_var;
      (*d_log_std)(k) += d_lp * (diff * diff * inv_var - S(1));
    }
    kl += static_cast<double>((ratio - S(1)) - (lp - old_log_prob(j)));
    clipped += std::abs(static_cast<double>(ratio) - 1.0) > static_cast<double>(clip) ? 1.0 : 0.0;
  }
  loss /= S(m);
  loss -= entropy_coef * gaussian_entropy(log_std);
  d_log_std->array() -= entropy_coef;
  if (stats != nullptr) *stats = {kl / m, clipped / m};
  return loss;
}

// 0.5 * mean((v - R)^2), or with clipping around the old values (PPO2's
// optional value clipping) 0.5 * mean(max((v - R)^2, (v_c - R)^2)).
template <typename S>
S ppo_value_loss(const Vec<S>& values, const Vec<S>& returns, const Vec<S>& old_values, S clip, bool clip_value,
                 Vec<S>* d_values) {
  const int m = static_cast<int>(values.size());
  d_values->resize(m);
  S loss = 0;
  for (int j = 0; j < m; ++j) {
    const S e = values(j) - returns(j);
    if (!clip_value) {
      loss += S(0.5) * e * e;
      (*d_values)(j) = e / S(m);
      continue;
    }
    const S delta = values(j) - old_values(j);
    const S vc = old_values(j) + std::clamp(delta, -clip, clip);
    const S ec = vc - returns(j);
    if (e * e >= ec * ec) {
      loss += S(0.5) * e * e;
      (*d_values)(j) = e / S(m);
    } else {
      loss += S(0.5) * ec * ec;
      (*d_values)(j) = std::abs(delta) < clip ? ec / S(m) : S(0);
    }
  }
  return loss / S(m);
}

// SAC's tanh-squashed Gaussian (Haarnoja et al. 2018, appendix C). The raw
// log-std is squashed into [min, max] by tanh as in CleanRL. For noise eps:
//   u = mean + std * eps, a = tanh(u),
//   log pi(a) = sum(-eps^2/2 - log std - log(2 pi)/2) - sum(log(1 - a^2 + 1e-6)).
template <typename S>
struct SquashedSample {
  Mat<S> action;    // dims x M
  Vec<S> log_prob;  // M
  Mat<S> log_std;   // dims x M (after the squash)
};

// The actor's raw log-std output bounded to [log_std_min, log_std_max] by tanh.
template <typename S>
S squash_log_std(S raw, S log_std_min, S log_std_max) {
  return log_std_min + S(0.5) * (log_std_max - log_std_min) * (std::tanh(raw) + S(1));
}

template <typename S>
void squashed_gaussian(const Mat<S>& mean, const Mat<S>& log_std_raw, const Mat<S>& eps, S log_std_min,
                       S log_std_max, SquashedSample<S>* out) {
  const int dims = static_cast<int>(mean.rows()), m = static_cast<int>(mean.cols());
  const S half_log_2pi = S(0.5 * std::log(2.0 * std::numbers::pi));
  out->action.resize(dims, m);
  out->log_prob.setZero(m);
  out->log_std.resize(dims, m);
  for (int j = 0; j < m; ++j)
    for (int k = 0; k < dims; ++k) {
      const S ls = squash_log_std(log_std_raw(k, j), log_std_min, log_std_max);
      const S a = std::tanh(mean(k, j) + std::exp(ls) * eps(k, j));
      out->log_std(k, j) = ls;
      out->action(k, j) = a;
      out->log_prob(j) += S(-0.5) * eps(k, j) * eps(k, j) - ls - half_log_2pi - std::log(S(1) - a * a + S(1e-6));
    }
}

// Back-propagates dL/daction and dL/dlog_prob of squashed_gaussian() to
// dL/dmean and dL/dlog_std_raw (the noise eps held fixed: reparameterisation).
template <typename S>
void squashed_gaussian_backward(const Mat<S>& log_std_raw, const Mat<S>& eps, S log_std_min, S log_std_max,
                                const SquashedSample<S>& s, const Mat<S>& d_action, const Vec<S>& d_log_prob,
                                Mat<S>* d_mean, Mat<S>* d_log_std_raw) {
  const int dims = static_cast<int>(s.action.rows()), m = static_cast<int>(s.action.cols());
  d_mean->resize(dims, m);
  d_log_std_raw->resize(dims, m);
  for (int j = 0; j < m; ++j)
    for (int k = 0; k < dims; ++k) {
      const S a = s.action(k, j);
      const S one_minus_a2 = S(1) - a * a;
      // d log_prob / d a through the log-det term; d a / d u = 1 - a^2.
      const S dlp_da = S(2) * a / (one_minus_a2 + S(1e-6));
      const S d_u = (d_action(k, j) + d_log_prob(j) * dlp_da) * one_minus_a2;
      const S std = std::exp(s.log_std(k, j));
      const S d_ls = d_u * std * eps(k, j) - d_log_prob(j);  // through u = mean + std * eps, and -log std
      const S t = std::tanh(log_std_raw(k, j));
      (*d_mean)(k, j) = d_u;
      (*d_log_std_raw)(k, j) = d_ls * S(0.5) * (log_std_max - log_std_min) * (S(1) - t * t);
    }
}

}  // namespace parkrl
