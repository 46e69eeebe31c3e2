// ScenarioSampler: where each reset's Scenario comes from. The curriculum
// swaps the generator (or samples among levels) between episodes. Every
// method is thread-safe: many environments sample at once.
#pragma once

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
  // The presets the environment is built with (its observation size depends on the sensor).
  virtual std::string vehicle_preset() const = 0;
  virtual std::string sensor_preset() const = 0;
};

// Samples one generator; set_generator() swaps it (a curriculum lesson).
class GeneratorSampler : public ScenarioSampler {
 public:
  explicit GeneratorSampler(std::shared_ptr<const ScenarioGenerator> generator);
  Scenario sample(uint64_t seed) const override;
  std::string vehicle_preset() const override;
  std::string sensor_preset() const override;
  void set_generator(std::shared_ptr<const ScenarioGenerator> generator);
  std::shared_ptr<const ScenarioGenerator> generator() const;

 private:
  mutable std::mutex mutex_;
  std::shared_ptr<const ScenarioGenerator> generator_;
};

}  // namespace parkrl
