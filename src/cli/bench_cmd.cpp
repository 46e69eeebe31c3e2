// parkrl bench generate: scenarios per second, one core.
#include <CLI/CLI.hpp>

#include <chrono>
#include <iostream>
#include <memory>

#include "cli/commands.h"
#include "core/error.h"
#include "scenario/generator.h"
#include "scenario/spec_yaml.h"

namespace parkrl {

namespace {

struct BenchConfig {
  std::string what = "generate";
  std::string scenario_file = "scenarios/bay.yaml";
  double seconds = 2.0;
};

// Generates for about `seconds` and returns scenarios per second.
double scenarios_per_second(const ScenarioGenerator& gen, double seconds) {
  using clock = std::chrono::steady_clock;
  const auto t0 = clock::now();
  uint64_t n = 0;
  double checksum = 0.0;
  while (std::chrono::duration<double>(clock::now() - t0).count() < seconds) {
    for (int k = 0; k < 64; ++k) checksum += gen.generate(n++).start.x_m;
  }
  const double s = std::chrono::duration<double>(clock::now() - t0).count();
  if (checksum == 0.123456) std::cerr << "";  // keeps the work observable
  return static_cast<double>(n) / s;
}

int run_bench(const BenchConfig& cfg) {
  if (cfg.what != "generate") throw InputError("bench: unknown benchmark '" + cfg.what + "' (known: generate)");
  ScenarioSpec spec = load_scenario_spec(cfg.scenario_file);
  spec.occupancy.source = OccupancySource::kRandom;
  const ScenarioGenerator random_gen(spec);
  std::cout << "generate(random): " << static_cast<long>(scenarios_per_second(random_gen, cfg.seconds)) << " scenarios/s\n";
  spec.occupancy.source = OccupancySource::kSumo;
  const auto t0 = std::chrono::steady_clock::now();
  const ScenarioGenerator sumo_gen(spec);
  const double sumo_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::cout << "generate(sumo) setup: " << sumo_s << " s for " << sumo_gen.sumo_snapshots().size() << " SUMO snapshots\n";
  std::cout << "generate(sumo): " << static_cast<long>(scenarios_per_second(sumo_gen, cfg.seconds)) << " scenarios/s\n";
  return 0;
}

}  // namespace

CommandRun add_bench_command(CLI::App& app) {
  auto cfg = std::make_shared<BenchConfig>();
  app.add_option("what", cfg->what, "benchmark: generate")->capture_default_str();
  app.add_option("--scenario", cfg->scenario_file, "scenario spec (YAML)")->capture_default_str();
  app.add_option("--seconds", cfg->seconds, "time per case")->capture_default_str();
  return [cfg] { return run_bench(*cfg); };
}

}  // namespace parkrl
