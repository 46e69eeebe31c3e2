// Imitation before reinforcement learning: the expert (the env's route
// guide for the `guided` observation, else the planner driver) drives
// episodes on every level of the run's curriculum; PPO's actor is fitted to
// its actions (behaviour cloning), then DAgger rounds let the learner drive
// and label every state it visits with the expert's action. The result is
// a warm start for PPO; with a small step budget it is the policy.
// Deterministic for a seed; every rank of an MPI run computes the same.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "trainer/curriculum.h"
#include "trainer/rl/ppo.h"
#include "trainer/train_config.h"

namespace parkrl {

struct ImitationRound {
  int round = 0;            // 0: behaviour cloning on the demonstrations
  int episodes = 0;         // driven in this round
  int parked = 0;           // ... of which ended parked
  int decisions = 0;        // rows in the data after the round
  double mse = 0.0;         // the actor's mean squared error on them after fitting
  double wall_s = 0.0;
};

// Called after each round with the policy as fitted so far (a benchmark evaluates it there).
using AfterImitationRound = std::function<void(const ImitationRound& round, Ppo& ppo)>;

// Runs cfg.imitation on `ppo`; one line per round on `console` (may be null).
std::vector<ImitationRound> imitate(const TrainConfig& cfg, std::shared_ptr<const Curriculum> curriculum, Ppo& ppo,
                                    uint64_t seed, std::ostream* console, const AfterImitationRound& after_round = {});

// The rounds as `imitation.csv` in a run folder, and back (InputError with
// file and line on a damaged file).
void write_imitation_log(const std::string& file, const std::vector<ImitationRound>& rounds);
std::vector<ImitationRound> read_imitation_log(const std::string& file);

}  // namespace parkrl
