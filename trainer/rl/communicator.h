// Communicator: what data-parallel training needs from the ranks of a job -
// sums, maxima, broadcasts and gathers - so that PPO, SAC and the training
// loop do not know MPI. One process is rank 0 of 1, and every call is then a
// no-op; trainer/rl/mpi_communicator.h implements it over MPI (OpenMPI).
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/error.h"

namespace parkrl {

class Communicator {
 public:
  virtual ~Communicator() = default;
  virtual int rank() const = 0;
  virtual int size() const = 0;
  bool root() const { return rank() == 0; }
  // Element-wise over the ranks, in place; every rank gets the result.
  virtual void sum(float* data, size_t n) = 0;
  virtual void sum(double* data, size_t n) = 0;
  virtual void max(double* data, size_t n) = 0;
  // Rank `root`'s values on every rank.
  virtual void broadcast(float* data, size_t n, int root) = 0;
  virtual void broadcast(std::string* bytes, int root) = 0;
  // Every rank's bytes, in rank order, on every rank.
  virtual std::vector<std::string> all_gather(const std::string& bytes) = 0;
  // Every rank's bytes, in rank order, on `root` (empty elsewhere).
  virtual std::vector<std::string> gather(const std::string& bytes, int root) = 0;

  // The mean over the ranks, in place (a sum, then 1/size).
  void mean(float* data, size_t n) {
    if (size() == 1) return;
    sum(data, n);
    const float inv = 1.0f / static_cast<float>(size());
    for (size_t i = 0; i < n; ++i) data[i] *= inv;
  }
};

// An input error that every rank of the job raised together (rank 0 found
// it and broadcast it): rank 0 reports it, and nobody aborts.
class SharedInputError : public InputError {
 public:
  using InputError::InputError;
};

// Rank 0 of 1.
class SingleProcess final : public Communicator {
 public:
  int rank() const override { return 0; }
  int size() const override { return 1; }
  void sum(float*, size_t) override {}
  void sum(double*, size_t) override {}
  void max(double*, size_t) override {}
  void broadcast(float*, size_t, int) override {}
  void broadcast(std::string*, int) override {}
  std::vector<std::string> all_gather(const std::string& bytes) override { return {bytes}; }
  std::vector<std::string> gather(const std::string& bytes, int) override { return {bytes}; }
};

Communicator& single_process();

// The seed of rank `rank`'s environments and action noise: rank 0 keeps the
// run seed (so one process is rank 0 of 1), the others take streams of it.
uint64_t rank_seed(uint64_t run_seed, int rank);

// The communicator of this process: MPI's world when parkrl was built with
// MPI and started by mpirun (or srun), else single_process(). The first call
// initialises MPI; it is finalised at exit.
Communicator& process_communicator();
// Aborts every rank of an MPI job with `status` (after an error on one rank
// the others would wait forever); returns when not under MPI.
void abort_job(int status);

}  // namespace parkrl
