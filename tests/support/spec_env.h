// A ParkingEnv on one of the shipped scenario specs, for the env tests: the
// observation layout, the step limit and the env's seed; the rest defaults.
#pragma once

#include <memory>
#include <string>

#include "plan/checked_generator.h"
#include "env/parking_env.h"
#include "scenario/spec_yaml.h"
#include "test_paths.h"

namespace parkrl::test {

// The env of `cfg` on the spec.
inline std::unique_ptr<ParkingEnv> spec_env(const EnvConfig& cfg, const std::string& spec_file, uint64_t seed) {
  auto sampler = std::make_shared<GeneratorSampler>(make_generator(load_scenario_spec(source_path(spec_file))));
  return std::make_unique<ParkingEnv>(cfg, sampler, seed);
}

inline std::unique_ptr<ParkingEnv> spec_env(ObservationKind observation, const std::string& spec_file, int max_steps,
                                            uint64_t seed) {
  EnvConfig cfg;
  cfg.observation = observation;
  cfg.max_steps = max_steps;
  return spec_env(cfg, spec_file, seed);
}

}  // namespace parkrl::test
