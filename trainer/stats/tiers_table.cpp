#include "trainer/stats/tiers_table.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>

#include "core/error.h"
#include "core/text_file.h"
#include "trainer/stats/stats.h"

namespace parkrl {

namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

// Folder names under DIR/<tier>/; policy_shot is the policy with the
// Reeds-Shepp shot near the slot (eval --shot-assist), a row of its own;
// planner_free(_shot) a second, planner-free policy.
constexpr const char* kControllers[] = {"scripted", "planner", "guide", "policy", "policy_shot", "planner_free",
                                        "planner_free_shot"};
constexpr const char* kEvaluated[] = {"policy", "policy_shot", "planner_free", "planner_free_shot"};

std::string format(const char* fmt, ...) {
  char buf[512];
  va_list args;
  va_start(args, fmt);
  std::vsnprintf(buf, sizeof(buf), fmt, args);
  va_end(args);
  return buf;
}

std::optional<Json> read_json(const fs::path& file) {
  if (!fs::exists(file)) return std::nullopt;
  try {
    return Json::parse(read_text_file(file.string()));
  } catch (const Json::exception& e) {
    throw InputError(file.string() + ": not a JSON output of parkrl (" + e.what() + ")");
  }
}

// A field of an output, or InputError naming the file.
template <typename F>
auto field(const fs::path& file, F&& get) {
  try {
    return get();
  } catch (const Json::exception& e) {
    throw InputError(file.string() + ": a field is missing or of the wrong type (" + e.what() + ")");
  }
}

struct ControllerRun {
  std::string name;
  fs::path file;
  Json metrics;
};

std::string percent_with_interval(const Json& e, bool one_scene) {
  if (one_scene) return format("%.0f", 100 * e.at("value").get<double>());
  const Json& ci = e.at("ci95");
  return format("%.0f (%.0f-%.0f)", 100 * e.at("value").get<double>(), 100 * ci.at(0).get<double>(),
                100 * ci.at(1).get<double>());
}

// The collision cell; on a lot with moving traffic also how many of the
// episodes ended against a moving vehicle.
std::string collision_cell(const Json& estimates, bool one_scene) {
  std::string cell = percent_with_interval(estimates.at("collision_rate"), one_scene);
  if (estimates.contains("moving_collision_rate")) {
    cell += format(", %.0f moving", 100 * estimates.at("moving_collision_rate").at("value").get<double>());
  }
  return cell;
}

std::string number(const Json& e, const char* fmt) {
  return e.at("value").is_null() ? std::string("-") : format(fmt, e.at("value").get<double>());
}

// Every episode of the run the same problem and the same outcome: its
// per-episode records are identical.
bool episodes_identical(const Json& per_episode) {
  for (const auto& [key, values] : per_episode.items()) {
    for (const Json& v : values) {
      if (v != values.at(0)) return false;
    }
  }
  return true;
}

std::string compute_column(const TiersTableOptions& o, const std::string& tier, const std::string& controller) {
  const fs::path tier_dir = fs::path(o.dir) / tier;
  if (controller == "planner" || controller == "guide") {
    const fs::path f = tier_dir / controller / "planner.json";
    if (const auto j = read_json(f)) {
      return format("%.1f ms planning", field(f, [&] { return j->at("planning_time_ms_per_episode").get<double>(); }));
    }
  }
  if (std::find(std::begin(kEvaluated), std::end(kEvaluated), controller) != std::end(kEvaluated)) {
    const fs::path f = tier_dir / (controller + "_time.json");
    if (const auto j = read_json(f)) {
      return format("%.1f ms (eval wall)", field(f, [&] { return j->at("wall_ms_per_episode").get<double>(); }));
    }
  }
  return "-";
}

// The time to park over the episodes (the same scenarios) that both the
// planner and the policy parked, so that failures do not count; the
// interval is the normal one of the paired differences.
std::optional<std::string> time_to_park_row(const std::string& label, const ControllerRun& planner,
                                            const ControllerRun& policy, bool one_scene) {
  return field(policy.file, [&]() -> std::optional<std::string> {
    const Json& p = planner.metrics.at("per_episode");
    const Json& q = policy.metrics.at("per_episode");
    const size_t n = std::min(p.at("outcome").size(), q.at("outcome").size());
    std::vector<double> differences;
    double planner_steps = 0.0, policy_steps = 0.0;
    for (size_t i = 0; i < n; ++i) {
      if (p["outcome"][i] != "success" || q["outcome"][i] != "success") continue;
      const double a = p.at("steps").at(i).get<double>(), b = q.at("steps").at(i).get<double>();
      planner_steps += a;
      policy_steps += b;
      differences.push_back(b - a);
      if (one_scene) break;  // one problem: one pair
    }
    if (differences.empty()) return std::nullopt;
    const double k = static_cast<double>(differences.size());
    const double d = mean(differences);
    if (one_scene) {
      return format("| %s | 1 | %.0f | %.0f | %+.1f |", label.c_str(), planner_steps, policy_steps, d);
    }
    const Interval ci = normal_mean_ci(differences, 1.96);
    return format("| %s | %zu | %.0f | %.0f | %+.1f (%+.1f to %+.1f) |", label.c_str(), differences.size(),
                  planner_steps / k, policy_steps / k, d, ci.lo, ci.hi);
  });
}

std::optional<std::string> feasibility_row(const fs::path& log, const std::string& tier) {
  std::ifstream in(log);
  if (!in) return std::nullopt;
  int lines = 0, none = 0;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("seed ", 0) != 0) continue;
    ++lines;
    none += line.find(" no path ") != std::string::npos ? 1 : 0;
  }
  return format("| %s | %d | %d | %.1f %% |", tier.c_str(), lines, none, 100.0 * none / std::max(1, lines));
}

}  // namespace

