// ODE's process and thread set-up: dInitODE2 once per process, and ODE's
// per-thread data for every thread that touches a World (the VecEnv's pool).
// Thread-safe; cheap after the first call on a thread. ODE's errors (a
// refused argument) become std::runtime_error instead of an abort.
#pragma once

namespace parkrl {

void ensure_ode_thread();

}  // namespace parkrl
