// Mlp: a multilayer perceptron on Eigen with a hand-written backward pass.
// It does not own its parameters: it views a span of a flat parameter
// vector (and the same span of a flat gradient vector), so an agent keeps
// all its networks in one buffer for Adam, clipping and MPI allreduce.
// Batches are columns (features x batch). Activation buffers are reused:
// nothing is allocated once the batch size stops changing. Templated on the
// scalar so that gradients can be checked in double. Not thread-safe.
#pragma once

#include <Eigen/Core>
#include <Eigen/QR>
#include <Eigen/StdVector>

#include <cmath>
#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/rng.h"

namespace parkrl {

// Hidden-layer activations. Swish (x * sigmoid(x), Ramachandran et al.
// 2017) is ML-Agents' (docs/rarlap/mlagents_fidelity.md).
enum class Activation { kTanh, kRelu, kSwish };

// How a layer's weights are drawn (biases are zero in every scheme).
//   orthogonal:     Saxe et al. 2014, scaled by the gain (CleanRL's PPO);
//   kaiming_normal: N(0, (gain / sqrt(fan_in))^2), He et al. 2015 with
//                   PyTorch's "linear" nonlinearity (ML-Agents' encoders and
//                   Gaussian mean head);
//   xavier_uniform: U(-a, a), a = gain * sqrt(6 / (fan_in + fan_out)),
//                   Glorot and Bengio 2010 (ML-Agents' value head).
enum class WeightInit { kOrthogonal, kKaimingNormal, kXavierUniform };

// Parameter storage on 32-byte boundaries. Eigen peels unaligned heads off
// its vector loops, and the peeled elements round differently (no FMA), so
// a buffer's address would change the last bits of the results: aligned
// storage keeps training bitwise reproducible.
using AlignedFloats = std::vector<float, Eigen::aligned_allocator<float>>;

// Copies `values` into parameter storage that networks view (so nothing is
// rebound); std::invalid_argument naming `what` for another size.
inline void copy_params_into(AlignedFloats* storage, const std::vector<float>& values, const char* what) {
  if (values.size() != storage->size()) {
    throw std::invalid_argument(std::string(what) + ": " + std::to_string(values.size()) + " values for " +
                                std::to_string(storage->size()) + " parameters");
  }
  std::copy(values.begin(), values.end(), storage->begin());
}

// {inputs, hidden x layers, outputs}.
inline std::vector<int> mlp_sizes(int inputs, int hidden, int layers, int outputs) {
  std::vector<int> s{inputs};
  s.insert(s.end(), layers, hidden);
  s.push_back(outputs);
  return s;
}

template <typename S>
class Mlp {
 public:
  using Matrix = Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic>;
  using Vector = Eigen::Matrix<S, Eigen::Dynamic, 1>;

  // sizes = {inputs, hidden..., outputs}; the last layer is linear.
  Mlp(std::vector<int> sizes, Activation hidden) : sizes_(std::move(sizes)), act_(hidden) {
    if (sizes_.size() < 2) throw std::invalid_argument("Mlp needs at least an input and an output size");
    z_.resize(layers());
    a_.resize(layers());
    one_plus_exp_.resize(layers());
    dz_.resize(layers());
  }

  int layers() const { return static_cast<int>(sizes_.size()) - 1; }
  int inputs() const { return sizes_.front(); }
  int outputs() const { return sizes_.back(); }
  int num_params() const {
    int n = 0;
    for (int l = 0; l < layers(); ++l) n += sizes_[l + 1] * sizes_[l] + sizes_[l + 1];
    return n;
  }
  const std::vector<int>& sizes() const { return sizes_; }

  // Views `params` and `grads` (num_params() values each) from now on.
  void bind(S* params, S* grads) {
    params_ = params;
    grads_ = grads;
  }

  // Orthogonal weights (Saxe et al. 2014) scaled by `hidden_gain` for hidden
  // layers and `output_gain` for the last; zero biases (CleanRL's scheme).
  void init_orthogonal(Rng& rng, double hidden_gain, double output_gain) {
    init(rng, WeightInit::kOrthogonal, hidden_gain, WeightInit::kOrthogonal, output_gain);
  }

  // Hidden layers drawn by `hidden` x `hidden_gain`, the last layer by
  // `output` x `output_gain`; zero biases.
  void init(Rng& rng, WeightInit hidden, double hidden_gain, WeightInit output, double output_gain) {
    for (int l = 0; l < layers(); ++l) {
      const bool last = l + 1 == layers();
      weight(l) = draw_weights(rng, last ? output : hidden, last ? output_gain : hidden_gain, sizes_[l + 1], sizes_[l])
                      .template cast<S>();
      bias(l).setZero();
    }
  }

  // Forward pass; keeps what backward() needs. Returns outputs x batch.
  const Matrix& forward(const Matrix& x) {
    input_ = &x;
    for (int l = 0; l < layers(); ++l) {
      const Matrix& in = l == 0 ? x : a_[l - 1];
      z_[l].noalias() = weight(l) * in;
      z_[l].colwise() += bias(l);
      if (l + 1 == layers()) {
        a_[l] = z_[l];
      } else if (act_ == Activation::kTanh) {
        a_[l] = z_[l].array().tanh();
      } else if (act_ == Activation::kSwish) {
        one_plus_exp_[l] = S(1) + (-z_[l].array()).exp();  // kept for backward
        a_[l] = z_[l].array() / one_plus_exp_[l].array();
      } else {
        a_[l] = z_[l].array().max(S(0));
      }
    }
    return a_.back();
  }

