// Physics steps per second (Google Benchmark), one core, the bay lot with 39
// parked cars (every slot but the target), dt = 0.02 s: physics alone, with
// the paper's 10 rays, with a 64-ray lidar. Run: build/tests/bench/parkrl_bench_sim
#include <benchmark/benchmark.h>

#include "scenario/generator.h"
#include "scenario/spec_yaml.h"
#include "scenario/vehicle_presets.h"
#include "sim/bench_drive.h"
#include "test_paths.h"

namespace parkrl {
namespace {

Scenario full_bay() {
  ScenarioSpec spec = load_scenario_spec(test::source_path("scenarios/bay.yaml"));
  spec.occupancy.count = Range{39, 39};
  return ScenarioGenerator(spec).generate(1);
}

void sim(benchmark::State& state, const char* sensor) {
  const Scenario sc = full_bay();
  World world(sc, vehicle_preset(sc.vehicle.preset, "bench"));
  std::unique_ptr<RayScanner> scanner;
  if (sensor[0] != '\0') scanner = std::make_unique<RayScanner>(ray_layout_preset(sensor, "bench"));
  BenchDrive drive(&world, scanner.get());
  for (auto _ : state) drive.step();
  benchmark::DoNotOptimize(drive.checksum());
  state.counters["steps/s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["statics"] = static_cast<double>(sc.statics.size());
}
BENCHMARK_CAPTURE(sim, physics, "");
BENCHMARK_CAPTURE(sim, rarlap, "rarlap");
BENCHMARK_CAPTURE(sim, lidar64, "lidar64");

}  // namespace
}  // namespace parkrl
