// Where a Python env comes from: a scenario spec file with keyword
// overrides, and an env configuration from a run file, a checkpoint's run,
// keyword overrides, or the defaults. The same readers as the CLI's, so a
// wrong key is the same located InputError. Plain C++ (no pybind11), so the
// rules are tested where the rest of parkrl is.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "env/env_config.h"
#include "env/scenario_sampler.h"
#include "scenario/spec.h"

namespace parkrl {

struct EnvSourceOptions {
  std::string spec_path;
  std::string spec_overrides;  // YAML/JSON mapping of scenario spec keys; "" for none
  std::string run_file;        // its env: block; "" for none
  std::string checkpoint;      // a run folder: its run's env: block; "" for none
  std::string env_overrides;   // YAML/JSON mapping of env: keys, applied last; "" for none
  uint64_t occupancy_seed = 1; // the generator's (make_generator): eval passes its seed
};

struct EnvSource {
  ScenarioSpec spec;
  EnvConfig config;
  std::shared_ptr<GeneratorSampler> sampler;
};

// InputError for a bad file or key, or for both a run file and a checkpoint.
EnvSource make_env_source(const EnvSourceOptions& options);

// What messages call the keyword overrides.
inline constexpr const char* kSpecOverridesName = "<keyword overrides of the scenario spec>";
inline constexpr const char* kEnvOverridesName = "<env= overrides>";

}  // namespace parkrl
