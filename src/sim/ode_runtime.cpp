#include "sim/ode_runtime.h"

#include <ode/ode.h>

#include <cstdarg>
#include <cstdio>
#include <mutex>
#include <stdexcept>
#include <string>

namespace parkrl {

namespace {

// Releases the thread's ODE data when the thread ends.
struct ThreadData {
  bool ready = false;
  ~ThreadData() {
    if (ready) dCleanupODEAllDataForThread();
  }
};

// ODE calls its error and debug handlers on a refused argument or a broken
// invariant, then aborts the process if they return. Throwing instead
// unwinds through ODE (C++, built with unwind tables) to parkrl's error
// path, so that staging folders are removed and the exit status is 1.
[[noreturn]] void throw_ode_error(int number, const char* format, va_list args) {
  char text[512];
  std::vsnprintf(text, sizeof(text), format, args);
  throw std::runtime_error("ODE error " + std::to_string(number) + ": " + text);
}

}  // namespace

void ensure_ode_thread() {
  static std::once_flag init_once;
  std::call_once(init_once, [] {
    if (!dInitODE2(0)) throw std::runtime_error("ODE: dInitODE2 failed");
    dSetErrorHandler(throw_ode_error);
    dSetDebugHandler(throw_ode_error);
  });
  thread_local ThreadData data;
  if (!data.ready) {
    if (!dAllocateODEDataForThread(dAllocateMaskAll)) throw std::runtime_error("ODE: no per-thread data");
    data.ready = true;
  }
}

}  // namespace parkrl
