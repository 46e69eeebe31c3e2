// Google Benchmark of the planner's inner loop: one footprint check in a full
// bay lot, one Reeds-Shepp distance (OMPL), one whole plan.
#include <benchmark/benchmark.h>

#include <random>

#include "plan/hybrid_astar.h"
#include "scenario/generator.h"
#include "scenario/spec_yaml.h"
#include "scenario/vehicle_presets.h"
#include "test_paths.h"

namespace parkrl {
namespace {

Scenario full_bay() {
  ScenarioSpec spec = load_scenario_spec(test::source_path("scenarios/bay_complex.yaml"));
  return ScenarioGenerator(spec).generate(3);
}

void BM_FootprintCheck(benchmark::State& state) {
  const Scenario sc = full_bay();
  const FootprintChecker checker(sc, 4.6, 1.9, 0.1);
  std::mt19937_64 gen(1);
  std::uniform_real_distribution<double> x(sc.bounds.min_m.x(), sc.bounds.max_m.x()), y(sc.bounds.min_m.y(), sc.bounds.max_m.y()),
      th(-kPi, kPi);
  std::vector<Pose2> poses(1024);
  for (Pose2& p : poses) p = {x(gen), y(gen), th(gen)};
  size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(checker.free(poses[i++ & 1023]));
}
BENCHMARK(BM_FootprintCheck);

void BM_ReedsSheppDistance(benchmark::State& state) {
  ReedsShepp rs(4.5);
  std::mt19937_64 gen(2);
  std::uniform_real_distribution<double> xy(-15, 15), th(-kPi, kPi);
  std::vector<Pose2> poses(1024);
  for (Pose2& p : poses) p = {xy(gen), xy(gen), th(gen)};
  size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(rs.distance_m(poses[i & 1023], poses[(i + 1) & 1023]));
    ++i;
  }
}
BENCHMARK(BM_ReedsSheppDistance);

void BM_PlanBayComplex(benchmark::State& state) {
  const Scenario sc = full_bay();
  const VehicleParams car = vehicle_preset("passenger", "bench");
  for (auto _ : state) {
    const HybridAStar planner(sc, car);
    benchmark::DoNotOptimize(planner.plan(sc.start).found);
  }
}
BENCHMARK(BM_PlanBayComplex)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace parkrl
