// The controllers that need no trained network, by the names `parkrl drive
// --controller` takes: scripted (env/scripted_driver.h), planner
// (env/planner_driver.h), guide (the env's route guide and its tracker,
// env/route_guide.h; the env must use the `guided` observation), replan and
// standstill (the replan teacher's labels as actions, env/replan_teacher.h),
// and random (uniform actions).
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "env/controller.h"
#include "env/env_config.h"
#include "env/planner_driver.h"

namespace parkrl {

// The names, for help texts and errors: "scripted, planner, guide, replan, standstill, random".
const char* builtin_controller_names();

struct BuiltinControllerOptions {
  GuideConfig planning;   // the replan teacher's clearances and budget (the env's guide settings)
  int replan_every = 1;   // replan: decisions between fresh plans
  uint64_t seed = 1;      // random: the action stream
  PlannerDriverConfig planner = planner_driver_config();  // planner: its search, tracker and replans
};

// InputError naming --controller for an unknown name.
std::unique_ptr<Controller> make_builtin_controller(const std::string& name, const BuiltinControllerOptions& options);

}  // namespace parkrl
