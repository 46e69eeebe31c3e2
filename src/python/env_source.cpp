#include "env_source.h"

#include "core/error.h"
#include "plan/checked_generator.h"
#include "scenario/spec_yaml.h"
#include "trainer/train_config.h"
#include "trainer/trainer.h"

namespace parkrl {

EnvSource make_env_source(const EnvSourceOptions& o) {
  if (!o.run_file.empty() && !o.checkpoint.empty()) {
    throw InputError("give at most one of run= and checkpoint= (both set the env configuration)");
  }
  EnvSource s;
  s.spec = load_scenario_spec_with(o.spec_path, o.spec_overrides, kSpecOverridesName);
  if (!o.run_file.empty()) s.config = load_train_config(o.run_file).env;
  if (!o.checkpoint.empty()) s.config = checkpoint_config(o.checkpoint).env;
  if (!o.env_overrides.empty()) read_env_config(o.env_overrides, kEnvOverridesName, &s.config);
  s.sampler = std::make_shared<GeneratorSampler>(make_generator(s.spec, o.occupancy_seed));
  return s;
}

}  // namespace parkrl
