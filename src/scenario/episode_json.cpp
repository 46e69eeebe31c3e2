#include "scenario/episode_json.h"

#include <nlohmann/json.hpp>

#include <sstream>

#include "core/error.h"
#include "core/json_text.h"

namespace parkrl {

const char* to_string(EpisodeOutcome v) {
  switch (v) {
    case EpisodeOutcome::kRunning: return "running";
    case EpisodeOutcome::kSuccess: return "success";
    case EpisodeOutcome::kCollision: return "collision";
    case EpisodeOutcome::kOutOfBounds: return "out_of_bounds";
    case EpisodeOutcome::kTimeout: return "timeout";
  }
  return "?";
}

namespace {
using Json = nlohmann::ordered_json;

EpisodeOutcome outcome_from(const Json& value) {
  const std::string s = value.get<std::string>();
  for (EpisodeOutcome v : {EpisodeOutcome::kRunning, EpisodeOutcome::kSuccess, EpisodeOutcome::kCollision,
                           EpisodeOutcome::kOutOfBounds, EpisodeOutcome::kTimeout}) {
    if (s == to_string(v)) return v;
  }
  throw_json_value_error(value, "unknown episode outcome '" + s + "'");
}
}  // namespace

std::string episode_to_json(const Episode& e) {
  Json j;
  j["format"] = "parkrl.episode.v1";
  j["scenario_seed"] = e.scenario_seed;
  j["spec_name"] = e.spec_name;
  j["outcome"] = to_string(e.outcome);
  j["return"] = e.episode_return;
  j["final_position_error_m"] = e.final_position_error_m;
  j["final_heading_error_deg"] = e.final_heading_error_deg;
  j["parked"] = e.parked;
  j["trigger_touched"] = e.trigger_touched;
  j["milestone_reached"] = e.milestone_reached;
  if (e.with_traffic) j["traffic"] = {{"collision_moving", e.collision_moving}};  // absent for a static lot
  if (e.with_pedestrians) j["traffic"]["collision_pedestrian"] = e.collision_pedestrian;  // absent without pedestrians
  Json steps = Json::array();
  for (const EpisodeStep& s : e.steps) {
    steps.push_back({{"t", s.time_s},
                     {"x", s.pose.x_m},
                     {"y", s.pose.y_m},
                     {"heading", s.pose.heading_rad},
                     {"speed", s.speed_m_s},
                     {"steer", s.steer_rad},
                     {"gear", s.gear},
                     {"action", s.action},
                     {"reward", s.reward},
                     {"min_range", s.min_range_m},
                     {"clearance", s.clearance_m},
                     {"ranges", s.ranges_m}});
    if (!s.traffic_track_s.empty()) steps.back()["traffic_track_s"] = s.traffic_track_s;
  }
  Json rays = Json::array();
  for (const RaySpec& r : e.rays.rays) rays.push_back({r.x_m, r.y_m, r.angle_rad});
  j["rays"] = {{"name", e.rays.name}, {"max_range_m", e.rays.max_range_m}, {"origin_x_y_angle_rad", rays}};
  j["steps"] = std::move(steps);
  return j.dump(1) + "\n";
}

Episode episode_from_json(const std::string& text, const std::string& file) {
  const Json j = parse_json_text(text, file);
  try {
    if (j.at("format").get<std::string>() != "parkrl.episode.v1") {
      throw_json_value_error(j.at("format"), "not a parkrl.episode.v1 file (format '" + j.at("format").get<std::string>() + "')");
    }
    Episode e;
    e.scenario_seed = integer_at<uint64_t>(j, "scenario_seed", file);
    e.spec_name = j.at("spec_name").get<std::string>();
    e.outcome = outcome_from(j.at("outcome"));
    e.episode_return = j.at("return").get<double>();
    e.final_position_error_m = j.at("final_position_error_m").get<double>();
    e.final_heading_error_deg = j.at("final_heading_error_deg").get<double>();
    e.parked = j.at("parked").get<bool>();
    e.trigger_touched = j.at("trigger_touched").get<bool>();
    e.milestone_reached = j.at("milestone_reached").get<bool>();
    if (j.contains("traffic")) {
      e.with_traffic = true;
      e.collision_moving = j.at("traffic").at("collision_moving").get<bool>();
      if (j.at("traffic").contains("collision_pedestrian")) {
        e.with_pedestrians = true;
        e.collision_pedestrian = j.at("traffic").at("collision_pedestrian").get<bool>();
      }
    }
    // "rays", "clearance" and "ranges" came after the first episodes were
    // written; files without them still read.
    if (j.contains("rays")) {
      const Json& r = j.at("rays");
      e.rays.name = r.at("name").get<std::string>();
      e.rays.max_range_m = r.at("max_range_m").get<double>();
      for (const Json& ray : r.at("origin_x_y_angle_rad")) {
        e.rays.rays.push_back({ray.at(0).get<double>(), ray.at(1).get<double>(), ray.at(2).get<double>()});
      }
    }
    for (const Json& s : j.at("steps")) {
      EpisodeStep step;
      step.time_s = s.at("t").get<double>();
      step.pose = {s.at("x").get<double>(), s.at("y").get<double>(), s.at("heading").get<double>()};
      step.speed_m_s = s.at("speed").get<double>();
      step.steer_rad = s.at("steer").get<double>();
      step.gear = integer_at<int>(s, "gear", file);
      step.action = s.at("action").get<std::vector<double>>();
      step.reward = s.at("reward").get<double>();
      step.min_range_m = s.at("min_range").get<double>();
      step.clearance_m = s.value("clearance", 0.0);
      if (s.contains("ranges")) step.ranges_m = s.at("ranges").get<std::vector<double>>();
      if (s.contains("traffic_track_s")) step.traffic_track_s = s.at("traffic_track_s").get<std::vector<double>>();
      e.steps.push_back(std::move(step));
    }
    if (e.steps.empty()) throw_json_value_error(j.at("steps"), "the episode has no steps");
    return e;
  } catch (const Json::exception& err) {
    throw_json_error(file, text, "episode", err);
  }
}

std::string episode_to_csv(const Episode& e) {
  std::ostringstream out;
  out.precision(9);
  const size_t actions = e.steps.empty() ? 0 : e.steps.back().action.size();
  out << "time_s,x_m,y_m,heading_rad,speed_m_s,steer_rad,gear,reward,min_range_m,clearance_m";
  for (size_t a = 0; a < actions; ++a) out << ",a" << a;
  out << "\n";
  for (const EpisodeStep& s : e.steps) {
    out << s.time_s << ',' << s.pose.x_m << ',' << s.pose.y_m << ',' << s.pose.heading_rad << ',' << s.speed_m_s
        << ',' << s.steer_rad << ',' << s.gear << ',' << s.reward << ',' << s.min_range_m
        << ',' << s.clearance_m;
    for (size_t a = 0; a < actions; ++a) out << ',' << (a < s.action.size() ? s.action[a] : 0.0);
    out << "\n";
  }
  return out.str();
}

}  // namespace parkrl
