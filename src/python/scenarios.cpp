// Scenarios from Python: generation from a spec, export to SUMO files, the
// Hybrid A* planner, bird's-eye drawings and the held-out seeds. Scenarios
// cross as scenario JSON text (scenario/scenario_json.h), which the Python
// side turns into dicts.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <optional>
#include <string>
#include <vector>

#include "arrays.h"
#include "bindings.h"
#include "core/error.h"
#include "env/held_out_seeds.h"
#include "env_source.h"
#include "plan/checked_generator.h"
#include "plan/hybrid_astar.h"
#include "render/episode_view.h"
#include "scenario/episode_json.h"
#include "scenario/scenario_export.h"
#include "scenario/scenario_json.h"
#include "scenario/vehicle_presets.h"
#include "scenario/spec_yaml.h"

namespace py = pybind11;

namespace parkrl::python {

namespace {

constexpr const char* kScenarioArg = "<scenario argument>";

std::vector<std::string> generate(const EnvSourceOptions& o, uint64_t seed, int count) {
  if (count < 1 || count > kMaxGeneratedScenarios) {  // as `parkrl generate --count`
    throw InputError("count must be in [1, " + std::to_string(kMaxGeneratedScenarios) + "], found " + std::to_string(count));
  }
  const auto generator = make_generator(load_scenario_spec_with(o.spec_path, o.spec_overrides, kSpecOverridesName),
                                        o.occupancy_seed);
  std::vector<std::string> out;
  for (int i = 0; i < count; ++i) out.push_back(scenario_to_json(generator->generate(generated_scenario_seed(seed, i))));
  return out;
}

py::dict export_sumo(const std::string& scenario_json, const std::string& dir, const std::string& stem) {
  const SumoFiles f = export_scenario_to_sumo(scenario_from_json(scenario_json, kScenarioArg), dir, stem);
  py::dict d;
  d["net"] = f.net;
  d["additional"] = f.additional;
  d["routes"] = f.routes;
  d["config"] = f.config;
  return d;
}

// The feasibility oracle's planner (a count, not a time, decides: the same
// scenario gives the same path); the expansion limit and the clearance the
// caller gives are bounded as `parkrl plan`'s flags are.
py::dict plan(const std::string& scenario_json, std::optional<int> max_expansions, std::optional<double> margin_m) {
  PlannerConfig config = oracle_planner_config(FeasibilitySpec{});
  if (max_expansions) {
    if (*max_expansions < 1 || *max_expansions > 10'000'000) {
      throw InputError("max_expansions must be in [1, 10000000], found " + std::to_string(*max_expansions));
    }
    config.max_expansions = *max_expansions;
  }
  if (margin_m) {
    if (!(*margin_m >= 0.0 && *margin_m <= 0.5)) throw InputError("margin_m must be in [0, 0.5], found " + std::to_string(*margin_m));
    config.margin_m = *margin_m;
    config.slot_margin_m = std::min(config.slot_margin_m, *margin_m);
  }
  const Scenario sc = scenario_from_json(scenario_json, kScenarioArg);
  PlanResult r;
  {
    py::gil_scoped_release free;
    r = HybridAStar(sc, vehicle_preset(sc.vehicle.preset, kScenarioArg), config).plan(sc.start);
  }
  const py::ssize_t n = static_cast<py::ssize_t>(r.path.poses.size());
  py::array_t<double> poses({n, static_cast<py::ssize_t>(3)});
  py::array_t<int8_t> gears(n);
  for (py::ssize_t i = 0; i < n; ++i) {
    const GearPose& g = r.path.poses[static_cast<size_t>(i)];
    poses.mutable_at(i, 0) = g.pose.x_m;
    poses.mutable_at(i, 1) = g.pose.y_m;
    poses.mutable_at(i, 2) = g.pose.heading_rad;
    gears.mutable_at(i) = static_cast<int8_t>(g.gear);
  }
  py::dict d;
  d["found"] = r.found;
  d["poses"] = poses;
  d["gears"] = gears;
  d["length_m"] = r.path.length_m;
  d["cusps"] = r.path.cusps;
  d["expansions"] = r.expansions;
  d["why_not"] = r.why_not;
  return d;
}

py::array_t<uint8_t> draw(const std::string& scenario_json, const std::string& episode_json, double px_per_m,
                          const std::string& caption) {
  const Scenario sc = scenario_from_json(scenario_json, kScenarioArg);
  EpisodeStyle style;
  style.view.px_per_m = px_per_m;
  if (episode_json.empty()) return rgb_array(draw_scenario(sc, style.view, caption));
  return rgb_array(draw_episode(sc, episode_from_json(episode_json, "<episode argument>"), style, caption));
}

}  // namespace

void bind_scenarios(py::module_& m) {
  m.def("generate", &generate, py::arg("source"), py::arg("seed"), py::arg("count"));
  m.def("export_sumo", &export_sumo, py::arg("scenario_json"), py::arg("dir"), py::arg("stem"));
  m.def("plan", &plan, py::arg("scenario_json"), py::arg("max_expansions") = py::none(), py::arg("margin_m") = py::none());
  m.def("draw", &draw, py::arg("scenario_json"), py::arg("episode_json") = "", py::arg("px_per_m") = 16.0,
        py::arg("caption") = "");
  m.def("eval_scenario_seed", &eval_scenario_seed, py::arg("seed"), py::arg("episode"));
}

}  // namespace parkrl::python
