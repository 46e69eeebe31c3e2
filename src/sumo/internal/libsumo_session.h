// One libsumo simulation at a time: libsumo is one global simulation per
// process, so every run holds this mutex (thread-safe, not parallel), and a
// session closes the simulation on every exit path. Internal to src/sumo;
// include only from .cpp files that include <libsumo/libsumo.h>.
#pragma once

#include <iostream>
#include <mutex>
#include <string>
#include <vector>

namespace parkrl::sumo_run {

inline std::mutex& libsumo_mutex() {
  static std::mutex m;
  return m;
}

// Also gives std::cout back its formatting: SUMO sets a fixed precision on
// it (measured: parkrl's own prints after a run came out as "0.10").
struct Session {
  explicit Session(const std::vector<std::string>& cmd) : cout_format_(nullptr) {
    cout_format_.copyfmt(std::cout);
    libsumo::Simulation::start(cmd);
  }
  ~Session() {
    try {
      libsumo::Simulation::close();
    } catch (...) {
    }
    std::cout.copyfmt(cout_format_);
  }
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;

 private:
  std::ios cout_format_;
};

// SUMO's command line for a lot's own files, quiet and offline, with the
// step length and the seed (SUMO wants it below 2^31).
inline std::vector<std::string> command(const std::string& net_file, const std::string& additional_file,
                                        double step_length_s, uint64_t seed) {
  return {"sumo",          "-n",     net_file,                              "-a",
          additional_file, "--no-step-log", "--no-warnings",                "--seed",
          std::to_string(seed % 2147483647), "--step-length", std::to_string(step_length_s), "--xml-validation",
          "never"};
}

}  // namespace parkrl::sumo_run
