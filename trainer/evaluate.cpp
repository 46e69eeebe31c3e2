#include "trainer/evaluate.h"

#include <nlohmann/json.hpp>

#include "core/error.h"
#include "core/rng.h"
#include "env/parking_env.h"
#include "trainer/checkpoint.h"
#include "trainer/trainer.h"

namespace parkrl {

namespace {
// Training draws scenario seeds from Rng::stream(run seed, env id); evaluation
// from streams of (seed ^ this), which training never uses.
constexpr uint64_t kEvalDomain = 0xe7a1'5eed'0000'0000ULL;
}  // namespace

std::vector<EvalEpisode> evaluate(Agent& agent, const EnvConfig& env_cfg, const ScenarioSpec& spec, int episodes,
                                  uint64_t seed) {
  auto sampler = std::make_shared<GeneratorSampler>(std::make_shared<const ScenarioGenerator>(spec, seed));
  ParkingEnv env(env_cfg, sampler, seed);
  env.set_recording(true);
  std::vector<float> obs(env.spec().observation_size), action(env.spec().action_size);
  std::vector<EvalEpisode> out;
  for (int i = 0; i < episodes; ++i) {
    const uint64_t scenario_seed = Rng::stream(seed ^ kEvalDomain, static_cast<uint64_t>(i)).next_u64();
    const Scenario sc = sampler->sample(scenario_seed);
    env.reset_to(sc, scenario_seed, obs.data());
    StepResult r;
    while (!r.terminated && !r.truncated) {
      agent.act_deterministic(obs.data(), 1, action.data());
      r = env.step(action.data(), obs.data());
    }
    EvalEpisode e;
    e.episode = env.episode();
    e.scenario = sc;
    e.success = r.info.success;
    e.collision = r.info.collision && !r.info.success;
    e.out_of_bounds = r.info.out_of_bounds && !r.info.success;
    e.timeout = r.truncated;
    e.steps = r.info.episode_length;
    out.push_back(std::move(e));
  }
  return out;
}

LoadedPolicy load_policy(const std::filesystem::path& run_dir) {
  LoadedPolicy p;
  p.config = checkpoint_config(run_dir);
  const Checkpoint ck = load_checkpoint(run_dir);
  const nlohmann::json state = nlohmann::json::parse(ck.state_json);
  p.observation_size = state.at("observation_size").get<int>();
  p.agent = make_agent(p.config, p.observation_size, state.at("action_size").get<int>());
  p.agent->restore(ck.tensors, state.at("agent").dump(), (checkpoint_dir(run_dir) / "model.safetensors").string());
  return p;
}

}  // namespace parkrl
