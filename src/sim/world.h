// World: one ODE simulation of the ego car among a Scenario's static
// obstacles (spec, value, state in docs/architecture.md: the Scenario and
// VehicleParams are constant, the World is the mutable state). ODE stays
// behind the Impl (heavy headers only in .cpp files). One World per thread
// at a time; many Worlds may step in parallel on different threads.
#pragma once

#include <memory>
#include <vector>

#include "scenario/scenario.h"
#include "scenario/vehicle_params.h"
#include "sim/sim_config.h"
#include "sim/sim_events.h"
#include "sim/vehicle_state.h"

namespace parkrl {

class World {
 public:
  World(const Scenario& scenario, const VehicleParams& vehicle, const SimConfig& config = {});
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  // Swaps in another scenario: the static geoms are reused, resized and moved
  // (no bodies are rebuilt). Call reset() afterwards.
  void set_scenario(const Scenario& scenario);
  // The car at rest at `start` (body centre, heading), steering centred,
  // forward gear, time 0. Cheap: bodies are moved, nothing is rebuilt.
  void reset(const Pose2& start);
  // Advances SimConfig::step_s with the control held. A non-finite control
  // is refused (std::invalid_argument): it would reach ODE as a NaN body
  // state, and ODE's error thrown from inside a step leaves its threading
  // in a state whose destructor fails again.
  void step(const VehicleControl& control);

  const VehicleState& state() const;
  // The moving traffic now, one per Scenario::traffic vehicle.
  const std::vector<TrafficNow>& traffic() const;
  const SimEvents& events() const;
  double time_s() const;
  const Scenario& scenario() const;
  const VehicleParams& vehicle() const;
  const SimConfig& config() const;

  struct Impl;
  const Impl& impl() const { return *impl_; }

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace parkrl
