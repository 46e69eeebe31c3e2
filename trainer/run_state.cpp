#include "run_state.h"

#include <nlohmann/json.hpp>

#include <fstream>
#include <iostream>
#include <vector>

#include <unistd.h>

#include "core/error.h"
#include "core/json_text.h"
#include "core/stale_files.h"
#include "scenario/vehicle_presets.h"
#include "trainer/rl/rank_payload.h"
#include "trainer/widen_inputs.h"

namespace parkrl {

namespace fs = std::filesystem;
using Json = nlohmann::json;

namespace {

// The fields of a rank's own state: the agent's scalars and the env RNGs
// (unsigned 64-bit numbers as strings: JSON numbers are doubles to many readers).
Json rank_state(Agent& agent, const ParkingBatchEnv& env) {
  Json state;
  state["agent"] = Json::parse(agent.state_json());
  std::vector<std::string> rng;
  for (uint64_t w : env.rng_state()) rng.push_back(std::to_string(w));
  state["env_rng"] = rng;
  return state;
}

std::vector<uint64_t> read_env_rng(const Json& state, const std::string& file, int envs) {
  std::vector<uint64_t> rng;
  read_state_fields(file, [&] {
    if (!state.at("env_rng").is_array()) throw_input_error(file, 0, "env_rng must be a list");
  });
  for (const Json& w : state.at("env_rng")) rng.push_back(u64_from_string(w, file, "env_rng"));
  if (rng.size() != static_cast<size_t>(4 * envs)) throw_input_error(file, 0, "env RNG state does not match the env count");
  return rng;
}

// A process that was killed outright (SIGKILL, a power cut) while its new
// run replaced `run` leaves the old folder set aside as .NAME.replaced-PID.
// If the new run never wrote a checkpoint, the old folder comes back (it is
// the one a checkpoint exists for); otherwise the new run is the run and
// the set-aside folder goes. Folders of a live process are left alone.
void recover_set_aside(const fs::path& run, std::ostream& console) {
  const fs::path parent = run.has_parent_path() ? run.parent_path() : fs::path(".");
  const std::string prefix = "." + run.filename().string() + ".replaced-";
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(parent, ec)) {
    const std::string name = entry.path().filename().string();
    const std::optional<pid_t> pid = pid_in_name(name, prefix, {""});
    if (!pid || !left_by_dead_process(*pid)) continue;
    std::error_code ignored;
    if (!fs::exists(state_file(run))) {
      fs::remove_all(run, ignored);
      fs::rename(entry.path(), run, ignored);
      console << "train: put " << run.string() << " back from " << name << ": the run that was to replace it (pid "
              << *pid << ") ended before its first checkpoint\n";
    } else {
      fs::remove_all(entry.path(), ignored);
    }
  }
}

// Two sensor presets give a network the same inputs.
bool same_rays(const std::string& was_sensor, const std::string& sensor, const std::string& where) {
  const RayLayout a = ray_layout_preset(was_sensor, where);
  const RayLayout b = ray_layout_preset(sensor, where);
  return a.rays == b.rays && a.max_range_m == b.max_range_m;
}

}  // namespace

NewRunFolder::~NewRunFolder() {
  if (!pending_) return;
  std::error_code ignored;
  fs::remove_all(run_, ignored);
  if (!set_aside_.empty()) fs::rename(set_aside_, run_, ignored);
}

void NewRunFolder::start(fs::path run, fs::path set_aside) {
  run_ = std::move(run);
  set_aside_ = std::move(set_aside);
  pending_ = true;
}

void NewRunFolder::keep() {
  if (!pending_) return;
  pending_ = false;
  std::error_code ignored;
  if (!set_aside_.empty()) fs::remove_all(set_aside_, ignored);
}

