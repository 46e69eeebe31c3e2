// Helpers of the tests: paths of the source tree, a fresh temporary folder
// per test, and the message of the InputError a call throws.
#pragma once

#include <unistd.h>

#include <filesystem>
#include <functional>
#include <string>

#include "core/error.h"

namespace parkrl::test {
inline std::string source_path(const std::string& rel) { return std::string(PARKRL_SOURCE_DIR) + "/" + rel; }
inline std::string lot_dir(const std::string& lot) { return source_path("sumo_net/" + lot); }
// An empty folder of its own for the calling test (named after `name` and
// the process, so that parallel ctest runs do not share it).
inline std::filesystem::path temp_dir(const std::string& name) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("parkrl_test_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}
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
