// Evaluation of a trained policy on held-out scenarios: deterministic
// actions, scenario seeds from a stream training never draws from, every
// episode recorded for metrics and rendering.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <vector>

#include "env/env_config.h"
#include "env/stall_escape.h"
#include "scenario/episode.h"
#include "scenario/scenario.h"
#include "scenario/spec.h"
#include "trainer/agent.h"

namespace parkrl {

struct EvalEpisode {
  Episode episode;
  Scenario scenario;
  bool success = false;
  bool collision = false;
  bool out_of_bounds = false;
  bool timeout = false;
  int steps = 0;
  int shot_from_step = -1;  // shot_assist: the decision at which the first shot took over; -1: never
  int shots = 0;            // shot_assist: shots taken, and of them given up
  int shots_given_up = 0;
  bool shot_finished = false;  // shot_assist: a shot was driving at the end
  int stall_escapes = 0;       // stall_escape: escapes the episode ran
};

// A trained agent from a run folder's checkpoint (its configuration decides
// the networks). InputError for a missing or damaged checkpoint.
struct LoadedPolicy {
  std::filesystem::path run_dir;
  TrainConfig config;
  std::unique_ptr<Agent> agent;
  int observation_size = 0;
  int action_size = 0;
  std::string config_yaml;  // the run file the checkpoint was trained from
  std::string vehicle;  // the preset it was trained with; empty in checkpoints that predate the field
};
LoadedPolicy load_policy(const std::filesystem::path& run_dir);

struct EvalOptions {
  int episodes = 100;
  uint64_t seed = 1000;
  bool deterministic = true;  // the mean action; else sampled from the policy (seeded)
  // HOPE's hybrid (env/shot_assist.h): a Reeds-Shepp shot, once one is
  // collision-free, drives the rest (full control mode only).
  bool shot_assist = false;
  // The stall escape (env/stall_escape.h) around the policy, under the shot
  // when both are on.
  StallEscapeConfig stall_escape;
};

// Runs the episodes in the policy's env configuration; scenario seeds are
// eval_scenario_seed(seed, i) (env/held_out_seeds.h). InputError when the scenario gives
// observations of another size than the checkpoint was trained on, or
// another vehicle.
std::vector<EvalEpisode> evaluate(LoadedPolicy& policy, const ScenarioSpec& spec, const EvalOptions& options);


}  // namespace parkrl
