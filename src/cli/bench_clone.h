// parkrl bench clone: how far imitation of the planner gets a policy on one
// scenario spec. It runs `parkrl train`'s imitation (trainer/imitation.h:
// the expert's demonstrations cloned into a PPO policy, then DAgger rounds;
// the expert is the planner driver, the replan teacher with
// --replan-teacher or --standstill-teacher, or with --guided the env's
// route guide)
// and evaluates the policy alone on held-out scenarios with the strict
// criterion after each round. A measurement; it saves no checkpoint.
#pragma once

#include <cstdint>
#include <string>

namespace parkrl {

struct CloneBenchConfig {
  std::string scenario_file = "scenarios/default.yaml";
  int demo_episodes = 200;
  int epochs = 30;
  int dagger_rounds = 0;
  int dagger_episodes = 100;
  int eval_episodes = 100;
  uint64_t seed = 1000;  // held-out evaluation seed (parkrl eval's)
  int max_steps = 600;
  bool guided = false;  // the `guided` observation: the env's route guide is the expert
  // Otherwise: "ego" or "slot", with an optional sensor preset override.
  std::string observation = "ego";
  std::string sensor;
  bool replan_teacher = false;  // labels from a fresh plan (env/replan_teacher.h)
  bool standstill_teacher = false;  // ... made whenever the car stands
  int replan_every = 1;
  bool gear_head = false;  // ppo.actor_head: gear
  int lanes = 1;
  int threads = 1;
};

// The flags' bounds (the run file's on the same counts); throws InputError.
void check_clone_flags(const CloneBenchConfig& config);
// Runs the benchmark of flags already checked.
int bench_clone(const CloneBenchConfig& config);

}  // namespace parkrl