  // Backward pass of the last forward(): d_out is dLoss/dOutput (outputs x
  // batch). Adds the parameter gradients to the bound gradient span; writes
  // dLoss/dInput when d_in is given.
  void backward(const Matrix& d_out, Matrix* d_in = nullptr) { backward_pass(d_out, d_in, true); }

  // dLoss/dInput of the last forward() alone, the parameter gradients left
  // as they are: about half a backward pass's multiplications. SAC's actor
  // step needs the critics' action gradient, not their weight gradients.
  void input_gradient(const Matrix& d_out, Matrix* d_in) { backward_pass(d_out, d_in, false); }

  Eigen::Map<Matrix> weight(int l) { return {params_ + offset(l), sizes_[l + 1], sizes_[l]}; }
  Eigen::Map<Vector> bias(int l) { return {params_ + offset(l) + sizes_[l + 1] * sizes_[l], sizes_[l + 1]}; }
  Eigen::Map<const Matrix> weight(int l) const { return {params_ + offset(l), sizes_[l + 1], sizes_[l]}; }
  Eigen::Map<const Vector> bias(int l) const { return {params_ + offset(l) + sizes_[l + 1] * sizes_[l], sizes_[l + 1]}; }
  // Layer l's weights (outputs x inputs, row-major) and bias written into
  // `params`, storage laid out as this net's span (a copy of the learner's
  // parameters, for a checkpoint being restored).
  void store_layer(S* params, int l, const S* weight_row_major, const S* bias_values) const {
    using RowMajor = Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
    Eigen::Map<Matrix>(params + offset(l), sizes_[l + 1], sizes_[l]) =
        Eigen::Map<const RowMajor>(weight_row_major, sizes_[l + 1], sizes_[l]);
    Eigen::Map<Vector>(params + offset(l) + sizes_[l + 1] * sizes_[l], sizes_[l + 1]) =
        Eigen::Map<const Vector>(bias_values, sizes_[l + 1]);
  }
  Eigen::Map<Matrix> weight_grad(int l) { return {grads_ + offset(l), sizes_[l + 1], sizes_[l]}; }
  Eigen::Map<Vector> bias_grad(int l) { return {grads_ + offset(l) + sizes_[l + 1] * sizes_[l], sizes_[l + 1]}; }

 private:
  void backward_pass(const Matrix& d_out, Matrix* d_in, bool param_grads) {
    for (int l = layers() - 1; l >= 0; --l) {
      if (l + 1 == layers()) {
        dz_[l] = d_out;
      } else if (act_ == Activation::kTanh) {
        dz_[l] = da_.array() * (S(1) - a_[l].array().square());
      } else if (act_ == Activation::kSwish) {
        // d/dz z s(z) = s + z s (1 - s) = s + a (1 - s), s = sigmoid(z), a = z s.
        const auto sig = one_plus_exp_[l].array().inverse();
        dz_[l] = da_.array() * (sig + a_[l].array() * (S(1) - sig));
      } else {
        dz_[l] = da_.array() * (z_[l].array() > S(0)).template cast<S>();
      }
      if (param_grads) {
        const Matrix& in = l == 0 ? *input_ : a_[l - 1];
        weight_grad(l).noalias() += dz_[l] * in.transpose();
        bias_grad(l) += dz_[l].rowwise().sum();
      }
      if (l > 0) {
        da_.noalias() = weight(l).transpose() * dz_[l];
      } else if (d_in != nullptr) {
        d_in->noalias() = weight(0).transpose() * dz_[0];
      }
    }
  }

  // rows x cols weights (outputs x inputs) in double.
  static Eigen::MatrixXd draw_weights(Rng& rng, WeightInit kind, double gain, int rows, int cols) {
    Eigen::MatrixXd w(rows, cols);
    if (kind == WeightInit::kKaimingNormal) {
      const double sd = gain / std::sqrt(static_cast<double>(cols));
      for (int j = 0; j < cols; ++j)
        for (int i = 0; i < rows; ++i) w(i, j) = sd * rng.normal();
      return w;
    }
    if (kind == WeightInit::kXavierUniform) {
      const double a = gain * std::sqrt(6.0 / (rows + cols));
      for (int j = 0; j < cols; ++j)
        for (int i = 0; i < rows; ++i) w(i, j) = rng.uniform(-a, a);
      return w;
    }
    const int big = std::max(rows, cols), small = std::min(rows, cols);
    Eigen::MatrixXd g(big, small);
    for (int i = 0; i < big; ++i)
      for (int j = 0; j < small; ++j) g(i, j) = rng.normal();
    Eigen::HouseholderQR<Eigen::MatrixXd> qr(g);
    Eigen::MatrixXd q = qr.householderQ() * Eigen::MatrixXd::Identity(big, small);
    const Eigen::MatrixXd r = qr.matrixQR();
    for (int j = 0; j < small; ++j) q.col(j) *= r(j, j) < 0.0 ? -1.0 : 1.0;
    return gain * (rows >= cols ? q : Eigen::MatrixXd(q.transpose()));
  }

  int offset(int l) const {
    int n = 0;
    for (int k = 0; k < l; ++k) n += sizes_[k + 1] * sizes_[k] + sizes_[k + 1];
    return n;
  }

  std::vector<int> sizes_;
  Activation act_;
  S* params_ = nullptr;
  S* grads_ = nullptr;
  const Matrix* input_ = nullptr;
  std::vector<Matrix> z_, a_, dz_;
  std::vector<Matrix> one_plus_exp_;  // Swish: 1 + exp(-z) of the last forward
  Matrix da_;
};

}  // namespace parkrl
