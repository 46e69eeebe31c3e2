// Scenarios per second (Google Benchmark): random and SUMO occupancy.
// Run: build/tests/bench/parkrl_bench_generate
#include <benchmark/benchmark.h>

#include "scenario/generator.h"
#include "scenario/spec_yaml.h"
#include "test_paths.h"

namespace parkrl {
namespace {

void generate(benchmark::State& state, const char* spec_name) {
  const ScenarioGenerator gen(load_scenario_spec(test::source_path(std::string("scenarios/") + spec_name + ".yaml")));
  uint64_t seed = 0;
  for (auto _ : state) benchmark::DoNotOptimize(gen.generate(seed++));
  state.counters["scenarios/s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK_CAPTURE(generate, bay_random, "bay");
BENCHMARK_CAPTURE(generate, bay_sumo, "bay_sumo");
BENCHMARK_CAPTURE(generate, rarlap, "rarlap");

}  // namespace
}  // namespace parkrl
