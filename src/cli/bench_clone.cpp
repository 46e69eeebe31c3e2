#include "cli/bench_clone.h"

#include <chrono>
#include <cstdio>
#include <memory>

#include "core/error.h"
#include "env/checked_generator.h"
#include "env/demonstrations.h"
#include "scenario/spec_yaml.h"
#include "trainer/evaluate.h"
#include "trainer/ppo.h"

namespace parkrl {

namespace {

constexpr double kCloneLearningRate = 1e-3;
constexpr int kEpochsPerDaggerRound = 10;

// The policy alone (deterministic) on held-out scenarios: parked, collisions, timeouts.
void report(const char* stage, Ppo& ppo, ParkingEnv& env, const ScenarioSampler& sampler, const CloneBenchConfig& c) {
  std::vector<float> obs(env.spec().observation_size), act(env.spec().action_size);
  int parked = 0, collisions = 0, timeouts = 0;
  for (int i = 0; i < c.eval_episodes; ++i) {
    const uint64_t s = eval_scenario_seed(c.seed, i);
    env.reset_to(sampler.sample(s), s, obs.data());
    StepResult r;
    while (!r.terminated && !r.truncated) {
      ppo.act_deterministic(obs.data(), 1, act.data());
      r = env.step(act.data(), obs.data());
    }
    parked += r.info.parked ? 1 : 0;
    collisions += r.info.collision || r.info.out_of_bounds ? 1 : 0;
    timeouts += r.truncated ? 1 : 0;
  }
  std::printf("clone: %-12s parked %d/%d, collision %d, timeout %d\n", stage, parked, c.eval_episodes, collisions, timeouts);
}

}  // namespace

int bench_clone(const CloneBenchConfig& c) {
  if (c.demo_episodes < 1 || c.epochs < 1 || c.dagger_rounds < 0 || c.eval_episodes < 1 || c.max_steps < 1) {
    throw InputError("bench clone: --episodes, --epochs, --eval-episodes and --max-steps must be >= 1, --dagger >= 0");
  }
  EnvConfig env_config;  // the default run's: full control, ego observation, pose reward
  env_config.max_steps = c.max_steps;
  auto sampler = std::make_shared<GeneratorSampler>(make_generator(load_scenario_spec(c.scenario_file)));
  ParkingEnv env(env_config, sampler, c.seed + 1);  // training draws: not the held-out seeds
  const auto t0 = std::chrono::steady_clock::now();
  PlannerDriver expert;
  Demonstrations data;
  collect_planner_demonstrations(env, expert, c.demo_episodes, &data);
  std::printf("clone: %d planner demonstrations on %s, %d parked, %d decisions\n", data.episodes, c.scenario_file.c_str(),
              data.kept, data.rows());
  PpoConfig pc;  // the default run's network (trainer/configs/full_ppo.yaml)
  pc.hidden_units = 128;
  pc.init_log_std = -0.5;
  Ppo ppo(pc, data.observation_size, data.action_size, c.seed);
  const double loss = ppo.behaviour_clone(data.observations.data(), data.actions.data(), data.rows(), c.epochs,
                                          kCloneLearningRate);
  std::printf("clone: behaviour cloning, %d epochs, mean squared error %.4f\n", c.epochs, loss);
  report("BC", ppo, env, *sampler, c);
  Rng mix(c.seed ^ 0xda99e4ULL);
  PlannerDriverConfig teacher;
  teacher.max_replans = 20;  // the teacher labels states far off its first plan
  for (int round = 0; round < c.dagger_rounds; ++round) {
    const double beta = round == 0 ? 0.5 : 0.0;
    const int parked = collect_dagger_labels(
        env, teacher, [&](const float* o, float* a) { ppo.act_deterministic(o, 1, a); }, c.dagger_episodes, beta, mix, &data);
    const double l = ppo.behaviour_clone(data.observations.data(), data.actions.data(), data.rows(), kEpochsPerDaggerRound,
                                         kCloneLearningRate);
    std::printf("clone: DAgger round %d (beta %.1f): rollouts parked %d/%d, %d decisions, mean squared error %.4f\n",
                round + 1, beta, parked, c.dagger_episodes, data.rows(), l);
    char stage[32];
    std::snprintf(stage, sizeof stage, "DAgger %d", round + 1);
    report(stage, ppo, env, *sampler, c);
  }
  std::printf("clone: %.0f s\n", std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  return 0;
}

}  // namespace parkrl
