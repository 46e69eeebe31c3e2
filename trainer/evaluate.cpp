#include "trainer/evaluate.h"

#include <nlohmann/json.hpp>

#include "core/error.h"
#include "core/json_text.h"
#include "core/rng.h"
#include "plan/checked_generator.h"
#include "env/controller.h"
#include "env/held_out_seeds.h"
#include "env/parking_env.h"
#include "env/shot_assist.h"
#include "trainer/io/checkpoint.h"
#include "trainer/trainer.h"

namespace parkrl {

std::vector<EvalEpisode> evaluate(LoadedPolicy& policy, const ScenarioSpec& spec, const EvalOptions& opt) {
  const uint64_t seed = opt.seed;
  const std::string vehicle = driven_vehicle(policy.config.env, spec.vehicle);
  if (!policy.vehicle.empty() && vehicle != policy.vehicle) {
    throw_input_error(spec.file, spec.line_of("vehicle"),
                      "key 'vehicle': '" + vehicle + "' is not the vehicle the checkpoint in " +
                          policy.run_dir.string() + " was trained with ('" + policy.vehicle + "')");
  }
  auto sampler = std::make_shared<GeneratorSampler>(make_generator(spec, seed));
  ParkingEnv env(policy.config.env, sampler, seed);
  if (env.spec().observation_size != policy.observation_size) {
    throw InputError("scenario '" + spec.name + "' gives " + std::to_string(env.spec().observation_size) +
                     " observations (sensor '" + spec.sensor + "'), the checkpoint in " + policy.run_dir.string() +
                     " expects " + std::to_string(policy.observation_size));
  }
  env.set_recording(true);
  Agent& agent = *policy.agent;
  Rng action_rng = Rng::stream(seed ^ kEvalSeedDomain, 0xac7'0000ULL);
  std::vector<float> obs(env.spec().observation_size);
  if (opt.shot_assist && policy.config.env.control != ControlMode::kFull) {
    throw InputError("--shot-assist drives the full control mode; the checkpoint in " + policy.run_dir.string() +
                     " was trained in rarlap mode");
  }
  ObservationPolicy policy_controller([&](const float* o, float* a) {
    if (opt.deterministic) {
      agent.act_deterministic(o, 1, a);
    } else {
      agent.act_sampled(o, 1, action_rng, a);
    }
  });
  StallEscape escape(policy_controller, opt.stall_escape);
  Controller& policy_part = opt.stall_escape.enabled ? static_cast<Controller&>(escape) : policy_controller;
  ShotAssisted assisted(policy_part);
  Controller& controller = opt.shot_assist ? static_cast<Controller&>(assisted) : policy_part;
  std::vector<EvalEpisode> out;
  for (int i = 0; i < opt.episodes; ++i) {
    const uint64_t scenario_seed = eval_scenario_seed(seed, i);
    const Scenario sc = sampler->sample(scenario_seed);
    env.reset_to(sc, scenario_seed, obs.data());
    const StepResult r = rollout(env, controller, obs.data());
    EvalEpisode e;
    e.episode = env.episode();
    e.scenario = sc;
    e.success = r.info.success;
    e.collision = r.info.collision && !r.info.success;
    e.out_of_bounds = r.info.out_of_bounds && !r.info.success;
    e.timeout = r.truncated;
    e.steps = r.info.episode_length;
    if (opt.shot_assist) {
      const ShotAssist& a = assisted.assist();
      e.shot_from_step = a.took_over_at_step();
      e.shots = a.shots();
      e.shots_given_up = a.given_up();
      e.shot_finished = a.driving();
    }
    if (opt.stall_escape.enabled) e.stall_escapes = escape.escapes();
    out.push_back(std::move(e));
  }
  return out;
}

LoadedPolicy load_policy(const std::filesystem::path& run_dir) {
  LoadedPolicy p;
  p.run_dir = run_dir;
  const Checkpoint ck = load_checkpoint(run_dir);  // read and checked once
  p.config = checkpoint_config(ck.state_json, run_dir, &p.config_yaml);
  const nlohmann::json state = nlohmann::json::parse(ck.state_json);
  int& action_size = p.action_size;
  std::string agent_state;
  read_state_fields(state_file(run_dir), [&] {
    p.observation_size = integer_at<int>(state, "observation_size", state_file(run_dir));
    action_size = integer_at<int>(state, "action_size", state_file(run_dir));
    agent_state = state.at("agent").dump();
    p.vehicle = state.value("vehicle", std::string());
  });
  // Checked before the networks are allocated: the env's sizes are far smaller.
  if (p.observation_size < 1 || p.observation_size > 100000 || action_size < 1 || action_size > 64) {
    throw_input_error(state_file(run_dir), 0, "observation_size " + std::to_string(p.observation_size) + " or action_size " +
                                                  std::to_string(action_size) + " out of range");
  }
  p.agent = make_agent(p.config, p.observation_size, action_size);
  p.agent->restore(ck.tensors, agent_state, weights_file(run_dir), state_file(run_dir));
  // A CRC proves the bytes are the ones written, not that they are numbers.
  if (!p.agent->finite()) throw_input_error(weights_file(run_dir), 0, "holds weights that are not finite (NaN or inf)");
  return p;
}

}  // namespace parkrl