ResumePoint prepare_run_folder(const fs::path& run, const TrainOptions& opt, Communicator& comm, NewRunFolder* fresh) {
  ResumePoint from;
  std::string folder_error;
  if (comm.root()) {
    try {
      recover_set_aside(run, opt.console != nullptr ? *opt.console : std::cerr);
      if (opt.resume) {
        from.checkpoint = load_checkpoint(run);
        from.state_json = from.checkpoint.state_json;
        int saved_ranks = 1;
        read_state_fields(state_file(run), [&] { saved_ranks = Json::parse(from.state_json).value("ranks", 1); });
        if (saved_ranks != comm.size()) {
          throw InputError(state_file(run) + ": written by " + std::to_string(saved_ranks) +
                           " rank(s); resume it with as many (started with " + std::to_string(comm.size()) + ")");
        }
      } else {
        if (fs::exists(run) && !opt.overwrite) {
          throw InputError(run.string() + ": already exists; choose another --out, pass --overwrite, or --resume it");
        }
        // The folder --overwrite replaces waits beside it until the first
        // checkpoint (a hidden sibling, as staged output folders are).
        fs::path set_aside;
        if (fs::exists(run)) {
          set_aside = run.parent_path() / ("." + run.filename().string() + ".replaced-" + std::to_string(::getpid()));
          fs::remove_all(set_aside);
          fs::rename(run, set_aside);
        }
        fs::create_directories(run);
        fresh->start(run, set_aside);
        std::ofstream(run / "config.yaml") << opt.config_text;
      }
    } catch (const InputError& e) {
      folder_error = e.what();
    }
  }
  comm.broadcast(&folder_error, 0);
  if (!folder_error.empty()) throw SharedInputError(folder_error);
  if (opt.resume && !comm.root()) {
    // The other ranks' own state (a shared file system holds the run folder).
    from.checkpoint = load_rank_checkpoint(run, comm.rank());
    Json state = Json::parse(load_checkpoint(run).state_json);
    const Json mine = Json::parse(from.checkpoint.state_json);
    state["agent"] = mine.at("agent");
    state["env_rng"] = mine.at("env_rng");
    from.state_json = state.dump();
  }
  return from;
}

RunCounters restore_run(const ResumePoint& from, const fs::path& run, int envs, Agent& agent, ParkingBatchEnv& env,
                        Curriculum& curriculum) {
  const std::string file = state_file(run);
  const Json state = Json::parse(from.state_json);
  RunCounters counters;
  std::string agent_state, curriculum_state;
  read_state_fields(file, [&] {
    agent_state = state.at("agent").dump();
    curriculum_state = state.at("curriculum").dump();
    counters.steps = integer_at<int64_t>(state, "step", file);
    counters.episodes = integer_at<int64_t>(state, "episodes", file);
  });
  agent.restore(from.checkpoint.tensors, agent_state, weights_file(run), file);
  env.set_rng_state(read_env_rng(state, file, envs));
  curriculum.set_state_json(curriculum_state, file);
  return counters;
}

Checkpoint load_warm_start(const TrainConfig& cfg) {
  Checkpoint from = load_checkpoint(cfg.init_from);
  const TrainConfig was = checkpoint_config(from.state_json, cfg.init_from);
  const std::string where = state_file(cfg.init_from);
  auto same = [&](const std::string& what, const std::string& theirs, const std::string& ours) {
    if (theirs != ours) {
      throw InputError(where + ": init_from's " + what + " '" + theirs + "' differs from this run's '" + ours + "'");
    }
  };
  same("algo", to_string(was.algo), to_string(cfg.algo));
  same("env.control", to_string(was.env.control), to_string(cfg.env.control));
  same("env.observation", to_string(was.env.observation), to_string(cfg.env.observation));
  // A sensor of other mount height, noise or dropout gives the network the
  // same inputs (the same rays and range), so a run may start from a
  // checkpoint trained with it: lidar120_low from lidar120, to see curbs.
  if (was.env.sensor != cfg.env.sensor &&
      (was.env.sensor.empty() || cfg.env.sensor.empty() || !same_rays(was.env.sensor, cfg.env.sensor, where))) {
    same("env.sensor", was.env.sensor, cfg.env.sensor);
  }
  same("env.steer_input", to_string(was.env.steer_input), to_string(cfg.env.steer_input));
  same("env.speed_input", to_string(was.env.speed_input), to_string(cfg.env.speed_input));
  // More inputs than the checkpoint's, appended: apply_warm_start widens it.
  if (widens_inputs(was.env, cfg.env, where) && cfg.algo != Algo::kPpo) {
    throw InputError(where + ": init_from onto more inputs (env.ray_velocities, env.pose_history_steps) needs algo: ppo");
  }
  return from;
}

