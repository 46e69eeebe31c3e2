// The classical parker in the ODE environment: planned paths driven through
// the env's own actions end parked (strict criterion) in a bay tier and a
// parallel tier (the action map's own tests: action_map_test.cpp); its
// full-lock fallback finds a way into a gap its first search cannot; the
// feasibility oracle rejects a walled-in target; HOPE's shot takes over
// where a shot is clear, gives up one that the action mask holds, and waits
// for moving traffic.
#include "env/planner_driver.h"

#include <gtest/gtest.h>

#include "plan/checked_generator.h"
#include "plan/fallback_planner.h"
#include "support/plan_scenes.h"
#include "env/demonstrations.h"
#include "env/held_out_seeds.h"
#include "env/shot_assist.h"
#include "env/standing_traffic.h"
#include "env/traffic_wait.h"
#include "scenario/spec_yaml.h"
#include "test_paths.h"

namespace parkrl {
namespace {

// A full-mode env on a shipped spec with a step limit.
std::unique_ptr<ParkingEnv> full_env(const std::string& spec_file, int max_steps, uint64_t seed,
                                     const ActionMaskConfig& mask = {}) {
  EnvConfig cfg;
  cfg.max_steps = max_steps;
  cfg.action_mask = mask;
  auto sampler = std::make_shared<GeneratorSampler>(make_generator(load_scenario_spec(test::source_path(spec_file))));
  return std::make_unique<ParkingEnv>(cfg, sampler, seed);
}

int planner_parks(const std::string& spec_file, int episodes) {
  auto owned = full_env(spec_file, 600, 5);
  ParkingEnv& env = *owned;
  PlannerDriver driver;
  std::vector<float> obs(env.spec().observation_size);
  int parked = 0;
  for (int ep = 0; ep < episodes; ++ep) {
    env.reset(obs.data());
    const StepResult r = rollout(env, driver, obs.data());
    EXPECT_TRUE(driver.has_path()) << spec_file << " episode " << ep << ": " << driver.last_plan().why_not;
    EXPECT_TRUE(r.info.parked) << spec_file << " episode " << ep << " collision " << r.info.collision;
    parked += r.info.parked;
  }
  return parked;
}

TEST(PlannerDriver, ParksInABayTierWithTheOdeCar) { EXPECT_EQ(planner_parks("scenarios/bay_normal.yaml", 2), 2); }

TEST(PlannerDriver, ParksInAParallelTierWithTheOdeCar) { EXPECT_EQ(planner_parks("scenarios/parallel_normal.yaml", 1), 1); }

TEST(PlannerDriver, FallsBackToFullLockWhereItsFirstSearchFindsNoWayIn) {
  // 1.33 car lengths between the parked cars: with the driver's clearances
  // a way in only at full lock (1.34 has one within 92 % of it, 1.32 none).
  const Scenario street = test::parallel_street(1.33 * test::kCar.length_m);
  const PlannerDriverConfig shipped = planner_driver_config();
  ASSERT_TRUE(shipped.fallback.has_value());
  EXPECT_EQ(shipped.fallback->steer_limit_fraction, 1.0);
  EXPECT_LT(shipped.planner.steer_limit_fraction, 1.0);
  const PlanResult first = HybridAStar(street, test::kCar, shipped.planner).plan(street.start);
  EXPECT_FALSE(first.found);
  FallbackPlanner planner(shipped.planner, shipped.fallback, shipped.fallback_alone_below_gap_margin_m);
  planner.begin(street, test::kCar);
  const PlanResult r = planner.plan(street.start);
  ASSERT_TRUE(r.found) << r.why_not;
  EXPECT_GE(r.path.cusps, 2);
  // 1.33 car lengths is 1.52 m more than the car, within the driver's
  // 1.55 m: the full-lock search alone, without the first's spent budget.
  EXPECT_LT(r.expansions, first.expansions);
}

// A car standing in a space at the reset (one that will pull out) is an
// obstacle of the plan; one standing in a lane, or one that moves, is not:
// the speed planning waits for those.
TEST(PlannerDriver, PlansAroundTrafficThatStandsInASpace) {
  Scenario sc;
  sc.slots.push_back({"s0", "area", "lane", {{0.0, 5.0}, M_PI / 2, 5.0, 2.5}, true});
  sc.traffic.vehicles.resize(3);
  for (size_t i = 0; i < 3; ++i) sc.traffic.vehicles[i].id = "traffic" + std::to_string(i);
  std::vector<TrafficNow> now(3);
  now[0] = {true, {{0.1, 5.0}, M_PI / 2, 4.5, 1.8}, Vec2::Zero(), 0.0};    // parked in s0
  now[1] = {true, {{0.0, 0.0}, 0.0, 4.5, 1.8}, Vec2::Zero(), 0.0};         // standing in the lane
  now[2] = {true, {{0.0, 5.2}, M_PI / 2, 4.5, 1.8}, Vec2(0.0, -0.5), 0.0}; // pulling out of s0
  const Scenario planned = with_standing_traffic(sc, now);
  ASSERT_EQ(planned.statics.size(), 1u);
  EXPECT_EQ(planned.statics[0].id, "standing:traffic0");
  EXPECT_EQ(planned.statics[0].kind, StaticKind::kParkedCar);
  EXPECT_EQ(planned.statics[0].box.centre_m, Vec2(0.1, 5.0));
  EXPECT_TRUE(planned.traffic.empty());
  // Around a vehicle that has stood in the way: every one that stands.
  const Scenario around = with_standing_traffic(sc, now, StandingIn::kAnywhere);
  ASSERT_EQ(around.statics.size(), 2u);
  EXPECT_EQ(around.statics[1].id, "standing:traffic1");
}

// A held-out bay_traffic scene (seed 1000, episode 69: `parkrl drive
// --controller planner --scenario scenarios/bay_traffic.yaml --seed 1000`)
// in which the car, backing across the far lane, would be met by a vehicle
// that does not brake whether it drives on or stands: it gets out of the
// way, plans again and parks; without the escape it is hit.
TEST(PlannerDriver, GetsOutOfTheWayWhereStandingWouldBeMetAndParks) {
  for (bool escape : {true, false}) {
    EnvConfig cfg;
    cfg.max_steps = 600;
    auto sampler = std::make_shared<GeneratorSampler>(
        make_generator(load_scenario_spec(test::source_path("scenarios/bay_traffic.yaml"))));
    ParkingEnv env(cfg, sampler, 1000);
    PlannerDriverConfig config = planner_driver_config();
    config.escape_traffic = escape;
    PlannerDriver driver(config);
    std::vector<float> obs(env.spec().observation_size);
    const uint64_t scenario_seed = eval_scenario_seed(1000, 69);
    env.reset_to(sampler->sample(scenario_seed), scenario_seed, obs.data());
    const StepResult r = rollout(env, driver, obs.data());
    if (escape) {
      EXPECT_TRUE(r.info.parked) << driver.planning_note();
      EXPECT_NE(driver.planning_note().find("1 escape"), std::string::npos) << driver.planning_note();
    } else {
      EXPECT_TRUE(r.info.collision_moving) << driver.planning_note();
    }
  }
}

// The speed planning keeps 0.5 m to a moving vehicle and 0.05 m to a standing one.
TEST(PlannerDriver, WaitsForMovingTrafficAndPassesStandingTrafficAsAParkedCar) {
  const TrafficYieldConfig config;  // clearance 0.5 m
  const TrafficNow standing{true, {{0.0, 0.0}, 0.0, 4.5, 1.8}, Vec2::Zero(), 0.0};
  TrafficNow moving = standing;
  moving.velocity_m_s = Vec2(1.0, 0.0);
  const MovingObstacle s = yield_obstacle(standing, config), m = yield_obstacle(moving, config);
  EXPECT_NEAR(s.box.length_m, 4.5 - 0.9, 1e-12);
  EXPECT_NEAR(s.box.width_m, 1.8 - 0.9, 1e-12);
  EXPECT_EQ(m.box.length_m, 4.5);
  // A car beside it, 0.3 m from its side: a conflict with the moving one only.
  const OrientedBox beside{{0.0, 0.9 + 0.3 + 0.95}, 0.0, 4.6, 1.9};
  EXPECT_LT(box_distance_m(beside, m.box), config.clearance_m);
  EXPECT_GT(box_distance_m(beside, s.box), config.clearance_m);
}

TEST(PlannerDriver, RefusesTheRarlapControlMode) {
  auto sampler = std::make_shared<GeneratorSampler>(make_generator(load_scenario_spec(test::source_path("scenarios/rarlap.yaml"))));
  ParkingEnv env(rarlap_env_config(RewardKind::kMar), sampler, 1);
  std::vector<float> obs(env.spec().observation_size);
  env.reset(obs.data());
  PlannerDriver driver;
  EXPECT_EQ(test::message_of([&] { driver.plan(env); }),
            "the planner controller drives the full control mode (steering and signed speed), not 'rarlap'");
}

TEST(CheckedGenerator, TheOracleRejectsAnUnreachableTargetAndTheGeneratorRedraws) {
  ScenarioSpec spec = load_scenario_spec(test::source_path("scenarios/bay.yaml"));
  spec.feasibility.require_path = true;
  spec.feasibility.max_expansions = 3000;
  const auto generator = make_generator(spec);
  const Scenario sc = generator->generate(4);
  EXPECT_EQ(planner_check(spec.feasibility)(sc), "");
  // The same scenario with its slot walled in: rejected with the reason.
  Scenario walled = sc;
  OrientedBox ring = sc.target.box;
  for (int side = 0; side < 4; ++side) {
    const Vec2 n = heading_dir(ring.heading_rad + side * kPi / 2);
    const double reach = (side % 2 == 0 ? ring.length_m : ring.width_m) / 2 + 0.3;
    walled.statics.push_back({"w", StaticKind::kWall, {ring.centre_m + reach * n, ring.heading_rad + side * kPi / 2 + kPi / 2, 7.0, 0.2}});
  }
  EXPECT_NE(planner_check(spec.feasibility)(walled), "");
  // A spec that needs the oracle cannot be generated without one.
  EXPECT_NE(test::message_of([&] { ScenarioGenerator g(spec); }).find("feasibility.require_path"), std::string::npos);
}

// HOPE's hybrid switch: in the empty lot a shot exists from the lane start
// and parks the ODE car alone; with the target walled in there is none and
// the policy keeps the wheel.
TEST(ShotAssist, TakesOverWhenAShotIsClearAndParks) {
  auto owned = full_env("scenarios/bay_easy.yaml", 600, 3);
  ParkingEnv& env = *owned;
  std::vector<float> obs(env.spec().observation_size);
  env.reset(obs.data());
  // A policy that stands still, asked until the shot takes the wheel.
  int policy_decisions = 0;
  ObservationPolicy stand([&](const float*, float* a) {
    ++policy_decisions;
    std::fill(a, a + env.spec().action_size, 0.0f);
  });
  ShotAssisted assisted(stand);
  const StepResult r = rollout(env, assisted, obs.data());
  EXPECT_EQ(assisted.assist().took_over_at_step(), 0);
  EXPECT_EQ(policy_decisions, 0) << "the shot keeps the wheel once it has it";
  EXPECT_TRUE(r.info.parked);
}

// The mask sees what the shot's check did not allow for: with the mask's
// margin far above the shot's clearance the car is held short of the
// neighbours, and the shot is given up to the policy; with the shot's
// clearance taken from the mask (the default) the shots it takes park.
TEST(ShotAssist, GivesUpAShotThatTheMaskHoldsAndKeepsTheMasksClearanceByDefault) {
  ActionMaskConfig wide;
  wide.enabled = true;
  wide.margin_m = 0.45;
  auto owned = full_env("scenarios/bay_normal.yaml", 300, 11, wide);
  ParkingEnv& env = *owned;
  std::vector<float> obs(env.spec().observation_size);
  int policy_decisions = 0;
  ObservationPolicy stand([&](const float*, float* a) {
    ++policy_decisions;
    std::fill(a, a + env.spec().action_size, 0.0f);
  });
  ShotAssistConfig blind;
  blind.clearance_allowance_m = -1.0;  // the planner's 0.05-0.1 m, not the mask's 0.45
  blind.max_shots = 1;
  ShotAssisted held(stand, blind);
  env.reset(obs.data());
  const StepResult r = rollout(env, held, obs.data());
  ASSERT_EQ(held.assist().took_over_at_step(), 0);
  EXPECT_EQ(held.assist().given_up(), 1);
  EXPECT_FALSE(held.assist().driving());
  EXPECT_GT(policy_decisions, 0) << "the policy drives again after the shot is given up";
  EXPECT_FALSE(r.info.parked);

  ActionMaskConfig usual;
  usual.enabled = true;
  auto owned2 = full_env("scenarios/bay_normal.yaml", 600, 11, usual);
  ParkingEnv& env2 = *owned2;
  int parked = 0, shots = 0;
  for (int ep = 0; ep < 5; ++ep) {
    ShotAssisted assisted(stand);
    env2.reset(obs.data());
    const StepResult r2 = rollout(env2, assisted, obs.data());
    if (assisted.assist().took_over_at_step() < 0) continue;
    ++shots;
    EXPECT_EQ(assisted.assist().given_up(), 0) << "episode " << ep;
    parked += r2.info.parked;
  }
  EXPECT_GE(shots, 3);
  EXPECT_EQ(parked, shots);
}

// A mask whose margin grows with the speed holds a fast car further from
// the neighbours: the shot is checked at the margins the mask asks at the
// fastest the tracker drives it, away from the slot and at it.
TEST(ShotAssist, KeepsTheMasksSpeedMarginAtTheTrackersTopSpeed) {
  ActionMaskConfig speedy;
  speedy.enabled = true;
  speedy.margin_m = 0.03;
  speedy.speed_margin_s = 0.1;
  speedy.slot_margin_m = 0.02;
  speedy.slot_speed_margin_s = 0.2;
  auto owned = full_env("scenarios/bay_normal.yaml", 600, 11, speedy);
  ParkingEnv& env = *owned;
  std::vector<float> obs(env.spec().observation_size);
  env.reset(obs.data());
  const ShotAssistConfig config;  // cruising at 1.5 m/s forwards, 1.0 m/s backwards; 0.03 m allowance
  const double top_m_s = std::max(config.tracker.cruise_forward_m_s, config.tracker.cruise_reverse_m_s);
  const PlannerConfig p = shot_planner_config(config, env);
  EXPECT_NEAR(p.margin_m, 0.03 + 0.1 * top_m_s + 0.03, 1e-12);
  EXPECT_NEAR(p.slot_margin_m, 0.02 + 0.2 * top_m_s + 0.03, 1e-12);
  speedy.speed_margin_s = 0.0;  // as before the speed margins: the mask's margins plus the allowance
  speedy.slot_speed_margin_s = -1.0;
  auto still = full_env("scenarios/bay_normal.yaml", 600, 11, speedy);
  still->reset(obs.data());
  EXPECT_NEAR(shot_planner_config(config, *still).margin_m, std::max(config.planner.margin_m, 0.06), 1e-12);
}

// On bay_traffic the shot stands for the moving cars it would meet, as the
// planner controller does, and so meets them less often than a shot that
// drives blind.
TEST(ShotAssist, WaitsForMovingTraffic) {
  auto owned = full_env("scenarios/bay_traffic.yaml", 600, 5);
  ParkingEnv& env = *owned;
  std::vector<float> obs(env.spec().observation_size);
  ObservationPolicy stand([&](const float*, float* a) { std::fill(a, a + env.spec().action_size, 0.0f); });
  ShotAssistConfig blind_config;
  blind_config.yield_to_traffic = false;
  int waits = 0, hits_waiting = 0, hits_blind = 0;
  for (uint64_t seed = 41; seed <= 60; ++seed) {  // among them, a car the blind shot meets
    const Scenario sc = make_generator(load_scenario_spec(test::source_path("scenarios/bay_traffic.yaml")))->generate(seed);
    ShotAssisted waiting(stand);
    env.reset_to(sc, seed, obs.data());
    hits_waiting += rollout(env, waiting, obs.data()).info.collision_moving;
    waits += waiting.assist().traffic_waits();
    ShotAssisted blind(stand, blind_config);
    env.reset_to(sc, seed, obs.data());
    hits_blind += rollout(env, blind, obs.data()).info.collision_moving;
    EXPECT_EQ(blind.assist().traffic_waits(), 0);
  }
  EXPECT_GT(waits, 0);
  EXPECT_LT(hits_waiting, hits_blind);
}

TEST(ShotAssist, NoShotIntoAWalledInSlot) {
  const Scenario open = make_generator(load_scenario_spec(test::source_path("scenarios/bay_easy.yaml")))->generate(2);
  const VehicleParams car;
  EXPECT_TRUE(HybridAStar(open, car).shot(open.start).found);
  Scenario walled = open;
  const OrientedBox& slot = open.target.box;
  const Vec2 out = (open.target.aisle_end_m - slot.centre_m).normalized();
  walled.statics.push_back({"gate", StaticKind::kWall, {open.target.aisle_end_m + 0.2 * out, slot.heading_rad + kPi / 2, 3.5, 0.2}});
  const PlanResult r = HybridAStar(walled, car).shot(walled.start);
  EXPECT_FALSE(r.found);
  EXPECT_EQ(r.expansions, 1);
}

TEST(Demonstrations, KeepTheParkedEpisodesStepByStep) {
  auto owned = full_env("scenarios/bay_normal.yaml", 600, 8);
  ParkingEnv& env = *owned;
  auto expert = make_expert(env);
  Demonstrations d;
  collect_demonstrations(env, *expert, 2, &d);
  EXPECT_EQ(d.episodes, 2);
  EXPECT_EQ(d.kept, 2);
  EXPECT_EQ(d.observation_size, env.spec().observation_size);
  ASSERT_GT(d.rows(), 100);
  EXPECT_EQ(d.actions.size(), static_cast<size_t>(d.rows() * d.action_size));
  for (float a : d.actions) EXPECT_TRUE(a >= -1.0f && a <= 1.0f);
  for (size_t i = 0; i < d.observations.size(); ++i) {
    const int k = static_cast<int>(i % d.observation_size);
    EXPECT_GE(d.observations[i], env.spec().observation_low[k] - 1e-5f);
    EXPECT_LE(d.observations[i], env.spec().observation_high[k] + 1e-5f);
  }
}

// DAgger labels every state the learner visits with the expert's action:
// a learner that stands still times out, and the teacher's labels say "go".
TEST(Demonstrations, DaggerLabelsTheLearnersStates) {
  auto owned = full_env("scenarios/bay_easy.yaml", 20, 4);
  ParkingEnv& env = *owned;
  Demonstrations d;
  Rng rng(1);
  auto expert = make_expert(env);
  const int parked =
      collect_dagger_labels(env, *expert, [](const float*, float* a) { a[0] = a[1] = 0.0f; }, 3, 0.0, rng, &d);
  EXPECT_EQ(parked, 0);
  EXPECT_EQ(d.episodes, 3);
  EXPECT_EQ(d.rows(), 3 * 20);
  int go = 0;
  for (int i = 0; i < d.rows(); ++i) go += std::abs(d.actions[i * 2 + 1]) > env.config().full_stop_deadband ? 1 : 0;
  EXPECT_GT(go, 0) << "the teacher would drive where the learner stood";
}

}  // namespace
}  // namespace parkrl
