#include "trainer/curriculum.h"

#include <yaml-cpp/yaml.h>

#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/json_text.h"
#include "core/text_file.h"
#include "core/rng.h"
#include "plan/checked_generator.h"
#include "scenario/spec_yaml.h"
#include "scenario/yaml_reader.h"

namespace parkrl {

namespace {

std::string fmt(double v) {
  char b[32];
  std::snprintf(b, sizeof(b), "%.3g", v);
  return b;
}

}  // namespace

const char* to_string(LessonMeasure m) {
  switch (m) {
    case LessonMeasure::kSuccessRate: return "success_rate";
    case LessonMeasure::kReward: return "reward";
    case LessonMeasure::kProgress: return "progress";
  }
  return "?";
}
const char* to_string(CurriculumMode m) {
  switch (m) {
    case CurriculumMode::kSequential: return "sequential";
    case CurriculumMode::kSampled: return "sampled";
  }
  return "?";
}

CurriculumSpec parse_curriculum(const std::string& text, const std::string& file) {
  const YAML::Node root = parse_yaml(text, file);
  MapReader r(root, file, "");
  CurriculumSpec c;
  c.file = file;
  r.text("name", c.name);
  r.choice("mode", c.mode, {CurriculumMode::kSequential, CurriculumMode::kSampled});
  r.integer("warmup_episodes", c.warmup_episodes);
  r.number("focus_share", c.focus_share);
  r.integer("window_episodes", c.window_episodes);
  check(c.focus_share >= 0.0 && c.focus_share <= 1.0, r, "focus_share", "must be in [0, 1]");
  check_within(r, "warmup_episodes", c.warmup_episodes, 0, 1e9);
  check_within(r, "window_episodes", c.window_episodes, 1, 100000);
  const YAML::Node lessons = r.take("lessons");
  if (!lessons || !lessons.IsSequence() || lessons.size() == 0) r.fail(lessons ? lessons : root, "lessons", "must be a non-empty list");
  for (size_t i = 0; i < lessons.size(); ++i) {
    MapReader l(lessons[i], file, "lessons[" + std::to_string(i) + "]");
    LessonSpec lesson;
    l.text("name", lesson.name);
    check(!lesson.name.empty(), l, "name", "is required");
    for (const LessonSpec& other : c.lessons) check(other.name != lesson.name, l, "name", "'" + lesson.name + "' is used twice");
    std::string scenario;
    l.text("scenario", scenario);
    check(!scenario.empty(), l, "scenario", "is required (a scenario spec file)");
    const std::string spec_path =
        (std::filesystem::path(file).parent_path() / scenario).lexically_normal().string();
    const std::string spec_text = read_text_file(spec_path);
    lesson.spec = parse_scenario_spec(spec_text, spec_path);  // the spec's own errors at its own lines
    if (l.has("set")) {
      const YAML::Node set = l.take("set");
      if (!set.IsMap()) l.fail(set, "set", "must be a mapping of scenario keys to override");
      YAML::Node spec_node = merged_yaml(parse_yaml(spec_text, spec_path), set);
      spec_node["name"] = lesson.name;
      // Relative lot paths resolve against the spec file's folder. An
      // error the override brings in is the curriculum file's, at `set:`
      // (the merged text's lines are no file's).
      YAML::Emitter emitted;
      emitted << spec_node;
      try {
        lesson.spec = parse_scenario_spec(emitted.c_str(), spec_path);
      } catch (const InputError& e) {
        throw_input_error(file, set.Mark().line + 1, "lesson '" + lesson.name + "' set: " + unlocated(e.what(), spec_path));
      }
    }
    lesson.spec.name = lesson.name;
    lesson.spec.file = file + " lesson '" + lesson.name + "' (" + spec_path + ")";
    l.map("completion", [&](MapReader& m) {
      m.choice("measure", lesson.measure, {LessonMeasure::kSuccessRate, LessonMeasure::kReward, LessonMeasure::kProgress});
      m.number("threshold", lesson.threshold);
      m.integer("min_episodes", lesson.min_episodes);
      m.number("smoothing", lesson.smoothing);
      check(lesson.smoothing >= 0.0 && lesson.smoothing < 1.0, m, "smoothing", "must be in [0, 1)");
      check_within(m, "min_episodes", lesson.min_episodes, 1, 1000000);
    });
    l.number("target_success", lesson.target_success);
    check(lesson.target_success >= 0.0 && lesson.target_success <= 1.0, l, "target_success", "must be in [0, 1]");
    l.finish();
    c.lessons.push_back(std::move(lesson));
  }
  r.finish();
  return c;
}

CurriculumSpec load_curriculum(const std::string& path) { return parse_curriculum(read_text_file(path), path); }

CurriculumSpec single_lesson(const ScenarioSpec& spec) {
  CurriculumSpec c;
  c.name = spec.name;
  LessonSpec l;
  l.name = spec.name.empty() ? "scenario" : spec.name;
  l.spec = spec;
  l.spec.name = l.name;
  l.threshold = 2.0;  // never reached
  c.lessons.push_back(l);
  return c;
}

Curriculum::Curriculum(CurriculumSpec spec, uint64_t occupancy_seed) : spec_(std::move(spec)) {
  for (const LessonSpec& l : spec_.lessons) {
    generators_.push_back(make_generator(l.spec, occupancy_seed));
    if (l.spec.sensor != spec_.lessons.front().spec.sensor || l.spec.vehicle != spec_.lessons.front().spec.vehicle) {
      throw_input_error(spec_.file, 0, "lesson '" + l.name + "': every lesson needs the same vehicle and sensor as the first ('" +
                                           spec_.lessons.front().spec.vehicle + "', '" + spec_.lessons.front().spec.sensor + "')");
    }
  }
  recent_.resize(spec_.lessons.size());
}

std::string Curriculum::vehicle_preset() const { return spec_.lessons.front().spec.vehicle; }
std::string Curriculum::sensor_preset() const { return spec_.lessons.front().spec.sensor; }

int Curriculum::lesson() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return lesson_;
}

