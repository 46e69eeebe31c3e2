// parkrl bench generate|sim|env|train|plan|clone|decide: scenarios per second,
// physics steps per second (one core), VecEnv steps per second, PPO training
// throughput, planning times per tier, imitation of the planner, a
// planner-free policy's decision time beside the planner's.
#include <CLI/CLI.hpp>

#include <chrono>
#include <cstdio>
#include <iostream>
#include <algorithm>
#include <memory>
#include <vector>

#include "cli/bench_clone.h"
#include "cli/bench_decide.h"
#include "cli/bench_plan.h"
#include "cli/commands.h"
#include "cli/flag_checks.h"
#include "cli/mask_flag.h"
#include "core/error.h"
#include "core/rng.h"
#include "plan/checked_generator.h"
#include "env/vec_env.h"
#include "scenario/generator.h"
#include "scenario/spec_yaml.h"
#include "scenario/vehicle_presets.h"
#include "sim/bench_drive.h"
#include "sumo/input_limits.h"
#include "trainer/agent.h"
#include "trainer/parking_batch_env.h"
#include "trainer/rl/communicator.h"
#include "trainer/train_config.h"

namespace parkrl {

namespace {

struct BenchConfig {
  std::string what = "generate";
  std::string scenario_file = "scenarios/bay.yaml";
  double seconds = 2.0;
  int parked_cars = 39;  // sim: the bay lot full but for the target
  std::string run_file = "scenarios/runs/rarlap_ppo.yaml";  // train
  int envs = 16;         // env
  bool envs_set = false; // train: --envs given
  int threads = 2;       // env
  bool threads_set = false;  // clone: --threads given (clone's default is 1)
  std::vector<std::string> tiers = {"scenarios/bay_easy.yaml", "scenarios/bay_normal.yaml", "scenarios/bay_complex.yaml",
                                    "scenarios/angled.yaml", "scenarios/parallel_normal.yaml",
                                    "scenarios/parallel_complex.yaml", "scenarios/parallel_extreme.yaml"};  // plan
  bool scenario_set = false;
  int episodes = 50;  // plan
  CloneBenchConfig clone;
  std::string checkpoint;  // decide
  std::string mask;        // decide: the action mask's settings (cli/mask_flag.h); empty: the run's
};

// Generates for about `seconds` and returns scenarios per second.
double scenarios_per_second(const ScenarioGenerator& gen, double seconds) {
  using clock = std::chrono::steady_clock;
  const auto t0 = clock::now();
  uint64_t n = 0;
  double checksum = 0.0;
  while (std::chrono::duration<double>(clock::now() - t0).count() < seconds) {
    for (int k = 0; k < 64; ++k) checksum += gen.generate(n++).start.x_m;
  }
  const double s = std::chrono::duration<double>(clock::now() - t0).count();
  if (checksum == 0.123456) std::cerr << "";  // keeps the work observable
  return static_cast<double>(n) / s;
}

int bench_generate(const BenchConfig& cfg) {
  ScenarioSpec spec = load_scenario_spec(cfg.scenario_file);
  spec.occupancy.source = OccupancySource::kRandom;
  // As every command makes them: with the planner's parts that the spec asks for.
  const auto random_gen = make_generator(spec);
  std::cout << "generate(random): " << static_cast<long>(scenarios_per_second(*random_gen, cfg.seconds)) << " scenarios/s\n";
  spec.occupancy.source = OccupancySource::kSumo;
  const auto t0 = std::chrono::steady_clock::now();
  const auto sumo_gen = make_generator(spec);
  const double sumo_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("generate(sumo) setup: %.2f s for %zu SUMO snapshots\n", sumo_s, sumo_gen->sumo_snapshots().size());
  std::fflush(stdout);  // before the next std::cout line
  std::cout << "generate(sumo): " << static_cast<long>(scenarios_per_second(*sumo_gen, cfg.seconds)) << " scenarios/s\n";
  return 0;
}

// Physics steps per second for one World: alone, with the paper's rays, with
// a 64-ray lidar (the same drive as tests/bench/sim_bench.cpp).
int bench_sim(const BenchConfig& cfg) {
  ScenarioSpec spec = load_scenario_spec(cfg.scenario_file);
  spec.occupancy.source = OccupancySource::kRandom;
  spec.occupancy.count = Range{static_cast<double>(cfg.parked_cars), static_cast<double>(cfg.parked_cars)};
  const Scenario sc = make_generator(spec)->generate(1);
  const VehicleParams car = vehicle_preset(sc.vehicle.preset, spec.file);
  int parked = 0;
  for (const StaticBox& s : sc.statics) parked += s.kind == StaticKind::kParkedCar ? 1 : 0;
  std::cout << "sim: " << sc.lot_name << " lot, " << parked << " parked cars, " << sc.statics.size()
            << " static boxes, dt " << SimConfig{}.step_s << " s, one thread\n";
  for (const char* sensor : {"", "rarlap", "lidar64"}) {
    World world(sc, car);
    std::unique_ptr<RayScanner> scanner;
    if (sensor[0] != '\0') scanner = std::make_unique<RayScanner>(ray_layout_preset(sensor, "bench"));
    BenchDrive drive(&world, scanner.get());
    using clock = std::chrono::steady_clock;
    const auto t0 = clock::now();
    double s = 0.0;
    while (s < cfg.seconds) {
      for (int k = 0; k < 256; ++k) drive.step();
      s = std::chrono::duration<double>(clock::now() - t0).count();
    }
    if (drive.checksum() == 0.123456) std::cerr << "";
    std::cout << (sensor[0] != '\0' ? sensor : "physics") << ": " << static_cast<long>(drive.steps() / s)
              << " steps/s (" << drive.resets() << " resets)\n";
  }
  // An episode change: another scenario's statics into the same World, then a reset.
  std::vector<Scenario> lots;
  const auto gen = make_generator(spec);
  for (uint64_t seed = 0; seed < 64; ++seed) lots.push_back(gen->generate(seed));
  World world(sc, car);
  using clock = std::chrono::steady_clock;
  const auto t0 = clock::now();
  int64_t n = 0;
  double s = 0.0;
  while (s < cfg.seconds) {
    for (int k = 0; k < 64; ++k, ++n) {
      world.set_scenario(lots[n % lots.size()]);
      world.reset(lots[n % lots.size()].start);
    }
    s = std::chrono::duration<double>(clock::now() - t0).count();
  }
  std::cout << "reset(new scenario): " << static_cast<long>(n / s) << " resets/s\n";
  return 0;
}

// VecEnv throughput: random actions, auto-resets (new scenarios) included,
// full control mode at the default control period, the scenario's sensor.
int bench_env(const BenchConfig& cfg) {
  auto sampler = std::make_shared<GeneratorSampler>(
      make_generator(load_scenario_spec(cfg.scenario_file)));
  EnvConfig env_cfg;
  VecEnv vec(env_cfg, sampler, cfg.envs, 1, cfg.threads);
  const int n = vec.num_envs() * vec.spec().action_size;
  std::vector<float> actions(n);
  Rng rng(7);
  vec.reset();
  using clock = std::chrono::steady_clock;
  const auto t0 = clock::now();
  int64_t steps = 0;
  int64_t episodes = 0;
  double s = 0.0;
  while (s < cfg.seconds) {
    for (int k = 0; k < 16; ++k) {
      for (float& a : actions) a = static_cast<float>(rng.uniform(-1.0, 1.0));
      vec.step(actions.data());
      steps += vec.num_envs();
      for (int i = 0; i < vec.num_envs(); ++i) episodes += vec.terminated()[i] || vec.truncated()[i];
    }
    s = std::chrono::duration<double>(clock::now() - t0).count();
  }
  std::cout << "env: " << vec.num_envs() << " envs on " << vec.threads() << " threads, " << sampler->generator()->lot().name
            << " lot, " << vec.spec().observation_size << " observations, control period "
            << env_cfg.control_period_s << " s, " << episodes << " episodes\n";
  std::cout << "env: " << static_cast<long>(steps / s) << " steps/s\n";
  std::cout << "env: " << static_cast<long>(steps * env_cfg.control_period_s / s) << " sim-s/s\n";
  return 0;
}

// End-to-end training throughput: env steps per second over all ranks,
// updates included, with a run YAML (the paper's PPO run by default). Under
// mpirun every rank runs its own envs and the gradients are averaged, as in
// parkrl train. SAC's random warm-up steps (no updates) run first, untimed.
int bench_train(const BenchConfig& cfg) {
  const std::string& run_file = cfg.run_file;
  TrainConfig tc = load_train_config(run_file);
  if (cfg.envs_set) tc.envs = cfg.envs;
  tc.threads = cfg.threads;  // the envs' and the update's
  Communicator& comm = process_communicator();
  const uint64_t seed = rank_seed(tc.seed, comm.rank());
  auto sampler = std::make_shared<GeneratorSampler>(make_generator(load_scenario_spec(tc.scenario_file)));
  const std::unique_ptr<ParkingBatchEnv> envs = make_training_env(tc.env, sampler, tc.envs, seed, cfg.threads);
  ParkingBatchEnv& env = *envs;
  auto agent = make_agent(tc, env.observation_size(), env.action_size());
  agent->set_communicator(&comm);
  agent->broadcast_weights(comm);
  env.reset();
  int64_t steps = 0;
  LogRow log;
  const int64_t warm_up = tc.algo == Algo::kSac ? tc.sac.learning_starts : 0;
  while (steps < warm_up) steps += comm.size() * agent->iterate(env, steps, 0.0, nullptr, &log);
  const int64_t timed_from = steps;
  using clock = std::chrono::steady_clock;
  const auto t0 = clock::now();
  double s = 0.0;
  for (double done = 0.0; done == 0.0;) {
    steps += comm.size() * agent->iterate(env, steps, 0.0, nullptr, &log);
    s = std::chrono::duration<double>(clock::now() - t0).count();
    done = s >= cfg.seconds ? 1.0 : 0.0;
    comm.max(&done, 1);  // every rank stops after the same iteration
  }
  if (!comm.root()) return 0;
  std::cout << "train: " << run_file << ", " << to_string(tc.algo) << ", " << comm.size() << " rank(s) x " << tc.envs
            << " envs on " << cfg.threads << " thread(s) each\n";
  std::cout << "train: " << static_cast<long>((steps - timed_from) / s)
            << " env steps/s over all ranks (updates included" << (warm_up > 0 ? ", after the warm-up" : "") << ")\n";
  return 0;
}

// The flags' bounds (docs/input_limits.md, "Flags"): a benchmark of no time
// has no rate, and the counts bound the memory a benchmark allocates.
void check_bench_flags(const BenchConfig& cfg) {
  if (!(cfg.seconds > 0.0 && cfg.seconds <= 3600.0)) {
    throw InputError("--seconds must be in (0, 3600], found " + std::to_string(cfg.seconds));
  }
  require_flag_in("--parked-cars", cfg.parked_cars, 0, sumo_limits::kMaxSlotsPerLot);
  require_flag_in("--envs", cfg.envs, 1, kMaxEnvs);
  require_flag_in("--threads", cfg.threads, 0, kMaxThreads);
  require_flag_in("--episodes", cfg.episodes, 1, kMaxEpisodesFlag);
  if (cfg.what == "clone") check_clone_flags(cfg.clone);
  if (cfg.what == "decide" && cfg.checkpoint.empty()) throw InputError("bench decide: --checkpoint RUN is required");
  if (!cfg.mask.empty() && cfg.what != "decide") throw InputError("bench: --mask: only decide drives the action mask");
  parse_mask_flag(cfg.mask, ActionMaskConfig{});
  static const char* const kKnown[] = {"generate", "sim", "env", "train", "plan", "clone", "decide"};
  if (std::find(std::begin(kKnown), std::end(kKnown), cfg.what) == std::end(kKnown)) {
    throw InputError("bench: unknown benchmark '" + cfg.what + "' (known: generate, sim, env, train, plan, clone, decide)");
  }
}

int run_bench(const BenchConfig& cfg) {
  if (cfg.what == "train") return bench_train(cfg);
  if (cfg.what == "generate") return bench_generate(cfg);
  if (cfg.what == "sim") return bench_sim(cfg);
  if (cfg.what == "env") return bench_env(cfg);
  if (cfg.what == "plan") {
    return bench_plan(cfg.scenario_set ? std::vector<std::string>{cfg.scenario_file} : cfg.tiers, cfg.episodes,
                      std::min(cfg.seconds, 0.5));
  }
  if (cfg.what == "decide") {
    return bench_decide(cfg.checkpoint, cfg.scenario_set ? std::vector<std::string>{cfg.scenario_file} : cfg.tiers,
                        cfg.episodes, cfg.mask);
  }
  if (cfg.what == "clone") {
    CloneBenchConfig c = cfg.clone;
    if (cfg.scenario_set) c.scenario_file = cfg.scenario_file;
    if (cfg.threads_set) c.threads = cfg.threads;
    return bench_clone(c);
  }
  return 1;  // check_bench_flags knows every benchmark
}

}  // namespace

CommandRun add_bench_command(CLI::App& app) {
  auto cfg = std::make_shared<BenchConfig>();
  app.add_option("what", cfg->what, "benchmark: generate | sim | env | train | plan | clone | decide")->capture_default_str();
  app.add_option("--scenario", cfg->scenario_file, "scenario spec (YAML); plan: one tier instead of the normal, complex and extreme tiers")
      ->capture_default_str()
      ->each([cfg](const std::string&) { cfg->scenario_set = true; });
  app.add_option("--episodes", cfg->episodes, "plan, decide: scenarios per tier")->capture_default_str();
  app.add_option("--checkpoint", cfg->checkpoint, "decide: a planner-free policy's run folder");
  app.add_option("--mask", cfg->mask, "decide: the action mask's settings, KEY=VALUE,... as parkrl eval --mask takes them");
  app.add_option("--demos", cfg->clone.demo_episodes, "clone: planner demonstrations (episodes)")->capture_default_str();
  app.add_option("--epochs", cfg->clone.epochs, "clone: behaviour-cloning epochs")->capture_default_str();
  app.add_option("--dagger", cfg->clone.dagger_rounds, "clone: DAgger rounds after cloning")->capture_default_str();
  app.add_flag("--guided", cfg->clone.guided, "clone: the guided observation (the planner's route ahead of the car)");
  app.add_option("--observation", cfg->clone.observation, "clone: ego | slot (without --guided)")->capture_default_str();
  app.add_option("--sensor", cfg->clone.sensor, "clone: a sensor preset instead of the scenario's (e.g. lidar120)");
  app.add_flag("--replan-teacher", cfg->clone.replan_teacher, "clone: labels from a fresh plan at the labelled states");
  app.add_flag("--standstill-teacher", cfg->clone.standstill_teacher,
               "clone: labels from a fresh plan made whenever the car stands");
  app.add_option("--replan-every", cfg->clone.replan_every, "clone: decisions between the replan teacher's plans")
      ->capture_default_str();
  app.add_flag("--gear-head", cfg->clone.gear_head,
               "clone: the gear head (a gear classification, a steering and a speed per gear) instead of the Gaussian mean");
  app.add_option("--lanes", cfg->clone.lanes, "clone: envs the episodes are split over")->capture_default_str();
  app.add_option("--dagger-episodes", cfg->clone.dagger_episodes, "clone: learner episodes per DAgger round")
      ->capture_default_str();
  app.add_option("--seconds", cfg->seconds, "time per case")->capture_default_str();
  app.add_option("--parked-cars", cfg->parked_cars, "sim: parked cars in the lot")->capture_default_str();
  app.add_option("--run", cfg->run_file, "train: run YAML")->capture_default_str();
  app.add_option("--envs", cfg->envs, "env: environments; train: per rank (default: the run's)")
      ->capture_default_str()
      ->each([cfg](const std::string&) { cfg->envs_set = true; });
  app.add_option("--threads", cfg->threads, "env, clone: threads")
      ->capture_default_str()
      ->each([cfg](const std::string&) { cfg->threads_set = true; });
  app.parse_complete_callback([cfg] { check_bench_flags(*cfg); });
  return [cfg] { return run_bench(*cfg); };
}

}  // namespace parkrl
