// Imitation before PPO, small: the guide's expert is cloned on a curriculum
// level, DAgger adds the learner's states, PPO's noise is set afterwards,
// the same seed gives the same weights; configuration errors are located.
#include "trainer/imitation.h"

#include <gtest/gtest.h>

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

TEST(Imitation, ConfigurationErrorsNameTheKey) {
  const std::string base = "scenario: a.yaml\nalgo: sac\nenv: {control: full}\n";
  EXPECT_EQ(test::message_of([&] { parse_train_config(base + "imitation: {demo_episodes: 5}\n", "run.yaml"); }),
            "run.yaml:4: key 'imitation.demo_episodes': imitation trains a PPO policy (algo: ppo)");
  EXPECT_EQ(test::message_of([] { parse_train_config("scenario: a.yaml\nimitation: {dagger_epochs: 0}\n", "run.yaml"); }),
            "run.yaml:2: key 'imitation.dagger_epochs': must be >= 1");
  EXPECT_EQ(test::message_of([] { parse_train_config("scenario: a.yaml\nenv: {observation: seen}\n", "run.yaml"); }),
            "run.yaml:2: key 'env.observation': must be one of rarlap, ego, guided, found 'seen'");
}

}  // namespace
}  // namespace parkrl