int Curriculum::level_of(const std::string& name) const {
  for (size_t i = 0; i < spec_.lessons.size(); ++i)
    if (spec_.lessons[i].name == name) return static_cast<int>(i);
  return -1;
}

std::vector<double> Curriculum::level_success() const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<double> out;
  for (const auto& r : recent_) {
    double s = 0.0;
    for (uint8_t x : r) s += x;
    out.push_back(r.empty() ? 0.0 : s / r.size());
  }
  return out;
}

int64_t Curriculum::choose(uint64_t seed) const {
  std::lock_guard<std::mutex> lock(mutex_);
  if (spec_.mode == CurriculumMode::kSequential) return lesson_;
  // The level is a function of the seed and the state: deterministic.
  Rng rng(seed ^ 0xc0ffee'd00dULL);
  const int n = static_cast<int>(spec_.lessons.size());
  int level = static_cast<int>(rng.uniform_index(n));
  if (total_episodes_ >= spec_.warmup_episodes && rng.uniform01() < spec_.focus_share) {
    double worst = -1e9;
    for (int i = 0; i < n; ++i) {
      double s = 0.0;
      for (uint8_t x : recent_[i]) s += x;
      const double rate = recent_[i].empty() ? 0.0 : s / recent_[i].size();
      const double gap = spec_.lessons[i].target_success - rate;
      if (gap > worst) {
        worst = gap;
        level = i;
      }
    }
  }
  return level;
}

Scenario Curriculum::sample(uint64_t seed) const { return draw(choose(seed), seed); }

Scenario Curriculum::sample_level(int level, uint64_t seed) const { return generators_.at(static_cast<size_t>(level))->generate(seed); }

std::string Curriculum::observe(const std::vector<EpisodeEnd>& ended, double progress) {
  std::lock_guard<std::mutex> lock(mutex_);
  std::string message;
  for (const EpisodeEnd& e : ended) {
    ++total_episodes_;
    const int level = level_of(e.level);
    if (level < 0) continue;
    recent_[level].push_back(e.success ? 1 : 0);
    if (static_cast<int>(recent_[level].size()) > spec_.window_episodes) recent_[level].pop_front();
    if (spec_.mode != CurriculumMode::kSequential || level != lesson_ || lesson_ + 1 >= static_cast<int>(spec_.lessons.size())) continue;
    const LessonSpec& l = spec_.lessons[lesson_];
    const double x = l.measure == LessonMeasure::kSuccessRate ? (e.success ? 1.0 : 0.0)
                     : l.measure == LessonMeasure::kReward    ? e.episode_return
                                                              : progress;
    smoothed_ = lesson_episodes_ == 0 ? x : l.smoothing * smoothed_ + (1.0 - l.smoothing) * x;
    ++lesson_episodes_;
    if (lesson_episodes_ >= l.min_episodes && smoothed_ >= l.threshold) {
      message = "lesson '" + l.name + "' -> '" + spec_.lessons[lesson_ + 1].name + "': smoothed " + to_string(l.measure) + " " +
                fmt(smoothed_) + " >= " + fmt(l.threshold) + " after " + std::to_string(lesson_episodes_) + " episodes";
      ++lesson_;
      lesson_episodes_ = 0;
      smoothed_ = 0.0;
    }
  }
  return message;
}

std::string Curriculum::state_json() const {
  std::lock_guard<std::mutex> lock(mutex_);
  nlohmann::json j;
  j["lesson"] = lesson_;
  j["lesson_episodes"] = lesson_episodes_;
  j["smoothed"] = smoothed_;
  j["total_episodes"] = total_episodes_;
  nlohmann::json recent = nlohmann::json::array();
  for (const auto& r : recent_) recent.push_back(std::vector<int>(r.begin(), r.end()));
  j["recent"] = recent;
  return j.dump();
}

void Curriculum::set_state_json(const std::string& text, const std::string& file) {
  std::lock_guard<std::mutex> lock(mutex_);
  try {
    const nlohmann::json j = nlohmann::json::parse(text);
    lesson_ = integer_at<int>(j, "lesson", file);
    lesson_episodes_ = integer_at<int>(j, "lesson_episodes", file);
    smoothed_ = j.at("smoothed").get<double>();
    total_episodes_ = integer_at<int64_t>(j, "total_episodes", file);
    const auto recent = j.at("recent").get<std::vector<std::vector<int>>>();
    if (recent.size() != recent_.size() || lesson_ < 0 || lesson_ >= static_cast<int>(spec_.lessons.size())) {
      throw_input_error(file, 0, "the curriculum state does not match the curriculum's " + std::to_string(recent_.size()) +
                                     " lessons");
    }
    for (size_t i = 0; i < recent.size(); ++i) recent_[i].assign(recent[i].begin(), recent[i].end());
  } catch (const nlohmann::json::exception& e) {
    throw_input_error(file, 0, std::string("curriculum state: ") + e.what());
  }
}

}  // namespace parkrl
