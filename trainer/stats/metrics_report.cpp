#include "trainer/stats/metrics_report.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>

#include "core/error.h"
#include "core/text_file.h"
#include "core/json_text.h"

namespace parkrl {

namespace {
using Json = nlohmann::ordered_json;

Json number(double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); }

Json estimate_json(const Estimate& e) { return {{"value", number(e.value)}, {"ci95", {number(e.lo), number(e.hi)}}, {"n", e.n}}; }

// The rows of both outputs, in order: key, label, estimate, scale for display, unit.
struct Row {
  const char* key;
  const char* label;
  const Estimate* est;
  double scale;
  const char* unit;
};
std::vector<Row> rows(const EvalMetrics& m) {
  std::vector<Row> r = {{"success_rate", "success", &m.success_rate, 100, "%"},
          {"collision_rate", "collision", &m.collision_rate, 100, "%"},
          {"timeout_rate", "timeout", &m.timeout_rate, 100, "%"},
          {"out_of_bounds_rate", "out of bounds", &m.out_of_bounds_rate, 100, "%"},
          {"trigger_rate", "paper's trigger touched (0.4 m)", &m.trigger_rate, 100, "%"},
          {"parked_rate", "parked (95 % inside, 5 deg, stopped)", &m.parked_rate, 100, "%"},
          {"final_distance_m", "final distance to the slot centre, all (the paper's column)", &m.final_distance_m, 1, "m"},
          {"final_distance_success_m", "final distance, successes", &m.final_distance_success_m, 1, "m"},
          {"final_heading_error_deg", "final heading error, all", &m.final_heading_error_deg, 1, "deg"},
          {"final_heading_error_success_deg", "final heading error, successes", &m.final_heading_error_success_deg, 1, "deg"},
          {"steps_per_episode", "steps per episode", &m.steps, 1, ""},
          {"time_per_episode_s", "time per episode", &m.time_s, 1, "s"},
          {"path_length_m", "path length", &m.path_length_m, 1, "m"},
          {"gear_changes", "gear changes", &m.gear_changes, 1, ""},
          {"min_clearance_m", "minimum clearance", &m.min_clearance_m, 1, "m"},
          {"return_mean", "episode return", &m.episode_return, 1, ""}};
  // Static lots keep the rows (and bytes) they always had.
  if (m.with_traffic) r.insert(r.begin() + 2, {"moving_collision_rate", "collision with moving traffic", &m.moving_collision_rate, 100, "%"});
  if (m.with_pedestrians) {
    r.insert(r.begin() + 3, {"pedestrian_collision_rate", "collision with a pedestrian", &m.pedestrian_collision_rate, 100, "%"});
  }
  return r;
}

std::string fmt(double v, double scale) {
  if (!std::isfinite(v)) return "-";
  char b[32];
  std::snprintf(b, sizeof(b), scale == 100 || std::abs(v * scale) >= 100 ? "%.1f" : "%.2f", v * scale);
  return b;
}
}  // namespace

std::string metrics_to_json(const EvalMetrics& m, const std::vector<EpisodeSummary>& eps, const MetricsContext& c) {
  Json j;
  j["format"] = "parkrl.metrics.v1";
  j["run"] = c.run;
  j["scenario_file"] = c.scenario_file;
  j["episodes"] = m.episodes;
  j["seed"] = c.seed;
  j["deterministic"] = c.deterministic;
  j["control"] = c.control;
  if (!c.settings.empty()) j["settings"] = c.settings;
  // Top-level values, each in its unit (rates in [0, 1]).
  for (const Row& r : rows(m)) j[r.key] = number(r.est->value);
  if (c.training_steps >= 0) {
    j["training"] = {{"steps", c.training_steps}, {"wall_s", c.training_wall_s}, {"imitation_wall_s", c.imitation_wall_s}};
  }
  Json ci;
  for (const Row& r : rows(m)) ci[r.key] = estimate_json(*r.est);
  j["estimates"] = std::move(ci);
  Json per = {{"outcome", Json::array()}, {"return", Json::array()}, {"steps", Json::array()},
              {"final_distance_m", Json::array()}, {"final_heading_error_deg", Json::array()},
              {"path_length_m", Json::array()}, {"gear_changes", Json::array()}, {"min_clearance_m", Json::array()}};
  for (const EpisodeSummary& e : eps) {
    per["outcome"].push_back(to_string(e.outcome));
    per["return"].push_back(e.episode_return);
    per["steps"].push_back(e.steps);
    per["final_distance_m"].push_back(e.final_position_error_m);
    per["final_heading_error_deg"].push_back(e.final_heading_error_deg);
    per["path_length_m"].push_back(e.path_length_m);
    per["gear_changes"].push_back(e.gear_changes);
    per["min_clearance_m"].push_back(number(e.min_clearance_m));
  }
  j["per_episode"] = std::move(per);
  return j.dump(1) + "\n";
}

