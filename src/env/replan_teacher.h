// ReplanTeacher: the planner as a teacher for learners that see no route.
// At a labelled decision it plans afresh with Hybrid A* from where the car
// stands and takes the tracker's first command on that path; the first
// plan, earlier replans and a tracker's progress never enter the label, so
// a learner is not taught two actions for one state, which is what stalled
// cloning the plan-once planner driver (docs/learned_parker.md).
//
// Two schedules. Every `replan_every` decisions (a label each; between them
// it follows its last path, unlabelled): a label is then a function of the
// state alone, but a fresh plan at every decision is no way to drive (plans
// from nearby states differ, and the car dithers between them), so when
// this teacher itself drives (demonstrations, DAgger's mixed decisions) it
// drives as the planner driver does, one plan replanned when off track.
// Or `at_standstill`: a fresh plan whenever the car stands, followed while
// it moves (braking when it leaves it); a label is then a function of the
// state and of the pose the car last stood at, which the `slot` layout
// shows (its own odometry, no planner), and the teacher drives as it labels.
// One per env; not thread-safe.
#pragma once

#include <memory>

#include "env/demonstrations.h"
#include "env/env_config.h"
#include "env/planner_driver.h"
#include "plan/route_planner.h"

namespace parkrl {

// The most decisions between fresh plans that a run file or flag may ask
// for (beyond it the labels are the plan-once driver's, which a learner
// without the route cannot follow).
constexpr int kMaxReplanEvery = 100;

struct ReplanTeacherConfig {
  // Clearances and the search budget: the route guide's (env_config.h), so
  // that the teacher keeps the learner as far from parked cars as the guided
  // parker's route does; where they leave no way, the planner driver's.
  GuideConfig planning;
  int replan_every = 1;  // decisions between fresh plans (each one a label)
  // Plan afresh at every decision the car stands still at instead (below
  // EnvConfig::standstill_m_s), follow that plan while it moves, and brake
  // when it leaves it; every decision is a label.
  bool at_standstill = false;
};

class ReplanTeacher : public Expert {
 public:
  explicit ReplanTeacher(const ReplanTeacherConfig& config);
  ~ReplanTeacher() override;

  void begin(const ParkingEnv& env) override;
  // The fresh plan's first command when one is due (true: a label), else the
  // last path's command (false). Without a path: stand still, no label.
  bool act(const ParkingEnv& env, float* action) override;
  // The planner driver's action on the same state (its own plan).
  void drive(const ParkingEnv& env, const float* label, float* action) override;

  // This episode's searches: how many, how many found nothing, their time.
  int plans() const { return plans_; }
  int failed_plans() const { return failed_; }
  double planning_time_s() const { return route_ ? route_->planning_time_s() : 0.0; }

 private:
  bool plan_from(const VehicleState& state);
  TrackerCommand command(const VehicleState& state, double dt_s);

  ReplanTeacherConfig config_;
  // The route guide's searches and tracker (route_guide.h), without its
  // replans: the teacher plans on its own schedule. Made at each begin, for
  // the env's vehicle.
  std::unique_ptr<RoutePlanner> route_;
  std::unique_ptr<PlannerDriver> driver_;
  bool driver_planned_ = false;
  bool has_path_ = false;
  int since_plan_ = 0;
  int plans_ = 0;
  int failed_ = 0;
};

}  // namespace parkrl
