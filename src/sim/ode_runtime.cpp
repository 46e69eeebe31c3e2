#include "sim/ode_runtime.h"

#include <ode/ode.h>

#include <mutex>
#include <stdexcept>

namespace parkrl {

namespace {

// Releases the thread's ODE data when the thread ends.
struct ThreadData {
  bool ready = false;
  ~ThreadData() {
    if (ready) dCleanupODEAllDataForThread();
  }
};

}  // namespace

void ensure_ode_thread() {
  static std::once_flag init_once;
  std::call_once(init_once, [] {
    if (!dInitODE2(0)) throw std::runtime_error("ODE: dInitODE2 failed");
  });
  thread_local ThreadData data;
  if (!data.ready) {
    if (!dAllocateODEDataForThread(dAllocateMaskAll)) throw std::runtime_error("ODE: no per-thread data");
    data.ready = true;
  }
}

}  // namespace parkrl
