// VecEnv steps per second (Google Benchmark): 16 envs, the paper's rays, the
// bay lot, random actions, auto-resets included, control period 0.1 s; on 1
// and 2 threads. Run: build/tests/bench/parkrl_bench_env
#include <benchmark/benchmark.h>

#include "core/rng.h"
#include "env/vec_env.h"
#include "scenario/spec_yaml.h"
#include "test_paths.h"

namespace parkrl {
namespace {

void vec_env(benchmark::State& state) {
  auto sampler = std::make_shared<GeneratorSampler>(
      std::make_shared<const ScenarioGenerator>(load_scenario_spec(test::source_path("scenarios/bay.yaml"))));
  VecEnv vec(EnvConfig{}, sampler, 16, 1, static_cast<int>(state.range(0)));
  std::vector<float> actions(vec.num_envs() * vec.spec().action_size);
  Rng rng(7);
  vec.reset();
  for (auto _ : state) {
    for (float& a : actions) a = static_cast<float>(rng.uniform(-1.0, 1.0));
    vec.step(actions.data());
  }
  const double steps = static_cast<double>(state.iterations()) * vec.num_envs();
  state.counters["steps/s"] = benchmark::Counter(steps, benchmark::Counter::kIsRate);
  state.counters["sim-s/s"] = benchmark::Counter(steps * vec.spec().control_period_s, benchmark::Counter::kIsRate);
}
BENCHMARK(vec_env)->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace parkrl
