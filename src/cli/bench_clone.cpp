#include "cli/bench_clone.h"

#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>

#include "core/error.h"
#include "plan/checked_generator.h"
#include "env/held_out_seeds.h"
#include "env/controller.h"
#include "env/parking_env.h"
#include "env/replan_teacher.h"
#include "scenario/spec_yaml.h"
#include "trainer/imitation.h"
#include "trainer/train_config.h"

namespace parkrl {

namespace {

// The policy alone (deterministic) on held-out scenarios: parked, collisions, timeouts.
void report(const ImitationRound& round, Ppo& ppo, ParkingEnv& env, const ScenarioSampler& sampler,
            const CloneBenchConfig& c) {
  std::vector<float> obs(env.spec().observation_size);
  ObservationPolicy policy([&](const float* o, float* a) { ppo.act_deterministic(o, 1, a); });
  int parked = 0, collisions = 0, timeouts = 0;
  for (int i = 0; i < c.eval_episodes; ++i) {
    const uint64_t s = eval_scenario_seed(c.seed, i);
    env.reset_to(sampler.sample(s), s, obs.data());
    const StepResult r = rollout(env, policy, obs.data());
    parked += r.info.parked ? 1 : 0;
    collisions += r.info.collision || r.info.out_of_bounds ? 1 : 0;
    timeouts += r.truncated ? 1 : 0;
  }
  const std::string stage = round.round == 0 ? "BC" : "DAgger " + std::to_string(round.round);
  std::printf("clone: %-9s held-out: parked %d/%d, collision %d, timeout %d\n", stage.c_str(), parked, c.eval_episodes,
              collisions, timeouts);
  std::fflush(stdout);
}

}  // namespace

void check_clone_flags(const CloneBenchConfig& c) {
  // The run file's bounds on the same counts (docs/input_limits.md, "Run files").
  if (c.demo_episodes < 1 || c.demo_episodes > kMaxDemoEpisodes || c.epochs < 1 || c.epochs > kMaxImitationEpochs ||
      c.dagger_rounds < 0 || c.dagger_rounds > kMaxDaggerRounds || c.dagger_episodes < 1 ||
      c.dagger_episodes > kMaxDaggerEpisodes) {
    throw InputError("bench clone: --demos must be in [1, " + std::to_string(kMaxDemoEpisodes) + "], --epochs in [1, " +
                     std::to_string(kMaxImitationEpochs) + "], --dagger in [0, " + std::to_string(kMaxDaggerRounds) +
                     "], --dagger-episodes in [1, " + std::to_string(kMaxDaggerEpisodes) + "]");
  }
  if (c.observation != "ego" && c.observation != "slot") {
    throw InputError("bench clone: --observation must be ego or slot, found '" + c.observation + "'");
  }
  if (c.replan_every < 1 || c.replan_every > kMaxReplanEvery || c.lanes < 1 || c.lanes > kMaxImitationLanes) {
    throw InputError("bench clone: --replan-every must be in [1, " + std::to_string(kMaxReplanEvery) + "], --lanes in [1, " +
                     std::to_string(kMaxImitationLanes) + "]");
  }
}

int bench_clone(const CloneBenchConfig& c) {
  // The imitation of `parkrl train` (trainer/imitation.h) on one spec.
  TrainConfig cfg;
  cfg.env.max_steps = c.max_steps;  // full control, pose reward: the default run's
  const bool slot = c.observation == "slot";
  cfg.env.observation = c.guided ? ObservationKind::kGuided : slot ? ObservationKind::kSlot : ObservationKind::kEgo;
  cfg.env.sensor = c.sensor;
  // scenarios/runs/guided.yaml's and planner_free.yaml's networks, and default.yaml's.
  cfg.ppo.hidden_units = c.guided || slot ? 256 : 128;
  cfg.imitation.teacher = c.standstill_teacher ? ImitationTeacher::kStandstill
                          : c.replan_teacher   ? ImitationTeacher::kReplan
                                               : ImitationTeacher::kAuto;
  cfg.imitation.replan_every = c.replan_every;
  cfg.imitation.lanes = c.lanes;
  cfg.threads = c.threads;
  cfg.ppo.init_log_std = -0.5;
  cfg.ppo.actor_head = c.gear_head ? ActorHead::kGear : ActorHead::kGaussian;
  cfg.ppo.gear_stand_below = cfg.env.full_stop_deadband;
  cfg.imitation.demo_episodes = c.demo_episodes;
  cfg.imitation.epochs = c.epochs;
  cfg.imitation.dagger_rounds = c.dagger_rounds;
  cfg.imitation.dagger_episodes = c.dagger_episodes;
  const ScenarioSpec spec = load_scenario_spec(c.scenario_file);
  auto curriculum = std::make_shared<const Curriculum>(single_lesson(spec));
  auto sampler = std::make_shared<GeneratorSampler>(make_generator(spec));
  ParkingEnv eval_env(cfg.env, sampler, c.seed);
  Ppo ppo(cfg.ppo, eval_env.spec().observation_size, eval_env.spec().action_size, c.seed);
  const auto t0 = std::chrono::steady_clock::now();
  std::printf("clone: %s, %s observation; the expert: %s\n", c.scenario_file.c_str(), to_string(cfg.env.observation),
              c.guided                ? "the route guide's tracker"
              : c.standstill_teacher ? "the standstill teacher"
              : c.replan_teacher     ? "the replan teacher"
                                     : "the planner driver");
  // Training draws (seed + 1) differ from the held-out evaluation seeds.
  imitate(cfg, curriculum, ppo, c.seed + 1, &std::cout,
          [&](const ImitationRound& r, Ppo& p) { report(r, p, eval_env, *sampler, c); });
  std::printf("clone: %.0f s\n", std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  return 0;
}

}  // namespace parkrl
