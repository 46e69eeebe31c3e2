// VecEnv: the C++ VecEnv for Python, batched numpy in and out. Autoreset is
// the C++ VecEnv's: an env whose episode ends is reset in the same step, its
// next observation is the new episode's first and info["final_observation"]
// holds the last one (docs/python.md). The step runs without the GIL.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <string>

#include "bindings.h"
#include "env/vec_env.h"
#include "env_source.h"
#include "trainer/train_config.h"

namespace py = pybind11;

namespace parkrl::python {

namespace {

class PyVecEnv {
 public:
  PyVecEnv(const EnvSourceOptions& options, int num_envs, uint64_t seed, int threads) {
    if (num_envs < 1 || num_envs > kMaxEnvs) {
      throw InputError("num_envs must be in [1, " + std::to_string(kMaxEnvs) + "], found " + std::to_string(num_envs));
    }
    if (threads < 0 || threads > kMaxThreads) {
      throw InputError("threads must be in [0, " + std::to_string(kMaxThreads) + "], found " + std::to_string(threads));
    }
    source_ = make_env_source(options);
    vec_ = std::make_unique<VecEnv>(source_.config, source_.sampler, num_envs, seed, threads);
  }

  int num_envs() const { return vec_->num_envs(); }
  int threads() const { return vec_->threads(); }
  const EnvSpec& spec() const { return vec_->spec(); }

  py::array_t<float> reset() {
    {
      py::gil_scoped_release free;
      vec_->reset();
    }
    started_ = true;
    return observations();
  }

  py::tuple step(py::array_t<float, py::array::c_style | py::array::forcecast> actions) {
    if (!started_) throw py::value_error("step() before reset()");
    const int n = num_envs(), a = spec().action_size;
    if (actions.ndim() != 2 || actions.shape(0) != n || actions.shape(1) != a) {
      throw py::value_error("actions must have shape (" + std::to_string(n) + ", " + std::to_string(a) + ")");
    }
    {
      py::gil_scoped_release free;
      vec_->step(actions.data());
    }
    py::array_t<float> rewards(n);
    py::array_t<bool> terminated(n), truncated(n), done_mask(n), success(n), collision(n), out_of_bounds(n), parked(n);
    py::array_t<double> returns(n);
    py::array_t<int32_t> lengths(n);
    const int o = spec().observation_size;
    py::array_t<float> final_obs({n, o});
    std::fill_n(final_obs.mutable_data(), static_cast<size_t>(n) * o, 0.0f);
    for (int i = 0; i < n; ++i) {
      const StepInfo& info = vec_->info(i);
      rewards.mutable_data()[i] = vec_->rewards()[i];
      terminated.mutable_data()[i] = vec_->terminated()[i] != 0;
      truncated.mutable_data()[i] = vec_->truncated()[i] != 0;
      const bool done = terminated.data()[i] || truncated.data()[i];
      done_mask.mutable_data()[i] = done;
      success.mutable_data()[i] = info.success;
      collision.mutable_data()[i] = info.collision;
      out_of_bounds.mutable_data()[i] = info.out_of_bounds;
      parked.mutable_data()[i] = info.parked;
      returns.mutable_data()[i] = info.episode_return;
      lengths.mutable_data()[i] = info.episode_length;
      if (done) std::copy_n(vec_->final_observation(i), o, final_obs.mutable_data() + static_cast<size_t>(i) * o);
    }
    py::dict info;
    info["success"] = success;
    info["collision"] = collision;
    info["out_of_bounds"] = out_of_bounds;
    info["parked"] = parked;
    info["episode_return"] = returns;
    info["episode_length"] = lengths;
    info["final_observation"] = final_obs;
    info["_final_observation"] = done_mask;
    return py::make_tuple(observations(), rewards, terminated, truncated, info);
  }

 private:
  py::array_t<float> observations() const {
    const int n = num_envs(), o = spec().observation_size;
    py::array_t<float> out({n, o});
    std::copy_n(vec_->observations(), static_cast<size_t>(n) * o, out.mutable_data());
    return out;
  }

  EnvSource source_;
  std::unique_ptr<VecEnv> vec_;
  bool started_ = false;
};

// The C++ VecEnv driven by a fixed action sequence (steps x envs x actions)
// with no Python between the steps: the reference that the bound VecEnv's
// bytes are tested against.
py::array_t<float> reference_rollout(const EnvSourceOptions& options, int num_envs, uint64_t seed, int threads,
                                     py::array_t<float, py::array::c_style | py::array::forcecast> actions) {
  const EnvSource source = make_env_source(options);
  VecEnv vec(source.config, source.sampler, num_envs, seed, threads);
  const int o = vec.spec().observation_size, a = vec.spec().action_size;
  if (actions.ndim() != 3 || actions.shape(1) != num_envs || actions.shape(2) != a) {
    throw py::value_error("actions must have shape (steps, num_envs, action_size)");
  }
  const py::ssize_t steps = actions.shape(0);
  py::array_t<float> out({static_cast<py::ssize_t>(steps + 1), static_cast<py::ssize_t>(num_envs), static_cast<py::ssize_t>(o)});
  const size_t row = static_cast<size_t>(num_envs) * o;
  vec.reset();
  std::copy_n(vec.observations(), row, out.mutable_data());
  for (py::ssize_t t = 0; t < steps; ++t) {
    vec.step(actions.data() + t * num_envs * a);
    std::copy_n(vec.observations(), row, out.mutable_data() + (t + 1) * row);
  }
  return out;
}

}  // namespace

void bind_vec_env(py::module_& m) {
  py::class_<PyVecEnv>(m, "VecEnv")
      .def(py::init<const EnvSourceOptions&, int, uint64_t, int>(), py::arg("source"), py::arg("num_envs"),
           py::arg("seed") = 0, py::arg("threads") = 0)
      .def_property_readonly("num_envs", &PyVecEnv::num_envs)
      .def_property_readonly("threads", &PyVecEnv::threads)
      .def_property_readonly("spec", &PyVecEnv::spec, py::return_value_policy::reference_internal)
      .def("reset", &PyVecEnv::reset)
      .def("step", &PyVecEnv::step, py::arg("actions"));
  m.def("_reference_rollout", &reference_rollout, py::arg("source"), py::arg("num_envs"), py::arg("seed"),
        py::arg("threads"), py::arg("actions"));
}

}  // namespace parkrl::python
