// Paths of the source tree and the built parkrl binary, for tests.
#pragma once

#include <string>

namespace parkrl::test {
inline std::string source_path(const std::string& rel) { return std::string(PARKRL_SOURCE_DIR) + "/" + rel; }
inline std::string lot_dir(const std::string& lot) { return source_path("sumo_net/" + lot); }
}  // namespace parkrl::test