void apply_warm_start(const Checkpoint& from, const fs::path& init_dir, const std::string& vehicle,
                      const EnvConfig& env, int observation_size, Agent& agent) {
  const std::string file = state_file(init_dir);
  std::string agent_state, was_vehicle;
  read_state_fields(file, [&] {
    const Json state = Json::parse(from.state_json);
    agent_state = state.at("agent").dump();
    was_vehicle = state.value("vehicle", std::string());
  });
  if (!was_vehicle.empty() && was_vehicle != vehicle) {
    throw InputError(file + ": init_from's vehicle '" + was_vehicle + "' differs from this run's '" + vehicle + "'");
  }
  const EnvConfig was = checkpoint_config(from.state_json, init_dir).env;
  if (!widens_inputs(was, env, file)) {
    agent.restore(from.tensors, agent_state, weights_file(init_dir), file);
    return;
  }
  int was_observation_size = 0;
  read_state_fields(file, [&] {
    was_observation_size = integer_at<int>(Json::parse(from.state_json), "observation_size", file);
  });
  TensorMap wide = from.tensors;
  widen_ppo_inputs(widened_input_columns(was, was_observation_size, env, observation_size, file), &wide,
                   &agent_state, file);
  agent.restore(wide, agent_state, weights_file(init_dir), file);
}

void save_run_checkpoint(const fs::path& run, const TrainConfig& cfg, const std::string& config_text,
                         const RunCounters& counters, Agent& agent, ParkingBatchEnv& env, Curriculum& curriculum,
                         Communicator& comm) {
  std::string mine;
  if (!comm.root()) {
    PayloadWriter w;
    w.put_bytes(safetensors_bytes(agent.tensors()));
    w.put_bytes(rank_state(agent, env).dump());
    mine = w.bytes();
  }
  const std::vector<std::string> parts = comm.size() > 1 ? comm.gather(mine, 0) : std::vector<std::string>{};
  if (!comm.root()) return;
  Json state = rank_state(agent, env);
  state["format"] = kCheckpointFormat;
  state["algo"] = to_string(cfg.algo);
  state["step"] = counters.steps;
  state["total_steps"] = cfg.total_steps;
  state["episodes"] = counters.episodes;
  // Relative to the run folder, so that a checkpoint's bytes do not depend
  // on where the repository is; checkpoint_config() resolves it there (an
  // absolute path, from an older checkpoint, resolves to itself).
  state["config_file"] =
      cfg.file.empty() ? std::string() : fs::absolute(cfg.file).lexically_relative(fs::absolute(run)).generic_string();
  state["config_yaml"] = config_text;
  state["observation_size"] = env.observation_size();
  state["action_size"] = env.action_size();
  state["curriculum"] = Json::parse(curriculum.state_json());
  state["lesson"] = curriculum.lesson_name(curriculum.lesson());
  // The vehicle the policy drove (eval refuses another: its kinematics and
  // footprint are part of what the policy learned).
  state["vehicle"] = driven_vehicle(cfg.env, curriculum.vehicle_preset());
  std::vector<RankCheckpoint> others;
  for (size_t r = 1; r < parts.size(); ++r) {
    PayloadReader reader(parts[r]);
    RankCheckpoint rank;
    rank.weights_bytes = reader.get_bytes();
    rank.state_json = reader.get_bytes();
    others.push_back(std::move(rank));
  }
  save_checkpoint(run, agent.tensors(), state.dump(), others);
}

}  // namespace parkrl
