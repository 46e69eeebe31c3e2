// Trained policies from Python: a run folder's checkpoint (as `parkrl eval`
// loads it) as a callable from an observation batch to an action batch, the
// deterministic actions eval takes.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <string>

#include "bindings.h"
#include "trainer/evaluate.h"
#include "trainer/export/onnx_export.h"

namespace py = pybind11;

namespace parkrl::python {

namespace {

class Policy {
 public:
  explicit Policy(const std::string& run_dir) : policy_(load_policy(run_dir)) {}

  // observations: (n, observation_size) float32 -> (n, action_size).
  py::array_t<float> act(py::array_t<float, py::array::c_style | py::array::forcecast> obs) {
    if (obs.ndim() != 2 || obs.shape(1) != policy_.observation_size) {
      throw py::value_error("observations must have shape (n, " + std::to_string(policy_.observation_size) + ")");
    }
    const int n = static_cast<int>(obs.shape(0));
    py::array_t<float> actions({static_cast<py::ssize_t>(n), static_cast<py::ssize_t>(policy_.action_size)});
    if (n > 0) policy_.agent->act_deterministic(obs.data(), n, actions.mutable_data());
    return actions;
  }

  void export_onnx(const std::string& path) { parkrl::export_onnx(policy_, path); }

  int observation_size() const { return policy_.observation_size; }
  int action_size() const { return policy_.action_size; }
  const std::string& config_yaml() const { return policy_.config_yaml; }
  const std::string& vehicle() const { return policy_.vehicle; }
  std::string algo() const { return to_string(policy_.config.algo); }

 private:
  LoadedPolicy policy_;
};

}  // namespace

void bind_policy(py::module_& m) {
  py::class_<Policy>(m, "Policy")
      .def(py::init<const std::string&>(), py::arg("run_dir"))
      .def("act", &Policy::act, py::arg("observations"))
      .def("export_onnx", &Policy::export_onnx, py::arg("path"))
      .def_property_readonly("observation_size", &Policy::observation_size)
      .def_property_readonly("action_size", &Policy::action_size)
      .def_property_readonly("config_yaml", &Policy::config_yaml)
      .def_property_readonly("vehicle", &Policy::vehicle)
      .def_property_readonly("algo", &Policy::algo);
}

}  // namespace parkrl::python
