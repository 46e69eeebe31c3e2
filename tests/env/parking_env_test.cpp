// ParkingEnv and VecEnv contract: flags, auto-reset, bounds, determinism.
#include "env/parking_env.h"

#include <gtest/gtest.h>

#include "env/observation.h"
#include "env/vec_env.h"
#include "scenario/spec_yaml.h"
#include "test_paths.h"

namespace parkrl {
namespace {

std::shared_ptr<GeneratorSampler> sampler_for(const std::string& spec_file) {
  return std::make_shared<GeneratorSampler>(
      std::make_shared<const ScenarioGenerator>(load_scenario_spec(test::source_path(spec_file))));
}

TEST(ParkingEnvTest, SpecSizesFollowTheModeAndSensor) {
  auto sampler = sampler_for("scenarios/bay.yaml");
  ParkingEnv full(EnvConfig{}, sampler, 1);
  EXPECT_EQ(full.spec().action_size, 2);
  EXPECT_EQ(full.spec().observation_size, 2 + 2 + 1 + 1 + 10 + 2);
  ParkingEnv paper(rarlap_env_config(RewardKind::kMar), sampler_for("scenarios/rarlap.yaml"), 1);
  EXPECT_EQ(paper.spec().action_size, 1);
  EXPECT_EQ(paper.spec().observation_size, 17);  // eq. 1 with 10 rays
  EnvConfig lidar;
  lidar.sensor = "lidar64";
  EXPECT_EQ(ParkingEnv(lidar, sampler, 1).spec().observation_size, 6 + 64 + 2);
}

TEST(ParkingEnvTest, RayVelocitiesShowMovingTrafficAndNothingElse) {
  EnvConfig cfg;
  cfg.sensor = "lidar64";
  cfg.ray_velocities = true;
  ParkingEnv env(cfg, sampler_for("scenarios/parallel_traffic.yaml"), 1);
  ASSERT_EQ(env.spec().observation_size, 6 + 64 + 2 + 64);
  std::vector<float> obs(env.spec().observation_size);
  // Standing still while the street's traffic passes: some ray sees a
  // vehicle moving (the parked cars and curbs read 0: WorldTraffic tests that).
  int moving = 0;
  const float stand[2] = {0.0f, 0.0f};
  for (int episode = 0; episode < 5 && moving == 0; ++episode) {
    env.reset(obs.data());
    for (int t = 0; t < 150 && moving == 0; ++t) {
      if (env.step(stand, obs.data()).terminated) break;
      for (int i = 0; i < 64; ++i) {
        const float v = obs[6 + 64 + 2 + i];
        ASSERT_LE(std::abs(v), 1.0f);
        if (v != 0.0f) ++moving;
      }
    }
  }
  EXPECT_GT(moving, 0);
  // The paper's layout has a fixed size; it is refused.
  EnvConfig paper = rarlap_env_config(RewardKind::kMar);
  paper.ray_velocities = true;
  EXPECT_EQ(test::message_of([&] { ParkingEnv(paper, sampler_for("scenarios/rarlap.yaml"), 1); }),
            "env: ray_velocities extends the ego, guided and slot observations, not the paper's rarlap one");
  paper.ray_velocities = false;
  paper.pose_history_steps = {10};
  EXPECT_EQ(test::message_of([&] { ParkingEnv(paper, sampler_for("scenarios/rarlap.yaml"), 1); }),
            "env: pose_history_steps extends the ego, guided and slot observations, not the paper's rarlap one");
}

// A pedestrian that walks into the standing car ends the episode as a
// collision with moving traffic, and with a pedestrian; a vehicle's does not
// count as one.
TEST(ParkingEnvTest, TellsACollisionWithAPedestrianApart) {
  for (bool pedestrian : {true, false}) {
    auto sampler = sampler_for("scenarios/bay_easy.yaml");
    ParkingEnv env(EnvConfig{}, sampler, 1);
    env.set_recording(true);  // the episode's record is where the outcome is told apart
    Scenario sc = sampler->sample(5);
    TrafficVehicle walker;
    walker.id = "traffic0";
    walker.pedestrian = pedestrian;
    walker.length_m = 0.5;
    walker.width_m = 0.6;
    const Vec2 ahead = sc.start.position() + 4.0 * heading_dir(sc.start.heading_rad);
    for (int k = 0; k <= 60; ++k) {  // from 4 m ahead towards the car at 1 m/s
      const Vec2 p = ahead - 0.1 * k * heading_dir(sc.start.heading_rad);
      walker.poses.push_back({p.x(), p.y(), sc.start.heading_rad + kPi});
    }
    sc.traffic.period_s = 0.1;
    sc.traffic.vehicles = {walker};
    std::vector<float> obs(env.spec().observation_size);
    env.reset_to(sc, 5, obs.data());
    const float stand[2] = {0.0f, 0.0f};
    StepResult r;
    for (int t = 0; t < 60 && !r.terminated; ++t) r = env.step(stand, obs.data());
    ASSERT_TRUE(r.info.collision) << pedestrian;
    EXPECT_TRUE(env.episode().collision_moving);
    EXPECT_EQ(env.episode().with_pedestrians, pedestrian);
    EXPECT_EQ(env.episode().collision_pedestrian, pedestrian);
  }
}

TEST(ParkingEnvTest, TheStepLimitTruncatesAndACrashTerminates) {
  EnvConfig cfg;
  cfg.max_steps = 5;
  ParkingEnv env(cfg, sampler_for("scenarios/bay.yaml"), 3);
  std::vector<float> obs(env.spec().observation_size);
  env.reset(obs.data());
  const float stay[2] = {0.0f, 0.0f};
  for (int i = 1; i <= 5; ++i) {
    const StepResult r = env.step(stay, obs.data());
    EXPECT_FALSE(r.terminated);
    EXPECT_EQ(r.truncated, i == 5) << i;
    EXPECT_EQ(r.info.episode_length, i);
  }
  // Full speed ahead with the wheel turned: into a parked car or a wall.
  cfg.max_steps = 1000;
  ParkingEnv crash(cfg, sampler_for("scenarios/bay.yaml"), 3);
  crash.reset(obs.data());
  const float go[2] = {1.0f, 1.0f};
  StepResult r;
  for (int i = 0; i < 1000 && !r.terminated; ++i) r = crash.step(go, obs.data());
  ASSERT_TRUE(r.terminated);
  EXPECT_FALSE(r.truncated);
  EXPECT_TRUE(r.info.collision || r.info.out_of_bounds);
  EXPECT_LT(r.reward, -49.0f);  // the pose reward's crash penalty
}

TEST(ParkingEnvTest, ObservationsStayInsideTheirBoundsOverTenThousandRandomSteps) {
  for (const EnvConfig& cfg : {EnvConfig{}, rarlap_env_config(RewardKind::kMar)}) {
    auto sampler = sampler_for(cfg.control == ControlMode::kRarlap ? "scenarios/rarlap.yaml" : "scenarios/bay.yaml");
    ParkingEnv env(cfg, sampler, 11);
    const EnvSpec& spec = env.spec();
    std::vector<float> obs(spec.observation_size);
    std::vector<float> action(spec.action_size);
    Rng rng(5);
    env.reset(obs.data());
    int episodes = 0;
    for (int step = 0; step < 10000; ++step) {
      for (float& a : action) a = static_cast<float>(rng.uniform(-1.3, 1.3));  // out of bounds too: clipped
      const StepResult r = env.step(action.data(), obs.data());
      for (int k = 0; k < spec.observation_size; ++k) {
        ASSERT_GE(obs[k], spec.observation_low[k]) << "component " << k << " at step " << step;
        ASSERT_LE(obs[k], spec.observation_high[k]) << "component " << k << " at step " << step;
        ASSERT_TRUE(std::isfinite(obs[k]));
      }
      if (r.terminated || r.truncated) {
        env.reset(obs.data());
        ++episodes;
      }
    }
    EXPECT_GT(episodes, 5) << to_string(cfg.control);
  }
}

TEST(VecEnvTest, AutoResetKeepsTheFinalObservation) {
  EnvConfig cfg;
  cfg.max_steps = 3;
  VecEnv vec(cfg, sampler_for("scenarios/bay.yaml"), 2, 9, 1);
  vec.reset();
  const int n = vec.spec().observation_size;
  std::vector<float> actions(4, 0.5f);
  ParkingEnv twin(cfg, sampler_for("scenarios/bay.yaml"), 9, 0);  // env 0's twin, stepped by hand
  std::vector<float> twin_obs(n);
  twin.reset(twin_obs.data());
  for (int i = 0; i < 3; ++i) {
    vec.step(actions.data());
    twin.step(actions.data(), twin_obs.data());
  }
  ASSERT_TRUE(vec.truncated()[0]);
  const std::vector<float> final_obs(vec.final_observation(0), vec.final_observation(0) + n);
  EXPECT_EQ(final_obs, twin_obs);  // the last observation of the finished episode
  twin.reset(twin_obs.data());
  const std::vector<float> first_obs(vec.observations(), vec.observations() + n);
  EXPECT_EQ(first_obs, twin_obs);  // and the new episode's first
  EXPECT_EQ(vec.info(0).episode_length, 3);
}

// Runs 8 envs for 300 steps with seeded random actions; returns everything observed.
std::vector<float> vec_trace(int threads, const EnvConfig& cfg = {}) {
  VecEnv vec(cfg, sampler_for("scenarios/bay.yaml"), 8, 21, threads);
  vec.reset();
  const int n = vec.num_envs();
  std::vector<float> actions(n * vec.spec().action_size);
  std::vector<float> trace;
  Rng rng(3);
  for (int step = 0; step < 300; ++step) {
    for (float& a : actions) a = static_cast<float>(rng.uniform(-1.0, 1.0));
    vec.step(actions.data());
    trace.insert(trace.end(), vec.observations(), vec.observations() + n * vec.spec().observation_size);
    trace.insert(trace.end(), vec.rewards(), vec.rewards() + n);
  }
  return trace;
}

TEST(VecEnvTest, OneAndTwoThreadsGiveIdenticalResults) {
  const std::vector<float> one = vec_trace(1);
  const std::vector<float> two = vec_trace(2);
  ASSERT_EQ(one.size(), two.size());
  EXPECT_TRUE(one == two);
  // With the action mask from the rays (its redirects included), as the masked parkers train.
  EnvConfig masked;
  masked.sensor = "lidar120";
  masked.action_mask.enabled = true;
  masked.action_mask.redirect = true;
  const std::vector<float> masked_one = vec_trace(1, masked);
  EXPECT_TRUE(masked_one == vec_trace(2, masked));
  EXPECT_FALSE(masked_one == vec_trace(1, [&] {
    EnvConfig unmasked = masked;
    unmasked.action_mask.enabled = false;
    return unmasked;
  }()));  // the mask acts within these 300 random steps
}

TEST(VecEnvTest, RecordsFinishedEpisodes) {
  EnvConfig cfg;
  cfg.max_steps = 4;
  VecEnv vec(cfg, sampler_for("scenarios/bay.yaml"), 2, 1, 2);
  vec.set_recording(true);
  vec.reset();
  std::vector<float> actions(4, 0.3f);
  for (int i = 0; i < 4; ++i) vec.step(actions.data());
  const std::vector<Episode> done = vec.take_finished_episodes();
  ASSERT_EQ(done.size(), 2u);
  EXPECT_EQ(done[0].steps.size(), 5u);  // the start plus 4 steps
  EXPECT_EQ(done[0].outcome, EpisodeOutcome::kTimeout);
  EXPECT_NEAR(done[0].steps.back().time_s, 0.4, 1e-9);
  EXPECT_TRUE(vec.take_finished_episodes().empty());
}

TEST(ObservationTest, TheTargetInTheCarFrame) {
  ScenarioTarget target;
  target.box = {{10.0, 5.0}, kPi / 2, 5.0, 2.5};
  target.goal_headings_rad = {kPi / 2, -kPi / 2};
  const TargetInCarFrame t = target_in_car_frame({10.0, 0.0, kPi / 2}, target);
  EXPECT_NEAR(t.offset_m.x(), 5.0, 1e-12);  // straight ahead
  EXPECT_NEAR(t.offset_m.y(), 0.0, 1e-12);
  EXPECT_NEAR(t.heading_error_rad, 0.0, 1e-12);
  const TargetInCarFrame side = target_in_car_frame({10.0, 0.0, 0.0}, target);
  EXPECT_NEAR(side.offset_m.y(), 5.0, 1e-12);  // to the left
  EXPECT_NEAR(std::abs(side.heading_error_rad), kPi / 2, 1e-12);
}

}  // namespace
}  // namespace parkrl
