// Data-parallel training checks, run by tests/mpi/mpi_test.sh under
// `mpirun -np 2` (a plain program, not GoogleTest: every rank runs it and
// rank 0 reports). Exit status 0 when every check holds.
//   1. PPO and SAC on a probe env: the weights are bitwise identical on both
//      ranks after N updates.
//   2. With the same global batch (2 ranks x 4 envs vs 1 process x 8 envs),
//      the K = 2 value-loss curve and final return match the single-process
//      run's within tolerance.
//   3. train() end to end on the paper's scene with 2 ranks: a run stopped
//      at a checkpoint and resumed equals the uninterrupted run, on both
//      ranks' checkpoint files.
#include <cmath>
#include <cstring>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "core/rng.h"
#include "core/text_file.h"
#include "support/probe_envs.h"
#include "trainer/io/checkpoint.h"
#include "trainer/io/crc32c.h"
#include "trainer/rl/communicator.h"
#include "trainer/rl/ppo.h"
#include "trainer/rl/sac.h"
#include "trainer/trainer.h"

namespace parkrl {
namespace {

int failures = 0;
void expect(bool ok, const std::string& what) {
  if (!ok) {
    std::printf("FAIL: %s\n", what.c_str());
    ++failures;
  }
}

PpoConfig probe_ppo(int rollout_steps, int minibatch) {
  PpoConfig c;
  c.rollout_steps = rollout_steps;
  c.minibatch_size = minibatch;
  c.epochs = 4;
  c.gamma = 0.9;
  c.learning_rate = {Schedule::Kind::kConstant, 3e-3, 3e-3};
  c.hidden_units = 16;
  c.init_log_std = -0.5;
  return c;  // observation normalisation and reward scaling on: they are synced too
}

struct Curve {
  std::vector<double> value_loss;
  double final_return = 0.0;  // mean reward of the last 20 iterations
  uint32_t checksum = 0;
};

// PPO on the identity probe (reward -(a - x)^2) with `envs` envs on this
// process's share of the ranks in `comm`.
Curve ppo_identity(Communicator& comm, int envs, int minibatch, int iterations) {
  ProbeEnv env(Probe::kIdentity, envs, Rng::stream(11, 100 + comm.rank()).next_u64());
  Ppo ppo(probe_ppo(32, minibatch), 1, 1, 5);
  ppo.set_communicator(&comm);
  if (comm.rank() > 0) ppo.rng() = Rng(Rng::stream(5, comm.rank()).next_u64());
  env.reset();
  Curve c;
  double reward_sum = 0.0, count = 0.0;
  for (int i = 0; i < iterations; ++i) {
    EpisodeStats eps;
    const PpoUpdateStats s = ppo.iterate(env, static_cast<double>(i) / iterations, &eps);
    c.value_loss.push_back(s.value_loss);
    if (i >= iterations - 20) {
      double sums[2] = {eps.return_sum, static_cast<double>(eps.episodes)};
      comm.sum(sums, 2);
      reward_sum += sums[0];
      count += sums[1];
    }
  }
  c.final_return = reward_sum / count;
  c.checksum = crc32c(ppo.params().data(), ppo.params().size() * sizeof(float));
  return c;
}

uint32_t sac_identity(Communicator& comm, int iterations) {
  SacConfig cfg;
  cfg.batch_size = 32;
  cfg.buffer_size = 4000;
  cfg.learning_starts = 64;
  cfg.hidden_units = 16;
  cfg.steps_per_update = 2;
  ProbeEnv env(Probe::kIdentity, 4, Rng::stream(11, 200 + comm.rank()).next_u64());
  Sac sac(cfg, 1, 1, 5);
  sac.set_communicator(&comm);
  if (comm.rank() > 0) sac.rng() = Rng(Rng::stream(5, comm.rank()).next_u64());
  env.reset();
  int64_t steps = 0;
  for (int i = 0; i < iterations; ++i) {
    sac.iterate(env, steps, nullptr);
    steps += 4 * comm.size();
  }
  Crc32c crc;
  crc.update(sac.params().data(), sac.params().size() * sizeof(float));
  crc.update(&sac.log_alpha(), sizeof(float));
  return crc.value();
}

// Every rank's value, on every rank.
std::vector<uint32_t> everyone(Communicator& comm, uint32_t mine) {
  std::vector<uint32_t> out;
  for (const std::string& b : comm.all_gather(std::string(reinterpret_cast<const char*>(&mine), sizeof(mine)))) {
    uint32_t v = 0;
    std::memcpy(&v, b.data(), sizeof(v));
    out.push_back(v);
  }
  return out;
}

std::string tiny_run(const std::string& algo, const std::string& scenario) {
  return "name: tiny\nalgo: " + algo + "\nscenario: " + scenario +
         "\nenv: {control: rarlap, observation: rarlap, reward: mar, max_steps: 50, ray_collision_m: 0.2}"
         "\nppo: {buffer_size: 64, minibatch_size: 32, epochs: 2, hidden_units: 16, learning_rate: 1.0e-3,"
         " learning_rate_schedule: linear}"
         "\nsac: {batch_size: 32, buffer_size: 2000, learning_starts: 64, hidden_units: 16, steps_per_update: 2}"
         "\nenvs: 4\nthreads: 1\nseed: 3\ntotal_steps: 1024\ncheckpoint_every_steps: 512\nlog_every_steps: 256\n";
}

TrainResult run(Communicator& comm, const std::string& text, const std::filesystem::path& dir, int64_t stop_after,
                bool resume) {
  TrainOptions opt;
  opt.out_dir = dir;
  opt.overwrite = !resume;
  opt.resume = resume;
  opt.stop_after_steps = stop_after;
  opt.config_text = text;
  opt.comm = &comm;
  return train(parse_train_config(text, "tiny.yaml"), opt);
}

int main_impl(int argc, char** argv) {
  Communicator& comm = process_communicator();
  const bool root = comm.root();
  if (comm.size() != 2) {
    if (root) std::printf("FAIL: run me with mpirun -np 2 (got %d ranks)\n", comm.size());
    return 1;
  }
  const std::string source = argc > 1 ? argv[1] : ".";
  const std::filesystem::path tmp = argc > 2 ? argv[2] : std::filesystem::temp_directory_path().string();

  // 1 + 2. PPO: identical weights; K = 2 x 4 envs vs K = 1 x 8 envs.
  const int iterations = 120;
  const Curve two = ppo_identity(comm, 4, 32, iterations);
  const std::vector<uint32_t> sums = everyone(comm, two.checksum);
  expect(sums[0] == sums[1], "PPO weights differ between the ranks");
  if (root) {
    Curve one = ppo_identity(single_process(), 8, 64, iterations);
    // The curves in blocks of 10 updates: the rollouts differ (other env
    // seeds), so single updates are noisy; the trend must agree.
    double diff = 0.0, scale = 0.0;
    std::string blocks;
    for (size_t b = 0; b + 10 <= one.value_loss.size(); b += 10) {
      double m1 = 0.0, m2 = 0.0;
      for (size_t i = b; i < b + 10; ++i) {
        m1 += one.value_loss[i] / 10;
        m2 += two.value_loss[i] / 10;
      }
      diff += std::abs(m1 - m2);
      scale += m1;
      char cell[48];
      std::snprintf(cell, sizeof(cell), " %.3g/%.3g", m1, m2);
      blocks += cell;
    }
    const double rel = diff / scale;
    std::printf("ppo identity probe, %d updates: value loss K1/K2 per 10 updates:%s; curves differ by %.1f %%; "
                "final mean reward K1 %.4f, K2 %.4f (optimum 0, random -0.667)\n",
                iterations, blocks.c_str(), 100 * rel, one.final_return, two.final_return);
    expect(rel < 0.25, "K = 2 value-loss curve is more than 25 % from K = 1's");
    expect(std::abs(one.final_return - two.final_return) < 0.05, "K = 2 final reward is not within 0.05 of K = 1's");
    expect(two.final_return > -0.1, "K = 2 did not learn the identity");
  }
  const std::vector<uint32_t> sac_sums = everyone(comm, sac_identity(comm, 300));
  expect(sac_sums[0] == sac_sums[1], "SAC weights differ between the ranks");

  // 3. train(): resume == uninterrupted with 2 ranks, both ranks' files
  // (for SAC they hold each rank's own replay buffer).
  for (const std::string algo : {"ppo", "sac"}) {
    const std::string text = tiny_run(algo, source + "/scenarios/rarlap.yaml");
    run(comm, text, tmp / (algo + "_whole"), 0, false);
    const TrainResult first = run(comm, text, tmp / (algo + "_parts"), 512, false);
    expect(first.interrupted && first.steps == 512, algo + ": the first part did not stop at step 512");
    const TrainResult second = run(comm, text, tmp / (algo + "_parts"), 0, true);
    expect(second.steps == 1024, algo + ": the resumed run did not finish at step 1024");
    if (root) {
      for (const char* f : {"model.safetensors", "rank_1.safetensors", "rank_1.json"}) {
        const std::string a = read_text_file((tmp / (algo + "_whole") / "checkpoint" / f).string());
        const std::string b = read_text_file((tmp / (algo + "_parts") / "checkpoint" / f).string());
        expect(!a.empty() && a == b, algo + ": resumed checkpoint file " + f + " differs from the uninterrupted run's");
      }
    }
  }
  double total = failures;
  comm.sum(&total, 1);
  if (root) std::printf("%s: %d failure(s)\n", total == 0 ? "ok" : "FAILED", static_cast<int>(total));
  return total == 0 ? 0 : 1;
}

}  // namespace
}  // namespace parkrl

int main(int argc, char** argv) {
  try {
    return parkrl::main_impl(argc, argv);
  } catch (const std::exception& e) {
    std::printf("FAIL: %s\n", e.what());
    parkrl::abort_job(1);
    return 1;
  }
}
