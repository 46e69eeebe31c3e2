// EpisodePrefetch: one background thread that makes the envs' next
// scenarios ahead of their resets (ParkingEnv::prepare_next_episode). A
// reset that draws its start on the planner's path plans a route first,
// tens of milliseconds while the env's thread holds up every other env at
// the end of the step; made ahead, on time that the step threads leave idle,
// the reset only takes it up. The episodes are the same bytes with it or
// without (docs/architecture.md, "Scenarios made ahead").
#pragma once

#include <memory>
#include <vector>

#include "env/parking_env.h"

namespace parkrl {

class EpisodePrefetch {
 public:
  // The envs are not owned and outlive this.
  explicit EpisodePrefetch(std::vector<ParkingEnv*> envs);
  // Waits for the scenario being made, drops the rest.
  ~EpisodePrefetch();
  EpisodePrefetch(const EpisodePrefetch&) = delete;
  EpisodePrefetch& operator=(const EpisodePrefetch&) = delete;

  // Env i's next episode is wanted: queued for the thread. Thread-safe.
  void request(int i);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace parkrl
