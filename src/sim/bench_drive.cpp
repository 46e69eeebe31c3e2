#include "sim/bench_drive.h"

#include <cmath>

namespace parkrl {

void BenchDrive::step() {
  const double t_s = world_->time_s();
  VehicleControl u;
  u.speed_m_s = (episode_steps_ / 250) % 2 == 0 ? 2.0 : -1.5;  // forward 5 s, reverse 5 s
  u.steer_rad = 0.5 * std::sin(0.7 * t_s);
  world_->step(u);
  if (scanner_ != nullptr) {
    scanner_->scan(*world_, &scan_);
    checksum_ += scan_.range_m[0];
  }
  ++steps_;
  ++episode_steps_;
  const SimEvents& e = world_->events();
  if (e.collision || e.out_of_bounds || episode_steps_ >= 1000) {
    world_->reset(world_->scenario().start);
    episode_steps_ = 0;
    ++resets_;
  }
}

}  // namespace parkrl
