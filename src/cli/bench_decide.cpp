#include "cli/bench_decide.h"

#include <Eigen/Core>

#include <chrono>
#include <cstdio>

#include "cli/mask_flag.h"
#include "core/error.h"
#include "plan/checked_generator.h"
#include "env/held_out_seeds.h"
#include "env/controller.h"
#include "env/action_map.h"
#include "env/action_mask.h"
#include "env/observation.h"
#include "env/parking_env.h"
#include "plan/hybrid_astar.h"
#include "scenario/spec_yaml.h"
#include "scenario/vehicle_presets.h"
#include "sim/ray_scanner.h"
#include "trainer/evaluate.h"
#include "trainer/stats/stats.h"

namespace parkrl {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

constexpr uint64_t kEvalSeed = 1000;  // parkrl eval's default: the tiers table's scenarios

// The policy as a controller that also times each decision as a car makes
// it: a ray scan, the observation and one forward pass, on one core. The env
// steps on its own observation (its scanner's noise stream), so the timed
// copy changes nothing in the episode.
class DecisionTimer : public Controller {
 public:
  DecisionTimer(LoadedPolicy& policy, const EnvConfig& env_cfg, const RayLayout& layout, RayScanner& scanner,
                std::vector<double>* decide_us)
      : policy_(policy), env_cfg_(env_cfg), layout_(layout), scanner_(scanner), decide_us_(decide_us) {}
  void reset(const ParkingEnv&) override {}
  void act(const ParkingEnv& env, const float* observation, float* action) override {
    const int act_n = env.spec().action_size;
    timed_obs_.resize(env.spec().observation_size);
    timed_action_.resize(act_n);
    const auto t0 = Clock::now();
    scanner_.scan(env.world(), &scan_);
    const ObservationInput in{&env.world().state(), &env.world().scenario().target, &scan_, &env.vehicle(), &env_cfg_,
                              env.last_action().data(), act_n, &env.last_stop_pose()};
    build_observation(env_cfg_.observation, in, timed_obs_.data());
    env.write_extra_inputs(scan_, timed_obs_.data());
    policy_.agent->act_deterministic(timed_obs_.data(), 1, timed_action_.data());
    if (env_cfg_.action_mask.enabled && act_n == 2) {  // the mask is part of a masked policy's decision
      masked_speed_m_s_ = mask_command_at(scan_, layout_, env.world().scenario(), env.vehicle(), env_cfg_.action_mask,
                                          env.world().state(), full_action_steer_rad(env.vehicle(), timed_action_[0]),
                                          full_action_speed_m_s(env_cfg_, timed_action_[1]), env_cfg_.control_period_s)
                              .speed_m_s;
    }
    decide_us_->push_back(1e6 * seconds_since(t0));
    policy_.agent->act_deterministic(observation, 1, action);
  }

 private:
  LoadedPolicy& policy_;
  const EnvConfig& env_cfg_;
  const RayLayout& layout_;
  RayScanner& scanner_;
  Scan scan_;
  std::vector<float> timed_obs_, timed_action_;
  volatile double masked_speed_m_s_ = 0.0;  // kept, so the timed mask is not optimised away
  std::vector<double>* decide_us_;
};

}  // namespace

int bench_decide(const std::string& checkpoint, const std::vector<std::string>& spec_files, int episodes,
                 const std::string& mask) {
  LoadedPolicy policy = load_policy(checkpoint);
  policy.config.env.action_mask = parse_mask_flag(mask, policy.config.env.action_mask);
  const EnvConfig& env_cfg = policy.config.env;
  if (env_cfg.observation == ObservationKind::kGuided) {
    throw InputError("bench decide: the checkpoint in " + checkpoint +
                     " sees the planner's route (observation 'guided'); its decisions include planning");
  }
  Eigen::setNbThreads(1);  // one core, as a car's computer would give it
  std::printf("%-18s %9s %10s %10s %9s %12s %12s %9s\n", "tier", "decisions", "median us", "p99 us", "planned",
              "plan med ms", "plan p95 ms", "ratio");
  for (const std::string& file : spec_files) {
    const ScenarioSpec spec = load_scenario_spec(file);
    auto sampler = std::make_shared<GeneratorSampler>(make_generator(spec, kEvalSeed));
    ParkingEnv env(env_cfg, sampler, kEvalSeed);
    if (env.spec().observation_size != policy.observation_size) {
      throw InputError("bench decide: '" + file + "' gives " + std::to_string(env.spec().observation_size) +
                       " observations, the checkpoint in " + checkpoint + " expects " +
                       std::to_string(policy.observation_size));
    }
    const RayLayout layout = ray_layout_preset(env_cfg.sensor.empty() ? spec.sensor : env_cfg.sensor, file);
    RayScanner scanner(layout);
    std::vector<float> obs(env.spec().observation_size);
    std::vector<double> decide_us, plan_ms;
    DecisionTimer timer(policy, env_cfg, layout, scanner, &decide_us);
    int planned = 0;
    for (int i = 0; i < episodes; ++i) {
      const uint64_t scenario_seed = eval_scenario_seed(kEvalSeed, i);
      const Scenario sc = sampler->sample(scenario_seed);
      env.reset_to(sc, scenario_seed, obs.data());
      rollout(env, timer, obs.data());
      // The planner on the same scenario, grid heuristic and buckets included.
      const auto t0 = Clock::now();
      const HybridAStar planner(sc, env.vehicle());
      planned += planner.plan(sc.start).found ? 1 : 0;
      plan_ms.push_back(1e3 * seconds_since(t0));
    }
    const double median = nearest_rank_quantile(decide_us, 0.5);
    const double p99 = nearest_rank_quantile(decide_us, 0.99);
    const double plan_median = nearest_rank_quantile(plan_ms, 0.5);
    const double plan_p95 = nearest_rank_quantile(plan_ms, 0.95);
    std::printf("%-18s %9zu %10.1f %10.1f %8d%% %12.1f %12.1f %8.0fx\n", spec.name.c_str(), decide_us.size(), median,
                p99, 100 * planned / episodes, plan_median, plan_p95, p99 > 0.0 ? 1e3 * plan_median / p99 : 0.0);
  }
  std::printf("(a decision: ray scan, observation, the actor's forward pass and the action mask if the run has one, on one "
              "core; ratio: the planner's "
              "median over the decision's p99)\n");
  return 0;
}

}  // namespace parkrl
