// ScenarioSampler: where each reset's Scenario comes from. The curriculum
// swaps the generator (or samples among levels) between episodes. Every
// method is thread-safe: many environments sample at once.
#pragma once

#include <cstdint>
#include <memory>
#include <mutex>
#include <string>

#include "scenario/generator.h"
#include "scenario/scenario.h"

namespace parkrl {

class ScenarioSampler {
 public:
  virtual ~ScenarioSampler() = default;
  // The scenario for `seed` (drawn from the environment's own RNG).
  virtual Scenario sample(uint64_t seed) const = 0;
  // sample() in two parts, so that a scenario can be made ahead of its
  // reset (VecEnv's prefetch): choose(seed) says, cheaply, which of the
  // sampler's sources its state now sends `seed` to; draw(choice, seed) is
  // that source's scenario, the costly part, a function of the two alone.
  // A scenario drawn ahead stands for sample(seed) as long as choose(seed)
  // still gives its choice. A sampler whose state never changes keeps these
  // defaults.
  virtual int64_t choose(uint64_t /*seed*/) const { return 0; }
  virtual Scenario draw(int64_t /*choice*/, uint64_t seed) const { return sample(seed); }
  // The presets the environment is built with (its observation size depends on the sensor).
  virtual std::string vehicle_preset() const = 0;
  virtual std::string sensor_preset() const = 0;
};

// Samples one generator; set_generator() swaps it (a curriculum lesson).
class GeneratorSampler : public ScenarioSampler {
 public:
  explicit GeneratorSampler(std::shared_ptr<const ScenarioGenerator> generator);
  Scenario sample(uint64_t seed) const override;
  // The generator's generation: each set_generator() starts a new one.
  int64_t choose(uint64_t seed) const override;
  std::string vehicle_preset() const override;
  std::string sensor_preset() const override;
  void set_generator(std::shared_ptr<const ScenarioGenerator> generator);
  std::shared_ptr<const ScenarioGenerator> generator() const;

 private:
  mutable std::mutex mutex_;
  std::shared_ptr<const ScenarioGenerator> generator_;
  int64_t generation_ = 0;
};

}  // namespace parkrl
