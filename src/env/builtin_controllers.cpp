#include "env/builtin_controllers.h"

#include <cstdio>

#include "core/error.h"
#include "core/rng.h"
#include "env/planner_driver.h"
#include "env/replan_teacher.h"
#include "env/route_guide.h"
#include "env/scripted_driver.h"

namespace parkrl {

namespace {

// The env plans and tracks its own route (observation `guided`); this only reads it.
class GuideTracker : public Controller {
 public:
  void reset(const ParkingEnv& env) override {
    guide_ = env.guide();
    if (guide_ == nullptr) throw InputError("the guide controller needs the env's route guide (observation 'guided')");
  }
  void act(const ParkingEnv& env, const float*, float* action) override { env.expert_action(action); }
  bool plans() const override { return true; }
  double planning_time_s() const override { return guide_ ? guide_->planning_time_s() : 0.0; }
  std::string planning_note() const override {
    return guide_ ? describe_plan(guide_->last_plan(), guide_->planning_time_s(), guide_->replans()) : std::string();
  }

 private:
  const RouteGuide* guide_ = nullptr;
};

// The replan teacher driving with its own labels (not as DAgger's expert
// drives, env/demonstrations.h): what a learner that copied them would do.
class TeacherLabels : public Controller {
 public:
  explicit TeacherLabels(const ReplanTeacherConfig& config) : teacher_(config) {}
  void reset(const ParkingEnv& env) override { teacher_.begin(env); }
  void act(const ParkingEnv& env, const float*, float* action) override { teacher_.act(env, action); }
  bool plans() const override { return true; }
  double planning_time_s() const override { return teacher_.planning_time_s(); }
  std::string planning_note() const override {
    char line[128];
    std::snprintf(line, sizeof(line), "replans: %d searches, %d found nothing, %.1f ms in all", teacher_.plans(),
                  teacher_.failed_plans(), 1e3 * teacher_.planning_time_s());
    return line;
  }

 private:
  ReplanTeacher teacher_;
};

// Uniform actions over [-1, 1] from one stream across episodes.
class RandomController : public Controller {
 public:
  explicit RandomController(uint64_t seed) : rng_(seed) {}
  void reset(const ParkingEnv&) override {}
  void act(const ParkingEnv& env, const float*, float* action) override {
    for (int a = 0; a < env.spec().action_size; ++a) action[a] = static_cast<float>(rng_.uniform(-1.0, 1.0));
  }

 private:
  Rng rng_;
};

}  // namespace

const char* builtin_controller_names() { return "scripted, planner, guide, replan, standstill, random"; }

std::unique_ptr<Controller> make_builtin_controller(const std::string& name, const BuiltinControllerOptions& options) {
  if (name == "scripted") return std::make_unique<ScriptedDriver>();
  if (name == "planner") return std::make_unique<PlannerDriver>(options.planner);
  if (name == "guide") return std::make_unique<GuideTracker>();
  if (name == "replan" || name == "standstill") {
    return std::make_unique<TeacherLabels>(ReplanTeacherConfig{options.planning, options.replan_every, name == "standstill"});
  }
  if (name == "random") return std::make_unique<RandomController>(options.seed);
  throw InputError("--controller: unknown controller '" + name + "' (known: " + builtin_controller_names() + ")");
}

}  // namespace parkrl
