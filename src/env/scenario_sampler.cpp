#include "env/scenario_sampler.h"

namespace parkrl {

GeneratorSampler::GeneratorSampler(std::shared_ptr<const ScenarioGenerator> generator)
    : generator_(std::move(generator)) {}

Scenario GeneratorSampler::sample(uint64_t seed) const { return generator()->generate(seed); }

int64_t GeneratorSampler::choose(uint64_t) const {
  std::lock_guard<std::mutex> lock(mutex_);
  return generation_;
}

std::string GeneratorSampler::vehicle_preset() const { return generator()->spec().vehicle; }
std::string GeneratorSampler::sensor_preset() const { return generator()->spec().sensor; }

void GeneratorSampler::set_generator(std::shared_ptr<const ScenarioGenerator> generator) {
  std::lock_guard<std::mutex> lock(mutex_);
  generator_ = std::move(generator);
  ++generation_;
}

std::shared_ptr<const ScenarioGenerator> GeneratorSampler::generator() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return generator_;
}

}  // namespace parkrl
