// The parts of the `parkrl._core` extension module, each bound in its own
// file; module.cpp calls them in turn.
#pragma once

#include <pybind11/pybind11.h>

namespace parkrl::python {

void bind_env(pybind11::module_& m);        // Env: one ParkingEnv (env.cpp)
void bind_vec_env(pybind11::module_& m);    // VecEnv: batched numpy (vec_env.cpp)
void bind_scenarios(pybind11::module_& m);  // generate, export, plan, drawings (scenarios.cpp)
void bind_policy(pybind11::module_& m);     // trained policies (policy.cpp)

}  // namespace parkrl::python
