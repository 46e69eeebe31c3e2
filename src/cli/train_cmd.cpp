// parkrl train: reads a run YAML, applies the flags, trains, prints
// progress. SIGINT writes a checkpoint and exits cleanly; --resume continues
// a run folder from its checkpoint.
#include <CLI/CLI.hpp>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>

#include "cli/commands.h"
#include "cli/flag_checks.h"
#include "core/error.h"
#include "core/text_file.h"
#include "trainer/rl/communicator.h"
#include "trainer/trainer.h"

namespace parkrl {

namespace {

std::atomic<bool> g_stop{false};
extern "C" void on_sigint(int) { g_stop.store(true); }

struct TrainFlags {
  std::string config_file;
  std::string algo;
  std::string reward;
  // Unset: the run file's (or the checkpoint's) value.
  std::optional<int64_t> seed;
  std::optional<int64_t> steps;
  std::optional<int> envs;
  std::optional<int> threads;
  // A checkpoint folder to start from instead of the run file's init_from,
  // so that a chain of runs can write every stage into one folder.
  std::string init_from;
  std::string out_dir;
  bool resume = false;
  bool overwrite = false;
};

// The run file's bounds on the same keys (docs/input_limits.md), named by
// flag: the flags are checked here, before the run file is read.
void check_train_flags(const TrainFlags& f) {
  if (f.resume) {
    if (!f.reward.empty() || !f.algo.empty() || f.seed || f.envs || !f.init_from.empty()) {
      throw InputError("--reward, --algo, --seed, --envs and --init-from cannot change on --resume");
    }
    if (f.out_dir.empty()) throw InputError("--resume needs --out (the run folder to continue)");
  } else if (f.config_file.empty()) {
    throw InputError("--config is required (a run YAML, e.g. scenarios/runs/rarlap_ppo.yaml)");
  }
  if (!f.reward.empty()) parse_reward_kind(f.reward, "--reward");
  if (!f.algo.empty() && f.algo != "ppo" && f.algo != "sac") {
    throw InputError("--algo: unknown algorithm '" + f.algo + "' (known: ppo, sac)");
  }
  if (f.seed) require_flag_in("--seed", *f.seed, 0, kMaxSeed);
  if (f.steps) require_flag_in("--steps", *f.steps, 1, kMaxTotalSteps);
  if (f.envs) require_flag_in("--envs", *f.envs, 1, kMaxEnvs);
  if (f.threads) require_flag_in("--threads", *f.threads, 0, kMaxThreads);
}

int run_train(const TrainFlags& f) {
  TrainConfig cfg;
  std::string text;
  if (f.resume) {
    cfg = checkpoint_config(f.out_dir, &text);
    // The thread count changes speed only, never bytes (the determinism tests).
    if (f.threads) cfg.threads = *f.threads;
  } else {
    text = read_text_file(f.config_file);
    // Flags become part of the saved configuration, so that --resume and
    // eval see exactly what ran.
    std::string extra;
    if (!f.algo.empty()) extra += "\nalgo: " + f.algo;
    if (!f.reward.empty()) extra += "\nreward: " + f.reward;
    if (f.seed) extra += "\nseed: " + std::to_string(*f.seed);
    if (f.envs) extra += "\nenvs: " + std::to_string(*f.envs);
    if (f.threads) extra += "\nthreads: " + std::to_string(*f.threads);
    if (f.steps) extra += "\ntotal_steps: " + std::to_string(*f.steps);
    // Absolute, because the run file's own init_from is read relative to it.
    if (!f.init_from.empty()) extra += "\ninit_from: " + std::filesystem::absolute(f.init_from).lexically_normal().string();
    if (!extra.empty()) {
      // The overrides replace the file's top-level keys in the saved text.
      std::string merged;
      std::istringstream lines(text);
      std::string line;
      while (std::getline(lines, line)) {
        bool replaced = false;
        for (const char* key : {"algo:", "reward:", "seed:", "envs:", "threads:", "total_steps:", "init_from:"}) {
          if (line.rfind(key, 0) == 0 && extra.find(std::string("\n") + key) != std::string::npos) replaced = true;
        }
        if (!replaced) merged += line + "\n";
      }
      text = merged + "# parkrl train flags:" + extra + "\n";
    }
    cfg = parse_train_config(text, f.config_file);
  }
  const std::string out = f.out_dir.empty() ? "runs/" + cfg.name : f.out_dir;
  // Under mpirun every rank runs this; rank 0 speaks and writes.
  Communicator& comm = process_communicator();
  const bool root = comm.root();
  if (root) {
    std::printf("train: %s, %s, %s reward, %d envs on %d threads%s, %lld steps -> %s\n", cfg.name.c_str(),
                to_string(cfg.algo), to_string(cfg.env.reward), cfg.envs, cfg.threads,
                comm.size() > 1 ? (" per rank, " + std::to_string(comm.size()) + " MPI ranks").c_str() : "",
                static_cast<long long>(f.steps.value_or(cfg.total_steps)), out.c_str());
  }
  TrainOptions opt;
  opt.out_dir = out;
  opt.resume = f.resume;
  opt.overwrite = f.overwrite;
  opt.total_steps_override = f.resume ? f.steps.value_or(0) : 0;
  opt.stop = &g_stop;
  opt.console = &std::cout;
  opt.config_text = text;
  opt.comm = &comm;
  std::signal(SIGINT, on_sigint);
  const TrainResult r = train(cfg, opt);
  std::signal(SIGINT, SIG_DFL);
  if (!root) return 0;
  std::printf("train: %s at step %lld after %.1f s (%.0f steps/s): success %.2f, collision %.2f, return %.1f over the last episodes; checkpoint in %s/checkpoint\n",
              r.interrupted ? "interrupted" : "done", static_cast<long long>(r.steps), r.wall_s, r.steps_per_s,
              r.success_rate, r.collision_rate, r.return_mean, out.c_str());
  if (r.interrupted) std::printf("train: continue with: parkrl train --resume --out %s\n", out.c_str());
  return 0;
}

}  // namespace

CommandRun add_train_command(CLI::App& app) {
  auto f = std::make_shared<TrainFlags>();
  app.add_option("--config", f->config_file, "run YAML (scenarios/runs/*.yaml)");
  app.add_option("--algo", f->algo, "ppo | sac (overrides the config)");
  app.add_option("--reward", f->reward, "gor | dpr | mar | pose (overrides the config)");
  app.add_option("--seed", f->seed, "run seed (overrides the config)");
  app.add_option("--steps", f->steps, "env steps to train (overrides the config)");
  app.add_option("--envs", f->envs, "parallel environments (overrides the config)");
  app.add_option("--threads", f->threads, "environment threads, 0 = one per core (overrides the config)");
  app.add_option("--init-from", f->init_from, "checkpoint folder to start from (overrides the config's init_from)");
  app.add_option("--out", f->out_dir, "run folder (default runs/<name>)");
  app.add_flag("--resume", f->resume, "continue the run folder from its checkpoint");
  app.add_flag("--overwrite", f->overwrite, "replace an existing run folder");
  app.parse_complete_callback([f] { check_train_flags(*f); });
  return [f] { return run_train(*f); };
}

}  // namespace parkrl
