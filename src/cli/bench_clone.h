// parkrl bench clone: how far imitation of the planner gets a policy. It
// collects the planner driver's demonstrations on a scenario spec, clones
// them into a PPO policy (behaviour cloning), optionally runs DAgger rounds,
// and evaluates the policy alone on held-out scenarios with the strict
// criterion after each stage. A measurement; it saves no checkpoint.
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
};

int bench_clone(const CloneBenchConfig& config);

}  // namespace parkrl
