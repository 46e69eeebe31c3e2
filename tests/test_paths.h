// Helpers of the tests: paths of the source tree, and the message of the
// InputError a call throws.
#pragma once

#include <functional>
#include <string>

#include "core/error.h"

namespace parkrl::test {
inline std::string source_path(const std::string& rel) { return std::string(PARKRL_SOURCE_DIR) + "/" + rel; }
inline std::string lot_dir(const std::string& lot) { return source_path("sumo_net/" + lot); }
// The InputError message of `f`, or "no error".
inline std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}
}  // namespace parkrl::test