std::string tiers_table_markdown(const TiersTableOptions& o) {
  std::vector<std::string> rows = {
      "| tier | controller | success % (95 % CI) | collision % | timeout % | path m | gear changes | steps | compute per episode |",
      "|---|---|---|---|---|---|---|---|---|"};
  std::vector<std::string> park = {"| tier | both parked | planner steps | policy steps | policy - planner (95 % CI, paired) |",
                                   "|---|---|---|---|---|"};
  std::vector<std::string> feasibility = {"| tier | scenarios | oracle finds no path | share |", "|---|---|---|---|"};
  for (const std::string& tier : o.tiers) {
    std::vector<ControllerRun> runs;
    for (const char* c : kControllers) {
      const fs::path f = fs::path(o.dir) / tier / c / "metrics.json";
      if (auto j = read_json(f)) runs.push_back({c, f, std::move(*j)});
    }
    bool one_scene = !runs.empty();
    for (const ControllerRun& r : runs) {
      one_scene = one_scene && field(r.file, [&] { return episodes_identical(r.metrics.at("per_episode")); });
    }
    const std::string label = one_scene ? tier + " (one scene)" : tier;
    const ControllerRun* planner = nullptr;
    const ControllerRun* policy = nullptr;
    for (const ControllerRun& r : runs) {
      if (r.name == "planner") planner = &r;
      if (r.name == "policy") policy = &r;
      rows.push_back(field(r.file, [&] {
        const Json& e = r.metrics.at("estimates");
        return format("| %s | %s | %s | %s | %s | %s | %s | %s | %s |", label.c_str(), r.name.c_str(),
                      percent_with_interval(e.at("success_rate"), one_scene).c_str(),
                      collision_cell(e, one_scene).c_str(),
                      percent_with_interval(e.at("timeout_rate"), one_scene).c_str(),
                      number(e.at("path_length_m"), "%.1f").c_str(), number(e.at("gear_changes"), "%.1f").c_str(),
                      number(e.at("steps_per_episode"), "%.0f").c_str(), compute_column(o, tier, r.name).c_str());
      }));
    }
    if (planner != nullptr && policy != nullptr) {
      if (auto row = time_to_park_row(label, *planner, *policy, one_scene)) park.push_back(*row);
    }
    if (auto row = feasibility_row(fs::path(o.dir) / tier / "oracle.log", tier)) feasibility.push_back(*row);
  }
  auto join = [](const std::vector<std::string>& lines) {
    std::string s;
    for (const std::string& l : lines) s += l + "\n";
    return s;
  };
  std::string md = format("# Tiers: scripted driver, planner, guide%s%s\n\n", o.checkpoint.empty() ? "" : ", policy",
                          o.planner_free.empty() ? "" : ", planner-free policy");
  const std::string planner_free_args =
      o.planner_free.empty() ? ""
                             : " --planner-free " + o.planner_free +
                                   (o.planner_free_flags.empty() ? "" : " --planner-free-flags \"" + o.planner_free_flags + "\"");
  md += format("`tools/benchmark_tiers.sh --episodes %d --seed %llu%s%s%s%s`: %d held-out episodes per tier and "
               "controller (the same\n",
               o.episodes, static_cast<unsigned long long>(o.seed), o.checkpoint.empty() ? "" : " --checkpoint ",
               o.checkpoint.c_str(), planner_free_args.c_str(), o.shot ? " --shot" : "", o.episodes);
  md += "scenarios for each), the strict criterion (95 % of the footprint in the slot, within 5 deg, stopped), the ODE car;\n";
  md += format("built-in controllers get %d decisions (%.0f s), the policy its training episode limit. A tier whose\n",
               o.max_steps, 0.1 * o.max_steps);
  md += "episodes are all the same problem (a fixed scene) counts as one scene, without intervals.\n\n";
  md += join(rows) + "\n";
  if (park.size() > 2) {
    md += "## Time to park\n\n"
          "Decisions (0.1 s each) to park, over the episodes that the planner and the policy both parked (the same "
          "scenarios);\nthe interval is the normal one of the paired differences.\n\n";
    md += join(park) + "\n";
  }
  if (feasibility.size() > 2) {
    md += "## Feasibility: scenarios without any collision-free path\n\n"
          "The planner as oracle (no clearance margin, the full steering range, at most 100,000 expansions) on other "
          "seeds of each tier; a spec\nwith `feasibility: {require_path: true}` rejects these when generating.\n\n";
    md += join(feasibility);
  }
  return md;
}

}  // namespace parkrl
