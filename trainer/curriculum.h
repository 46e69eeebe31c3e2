// Curricula of scenario specs (ML-Agents-style lessons, docs/peers.md), and the
// ScenarioSampler that serves them to the environments.
//   sequential: lessons in order; a lesson ends when, after min_episodes of
//     its own episodes, the smoothed measure (success_rate, reward or
//     progress) reaches its threshold. Lessons only advance.
//   sampled (HOPE): after warmup_episodes drawn uniformly over the levels,
//     a focus_share of episodes goes to the level furthest below its target
//     success rate over its last window_episodes results, the rest uniform.
// Every change is returned with its reason, for the log. sample() is
// thread-safe (many envs reset at once); observe() is called by the trainer
// between steps.
#pragma once

#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "env/scenario_sampler.h"
#include "scenario/generator.h"
#include "trainer/rl/batch_env.h"

namespace parkrl {

// What a lesson's completion threshold is compared with.
enum class LessonMeasure { kSuccessRate, kReward, kProgress };
const char* to_string(LessonMeasure m);
// Sequential lessons, or every level sampled as HOPE does.
enum class CurriculumMode { kSequential, kSampled };
const char* to_string(CurriculumMode m);

struct LessonSpec {
  std::string name;
  ScenarioSpec spec;
  LessonMeasure measure = LessonMeasure::kSuccessRate;
  double threshold = 0.8;
  int min_episodes = 100;
  double smoothing = 0.95;     // per-episode exponential smoothing of the measure
  double target_success = 0.9; // sampled mode
};

struct CurriculumSpec {
  std::string name;
  std::string file;
  CurriculumMode mode = CurriculumMode::kSequential;
  int warmup_episodes = 200;
  double focus_share = 0.5;
  int window_episodes = 250;
  std::vector<LessonSpec> lessons;
};

// Lessons name a scenario spec file (relative to the curriculum's folder)
// and may `set:` any of its keys; errors name the curriculum file and key.
CurriculumSpec parse_curriculum(const std::string& yaml_text, const std::string& file);
CurriculumSpec load_curriculum(const std::string& path);
// A curriculum of one lesson that never ends: plain training on one spec.
CurriculumSpec single_lesson(const ScenarioSpec& spec);

class Curriculum : public ScenarioSampler {
 public:
  explicit Curriculum(CurriculumSpec spec, uint64_t occupancy_seed = 1);

  Scenario sample(uint64_t seed) const override;
  // The level `seed` goes to in the curriculum's state now, and that level's scenario.
  int64_t choose(uint64_t seed) const override;
  Scenario draw(int64_t level, uint64_t seed) const override { return sample_level(static_cast<int>(level), seed); }
  // A scenario of level `level`, whatever the lesson (imitation covers every level).
  Scenario sample_level(int level, uint64_t seed) const;
  std::string vehicle_preset() const override;
  std::string sensor_preset() const override;

  // Takes the episodes that just ended; returns "" or a line saying what
  // changed and why. `progress` is the share of the step budget used.
  std::string observe(const std::vector<EpisodeEnd>& ended, double progress);
  int lesson() const;
  int levels() const { return static_cast<int>(spec_.lessons.size()); }
  const std::string& lesson_name(int i) const { return spec_.lessons[i].name; }
  // Success rate of each level over its recent window (sampled mode and logs).
  std::vector<double> level_success() const;

  // Checkpoint state as JSON text, and back.
  std::string state_json() const;
  void set_state_json(const std::string& json, const std::string& file);

 private:
  int level_of(const std::string& name) const;

  CurriculumSpec spec_;
  std::vector<std::shared_ptr<const ScenarioGenerator>> generators_;
  mutable std::mutex mutex_;
  int lesson_ = 0;
  int lesson_episodes_ = 0;
  double smoothed_ = 0.0;
  int64_t total_episodes_ = 0;
  std::vector<std::deque<uint8_t>> recent_;  // per level, last window_episodes successes
};

}  // namespace parkrl
