// Imitation before PPO, small: the guide's expert is cloned on a curriculum
// level, DAgger adds the learner's states, PPO's noise is set afterwards,
// the same seed gives the same weights; configuration errors are located.
#include "trainer/imitation.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "env/parking_env.h"
#include "scenario/spec_yaml.h"
#include "test_paths.h"

namespace parkrl {
namespace {

TrainConfig tiny_imitation_config() {
  TrainConfig cfg;
  cfg.env.observation = ObservationKind::kGuided;
  cfg.env.max_steps = 400;
  cfg.ppo.hidden_units = 16;
  cfg.imitation.demo_episodes = 2;
  cfg.imitation.epochs = 3;
  cfg.imitation.dagger_rounds = 1;
  cfg.imitation.dagger_episodes = 1;
  cfg.imitation.dagger_epochs = 2;
  cfg.imitation.log_std_after = -1.5;
  return cfg;
}

std::vector<float> imitated_weights(const TrainConfig& cfg, std::vector<ImitationRound>* rounds) {
  auto curriculum =
      std::make_shared<Curriculum>(single_lesson(load_scenario_spec(test::source_path("scenarios/bay_easy.yaml"))), 1);
  const int obs_size = ParkingEnv(cfg.env, curriculum, 1).spec().observation_size;
  Ppo ppo(cfg.ppo, obs_size, 2, 7);
  *rounds = imitate(cfg, curriculum, ppo, 11, nullptr);
  return {ppo.params().begin(), ppo.params().end()};
}

TEST(Imitation, ClonesTheGuideThenAddsTheLearnersStates) {
  const TrainConfig cfg = tiny_imitation_config();
  std::vector<ImitationRound> rounds;
  const std::vector<float> w = imitated_weights(cfg, &rounds);
  ASSERT_EQ(rounds.size(), 2u);
  EXPECT_EQ(rounds[0].round, 0);
  EXPECT_EQ(rounds[0].episodes, 2);
  EXPECT_EQ(rounds[0].parked, 2) << "the guide parks in an empty lot";
  EXPECT_GT(rounds[0].decisions, 50);
  EXPECT_EQ(rounds[1].round, 1);
  EXPECT_GT(rounds[1].decisions, rounds[0].decisions) << "DAgger adds every state the learner visits";
  for (const ImitationRound& r : rounds) EXPECT_TRUE(std::isfinite(r.mse));
  Ppo shape(cfg.ppo, 48, 2, 7);  // 48: the guided layout with 10 rays and 2 actions
  ASSERT_EQ(w.size(), shape.params().size());
  for (int k = shape.log_std_offset(); k < shape.critic_offset(); ++k) EXPECT_EQ(w[k], -1.5f);
  std::vector<ImitationRound> again;
  EXPECT_EQ(imitated_weights(cfg, &again), w) << "same seed, same weights";
}

// The planner-free setting: the slot observation, labels from a fresh plan
// at every labelled state, episodes over lanes. The data, and so the
// weights, do not depend on the thread count.
TEST(Imitation, TheReplanTeacherOverLanesGivesTheSameWeightsOnAnyThreadCount) {
  TrainConfig cfg = tiny_imitation_config();
  cfg.env.observation = ObservationKind::kSlot;
  cfg.imitation.teacher = ImitationTeacher::kReplan;
  cfg.imitation.replan_every = 2;
  cfg.imitation.lanes = 2;
  cfg.imitation.dagger_episodes = 2;
  cfg.threads = 1;
  std::vector<ImitationRound> rounds;
  const std::vector<float> w = imitated_weights(cfg, &rounds);
  ASSERT_EQ(rounds.size(), 2u);
  EXPECT_EQ(rounds[0].parked, 2) << "the replan teacher parks in an empty lot";
  EXPECT_GT(rounds[0].decisions, 25) << "every second decision is a label";
  EXPECT_GT(rounds[1].decisions, rounds[0].decisions);
  cfg.threads = 2;
  std::vector<ImitationRound> again;
  EXPECT_EQ(imitated_weights(cfg, &again), w) << "two threads, the same weights";
  ASSERT_EQ(again.size(), 2u);
  EXPECT_EQ(again[1].decisions, rounds[1].decisions);
}

TEST(Imitation, TheLogRoundTripsAndADamagedOneIsLocated) {
  const std::filesystem::path dir = test::temp_dir("imitation_log");
  const std::string file = (dir / "imitation.csv").string();
  std::vector<ImitationRound> rounds(2);
  rounds[0] = {0, 40, 39, 8000, 0.0061, 38.5};
  rounds[1] = {1, 20, 17, 12000, 0.0055, 12.25};
  write_imitation_log(file, rounds);
  const std::vector<ImitationRound> back = read_imitation_log(file);
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back[1].round, 1);
  EXPECT_EQ(back[1].parked, 17);
  EXPECT_EQ(back[1].decisions, 12000);
  EXPECT_NEAR(back[1].mse, 0.0055, 1e-12);
  EXPECT_NEAR(back[1].wall_s, 12.25, 1e-12);
  {
    std::ofstream out(file, std::ios::app);
    out << "2,20,x,1,0.1,3\n";
  }
  EXPECT_EQ(test::message_of([&] { read_imitation_log(file); }),
            file + ":4: expected six values round,episodes,parked,decisions,mse,wall_s, found '2,20,x,1,0.1,3'");
}

TEST(Imitation, ConfigurationErrorsNameTheKey) {
  const std::string base = "scenario: a.yaml\nalgo: sac\nenv: {control: full}\n";
  EXPECT_EQ(test::message_of([&] { parse_train_config(base + "imitation: {demo_episodes: 5}\n", "run.yaml"); }),
            "run.yaml:4: key 'imitation.demo_episodes': imitation trains a PPO policy (algo: ppo)");
  EXPECT_EQ(test::message_of([] { parse_train_config("scenario: a.yaml\nimitation: {dagger_epochs: 0}\n", "run.yaml"); }),
            "run.yaml:2: key 'imitation.dagger_epochs': must be in [1, 1000] (docs/input_limits.md), found 0");
  EXPECT_EQ(test::message_of([] { parse_train_config("scenario: a.yaml\nimitation: {critic_warmup_steps: -1}\n", "run.yaml"); }),
            "run.yaml:2: key 'imitation.critic_warmup_steps': must be in [0, 100000000] (docs/input_limits.md), found -1");
  EXPECT_EQ(parse_train_config("scenario: a.yaml\nimitation: {critic_warmup_steps: 8192}\n", "run.yaml").imitation.critic_warmup_steps,
            8192);
  EXPECT_EQ(test::message_of([] { parse_train_config("scenario: a.yaml\nenv: {observation: seen}\n", "run.yaml"); }),
            "run.yaml:2: key 'env.observation': must be one of rarlap, ego, guided, slot, found 'seen'");
  EXPECT_EQ(test::message_of([] { parse_train_config("scenario: a.yaml\nimitation: {teacher: oracle}\n", "run.yaml"); }),
            "run.yaml:2: key 'imitation.teacher': must be one of auto, replan, standstill, found 'oracle'");
  EXPECT_EQ(test::message_of([] { parse_train_config("scenario: a.yaml\nimitation: {lanes: 0}\n", "run.yaml"); }),
            "run.yaml:2: key 'imitation.lanes': must be in [1, 64]");
  EXPECT_EQ(test::message_of([] { parse_train_config("scenario: a.yaml\nimitation: {replan_every: 101}\n", "run.yaml"); }),
            "run.yaml:2: key 'imitation.replan_every': must be in [1, 100]");
  EXPECT_EQ(test::message_of([] {
              parse_train_config("scenario: a.yaml\nenv: {control: rarlap}\nppo: {actor_head: gear}\n", "run.yaml");
            }),
            "run.yaml:3: key 'ppo': actor_head: gear drives PPO's full control with speed_input: speed and action_clip: 1");
  EXPECT_EQ(test::message_of([] { parse_train_config("scenario: a.yaml\nppo: {actor_head: mixture}\n", "run.yaml"); }),
            "run.yaml:2: key 'ppo.actor_head': must be one of gaussian, gear, found 'mixture'");
  // The gear head's stand class is the env's stop dead band.
  const TrainConfig gear = parse_train_config(
      "scenario: a.yaml\nenv: {control: full, full_stop_deadband: 0.1}\nppo: {actor_head: gear}\n", "run.yaml");
  EXPECT_EQ(gear.ppo.actor_head, ActorHead::kGear);
  EXPECT_DOUBLE_EQ(gear.ppo.gear_stand_below, 0.1);
}

}  // namespace
}  // namespace parkrl
