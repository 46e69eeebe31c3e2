#include "cli/bench_plan.h"

#include <chrono>
#include <cstdio>
#include <random>

#include "core/error.h"
#include "env/planner_driver.h"
#include "plan/checked_generator.h"
#include "plan/fallback_planner.h"
#include "plan/hybrid_astar.h"
#include "scenario/spec_yaml.h"
#include "scenario/vehicle_presets.h"
#include "trainer/stats/stats.h"

namespace parkrl {

namespace {

// Nanoseconds per FootprintChecker::free on random poses of a scenario.
double check_ns(const Scenario& sc, const VehicleParams& car, double seconds) {
  const FootprintChecker checker(sc, car.length_m, car.width_m, 0.1);
  std::mt19937_64 gen(1);
  std::uniform_real_distribution<double> x(sc.bounds.min_m.x(), sc.bounds.max_m.x()), y(sc.bounds.min_m.y(), sc.bounds.max_m.y()),
      th(-kPi, kPi);
  std::vector<Pose2> poses(4096);
  for (Pose2& p : poses) p = {x(gen), y(gen), th(gen)};
  using clock = std::chrono::steady_clock;
  const auto t0 = clock::now();
  long n = 0, free = 0;
  while (std::chrono::duration<double>(clock::now() - t0).count() < seconds) {
    for (const Pose2& p : poses) free += checker.free(p) ? 1 : 0;
    n += static_cast<long>(poses.size());
  }
  const double s = std::chrono::duration<double>(clock::now() - t0).count();
  if (free < 0) std::printf(" ");  // keeps the work observable
  return 1e9 * s / static_cast<double>(n);
}

}  // namespace

int bench_plan(const std::vector<std::string>& spec_files, int episodes, double seconds) {
  std::printf("%-20s %8s %8s %10s %10s %10s %12s %12s\n", "tier", "plans", "found", "median ms", "p95 ms", "max ms",
              "expansions", "check ns");
  for (const std::string& file : spec_files) {
    const ScenarioSpec spec = load_scenario_spec(file);
    const auto generator = make_generator(spec);
    // The planner as the planner controller drives it: its searches, its fallback, no time limit.
    const PlannerDriverConfig shipped = planner_driver_config();
    FallbackPlanner planner(shipped.planner, shipped.fallback, shipped.fallback_alone_below_gap_margin_m);
    std::vector<double> ms;
    long expansions = 0;
    int found = 0;
    Scenario last;
    VehicleParams car;
    for (int i = 0; i < episodes; ++i) {
      // Seeds far from training's and from the tiers table's: held out.
      last = generator->generate(900000 + static_cast<uint64_t>(i));
      car = vehicle_preset(last.vehicle.preset, file);
      const auto t0 = std::chrono::steady_clock::now();
      planner.begin(last, car);
      const PlanResult r = planner.plan(last.start);
      ms.push_back(1e3 * std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
      expansions += r.expansions;
      found += r.found ? 1 : 0;
    }
    std::printf("%-20s %8d %7.0f%% %10.1f %10.1f %10.1f %12.0f %12.0f\n", spec.name.c_str(), episodes,
                100.0 * found / episodes, nearest_rank_quantile(ms, 0.5), nearest_rank_quantile(ms, 0.95),
                nearest_rank_quantile(ms, 1.0), static_cast<double>(expansions) / episodes, check_ns(last, car, seconds));
  }
  std::printf("(the planner controller's searches and fallback, budgets in expansions, no time limit; planning time\n"
              " includes building the grid heuristic and the collision buckets; one core)\n");
  return 0;
}

}  // namespace parkrl
