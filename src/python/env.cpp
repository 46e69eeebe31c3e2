// Env: one ParkingEnv for Python (Gymnasium's single-env API is assembled
// in python/parkrl/env.py). Actions arrive checked (shape, finite) by the
// Python side; observations leave as new float32 arrays.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <optional>
#include <string>
#include <vector>

#include "arrays.h"
#include "bindings.h"
#include "core/rng.h"
#include "env/parking_env.h"
#include "env_source.h"
#include "render/episode_view.h"
#include "scenario/scenario_json.h"
#include "scenario/episode_json.h"

namespace py = pybind11;

namespace parkrl::python {

namespace {

py::dict info_dict(const StepInfo& i) {
  py::dict d;
  d["success"] = i.success;
  d["collision"] = i.collision;
  d["out_of_bounds"] = i.out_of_bounds;
  d["parked"] = i.parked;
  d["trigger_touched"] = i.trigger_touched;
  d["milestone_reached"] = i.milestone_reached;
  d["position_error_m"] = i.position_error_m;
  d["heading_error_deg"] = i.heading_error_deg;
  d["episode_return"] = i.episode_return;
  d["episode_length"] = i.episode_length;
  d["scenario_seed"] = i.scenario_seed;
  d["level"] = i.level;
  return d;
}

class Env {
 public:
  Env(const EnvSourceOptions& options, uint64_t seed, bool record)
      : source_(make_env_source(options)), env_(source_.config, source_.sampler, seed) {
    env_.set_recording(record);
    obs_.resize(env_.spec().observation_size);
  }

  const EnvSpec& spec() const { return env_.spec(); }

  // seed: the env's scenario stream restarts from (seed, 0), as a new env's
  // would. scenario_seed: that scenario of the spec. scenario_json: a given
  // scenario (generate()'s dicts).
  py::array_t<float> reset(std::optional<uint64_t> seed, std::optional<uint64_t> scenario_seed,
                           const std::string& scenario_json) {
    if (seed) env_.set_rng_state(Rng::stream(*seed, 0).state());
    if (!scenario_json.empty()) {
      env_.reset_to(scenario_from_json(scenario_json, "<reset options: scenario>"), 0, obs_.data());
    } else if (scenario_seed) {
      env_.reset_to(source_.sampler->sample(*scenario_seed), *scenario_seed, obs_.data());
    } else {
      env_.reset(obs_.data());
    }
    started_ = true;
    return float_array(obs_);
  }

  py::tuple step(py::array_t<float, py::array::c_style | py::array::forcecast> action) {
    if (!started_) throw py::value_error("step() before reset()");
    if (action.size() != env_.spec().action_size) {
      throw py::value_error("the action has " + std::to_string(action.size()) + " values, the env takes " +
                            std::to_string(env_.spec().action_size));
    }
    StepResult r;
    {
      py::gil_scoped_release free;
      r = env_.step(action.data(), obs_.data());
    }
    if (r.terminated || r.truncated) started_ = false;
    return py::make_tuple(float_array(obs_), r.reward, r.terminated, r.truncated, info_dict(r.info));
  }

  // The bird's-eye frame of now: the lot, the path so far, the car and its rays.
  py::array_t<uint8_t> render(double px_per_m) const {
    EpisodeStyle style;
    style.view.px_per_m = px_per_m;
    const Episode& e = env_.episode();
    return rgb_array(draw_episode_frame(env_.world().scenario(), e, -1, style, e.spec_name));
  }

  std::string scenario_json() const { return scenario_to_json(env_.world().scenario()); }
  std::string episode_json() const { return episode_to_json(env_.episode()); }
  std::string level() const { return source_.spec.name; }

 private:
  EnvSource source_;
  ParkingEnv env_;
  std::vector<float> obs_;
  bool started_ = false;
};

}  // namespace

void bind_env(py::module_& m) {
  py::class_<EnvSourceOptions>(m, "SourceOptions", "Where an env comes from: spec file, overrides, env configuration")
      .def(py::init<>())
      .def_readwrite("spec_path", &EnvSourceOptions::spec_path)
      .def_readwrite("spec_overrides", &EnvSourceOptions::spec_overrides)
      .def_readwrite("run_file", &EnvSourceOptions::run_file)
      .def_readwrite("checkpoint", &EnvSourceOptions::checkpoint)
      .def_readwrite("env_overrides", &EnvSourceOptions::env_overrides)
      .def_readwrite("occupancy_seed", &EnvSourceOptions::occupancy_seed);
  py::class_<EnvSpec>(m, "EnvSpec")
      .def_readonly("observation_size", &EnvSpec::observation_size)
      .def_readonly("observation_low", &EnvSpec::observation_low)
      .def_readonly("observation_high", &EnvSpec::observation_high)
      .def_readonly("action_size", &EnvSpec::action_size)
      .def_readonly("action_low", &EnvSpec::action_low)
      .def_readonly("action_high", &EnvSpec::action_high)
      .def_readonly("control_period_s", &EnvSpec::control_period_s)
      .def_readonly("max_steps", &EnvSpec::max_steps);
  py::class_<Env>(m, "Env")
      .def(py::init<const EnvSourceOptions&, uint64_t, bool>(), py::arg("source"), py::arg("seed") = 0,
           py::arg("record") = false)
      .def_property_readonly("spec", &Env::spec, py::return_value_policy::reference_internal)
      .def("reset", &Env::reset, py::arg("seed") = py::none(), py::arg("scenario_seed") = py::none(),
           py::arg("scenario_json") = "")
      .def("step", &Env::step, py::arg("action"))
      .def("render", &Env::render, py::arg("px_per_m") = 16.0)
      .def("scenario_json", &Env::scenario_json)
      .def("episode_json", &Env::episode_json)
      .def_property_readonly("level", &Env::level);
}

}  // namespace parkrl::python