std::string metrics_to_markdown(const EvalMetrics& m, const MetricsContext& c) {
  std::string out = "# Evaluation: " + c.run + "\n\n";
  out += "Scenario `" + c.scenario_file + "`, " + std::to_string(m.episodes) + " held-out episodes (seed " +
         std::to_string(c.seed) + "), " + (c.deterministic ? "deterministic" : "sampled") + " actions, success = " +
         (c.control == "rarlap" ? "the paper's trigger" : "parked (the strict criterion)") + ".";
  if (!c.settings.empty()) out += " Evaluated with `" + c.settings + "`.";
  if (c.training_steps >= 0) {
    char b[160];
    if (c.imitation_wall_s > 0.0) {
      std::snprintf(b, sizeof(b), " Trained by imitation for %.1f min, then %lld env steps in %.1f min.",
                    c.imitation_wall_s / 60.0, static_cast<long long>(c.training_steps), c.training_wall_s / 60.0);
    } else {
      std::snprintf(b, sizeof(b), " Trained %lld env steps in %.1f min.", static_cast<long long>(c.training_steps),
                    c.training_wall_s / 60.0);
    }
    out += b;
  }
  out += "\n\n| metric | value | 95 % CI (bootstrap) | episodes |\n|---|---|---|---|\n";
  for (const Row& r : rows(m)) {
    const std::string unit = r.unit[0] && std::isfinite(r.est->value) ? std::string(" ") + r.unit : "";
    out += std::string("| ") + r.label + " | " + fmt(r.est->value, r.scale) + unit + " | " + fmt(r.est->lo, r.scale) +
           " - " + fmt(r.est->hi, r.scale) + " | " + std::to_string(r.est->n) + " |\n";
  }
  return out;
}

MetricsFile load_metrics_file(const std::string& path) {
  const std::string text = read_text_file(path);
  MetricsFile f;
  f.path = path;
  const Json j = parse_json_text(text, path);
  try {
    if (j.value("format", "") != "parkrl.metrics.v1") {
      throw_json_value_error(j.contains("format") ? j.at("format") : j, "not a parkrl.metrics.v1 file");
    }
    f.run = j.at("run").get<std::string>();
    f.success_rate = j.at("success_rate").get<double>();
    f.collision_rate = j.at("collision_rate").get<double>();
    f.final_distance_m = j.at("final_distance_m").get<double>();
    f.steps_per_episode = j.at("steps_per_episode").get<double>();
    if (j.contains("training")) {
      f.training_steps = integer_at<int64_t>(j["training"], "steps", path);
      f.training_wall_s = j["training"].at("wall_s").get<double>();
    }
    const Json& per = j.at("per_episode");
    f.returns = per.at("return").get<std::vector<double>>();
    for (const Json& o : per.at("outcome")) f.successes.push_back(o.get<std::string>() == "success" ? 1.0 : 0.0);
    if (f.returns.empty()) throw_json_value_error(per.at("return"), "no episodes in the metrics file");
  } catch (const Json::exception& e) {
    throw_json_error(path, text, "metrics", e);
  }
  return f;
}

}  // namespace parkrl
