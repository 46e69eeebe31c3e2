// Exported scenarios load in `sumo` with validation, SUMO parks each
// vehicle where the scenario has its car, and the additional file reads back
// as a parkrl lot with the same slots.
#include "scenario/scenario_export.h"

#include <gtest/gtest.h>
#include <libsumo/libsumo.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "plan/checked_generator.h"
#include "scenario/generator.h"
#include "scenario/spec_yaml.h"
#include "sumo/occupancy_sim.h"
#include "sumo/readers.h"
#include "test_paths.h"

namespace parkrl {
namespace {

namespace fs = std::filesystem;

class Export : public ::testing::TestWithParam<std::string> {};

TEST_P(Export, SumoLoadsAndParksTheCars) {
  ensure_sumo_home();
  const ScenarioGenerator gen(load_scenario_spec(test::source_path("scenarios/" + GetParam() + ".yaml")));
  const Scenario sc = gen.generate(8);
  const fs::path dir = fs::temp_directory_path() / ("parkrl_export_" + GetParam() + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const SumoFiles files = export_scenario_to_sumo(sc, dir.string(), "lot");
  const std::string cmd = "cd " + dir.string() + " && sumo -c " + files.config +
                          " --xml-validation always --no-step-log > sumo.log 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;

  const LotSpec back = load_lot((dir / files.net).string(), (dir / files.additional).string());
  ASSERT_EQ(back.slots.size(), sc.slots.size());
  EXPECT_NE(back.find_marker("parkrl.start"), nullptr);

  libsumo::Simulation::start({"sumo", "-c", (dir / files.config).string(), "--no-step-log", "--no-warnings"});
  for (int t = 0; t < 60 + 2 * static_cast<int>(sc.statics.size()) + 100; ++t) libsumo::Simulation::step();
  int checked = 0;
  for (const StaticBox& s : sc.statics) {
    if (s.kind != StaticKind::kParkedCar) continue;
    std::string id = "parked_" + s.id.substr(4);
    for (char& c : id) c = (c == '/' || c == ':') ? '_' : c;
    const libsumo::TraCIPosition p = libsumo::Vehicle::getPosition(id);
    const double heading = navi_deg_to_heading_rad(libsumo::Vehicle::getAngle(id));
    const Vec2 centre = Vec2(p.x, p.y) - 0.5 * s.box.length_m * heading_dir(heading);
    EXPECT_LT((centre - s.box.centre_m).norm(), 0.05) << id;
    ++checked;
  }
  libsumo::Simulation::close();
  EXPECT_GT(checked, 0);
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Lots, Export, ::testing::Values("bay", "rarlap", "parallel"));

// SUMO itself, on the exported files, drives (and walks) the scenario's moving traffic
// along the tracks parkrl recorded (0.05 m), from traffic_start_s on: the
// lane parts of cars that park or unpark too (SUMO has no path between the
// lane and a space: a leaving car appears on the lane where its path ends,
// an entering one stands at its stop while parkrl drives it in).
class ExportTraffic : public ::testing::TestWithParam<std::string> {};

TEST_P(ExportTraffic, SumoReplaysTheRecordedTracks) {
  ensure_sumo_home();
  // The first seed whose traffic drives 300 poses or more in all (and, with
  // manoeuvres, has a car that leaves and one that enters).
  const auto generator = make_generator(load_scenario_spec(test::source_path("scenarios/" + GetParam() + ".yaml")));
  const ScenarioGenerator& gen = *generator;
  auto poses_of = [](const Scenario& s) {
    size_t n = 0;
    for (const TrafficVehicle& v : s.traffic.vehicles) n += v.poses.size();
    return n;
  };
  const bool manoeuvres = gen.spec().traffic.parking_manoeuvres;
  auto has = [](const Scenario& s, TrafficManoeuvre m) {
    return std::any_of(s.traffic.vehicles.begin(), s.traffic.vehicles.end(),
                       [&](const TrafficVehicle& v) { return v.manoeuvre == m; });
  };
  auto wanted = [&](const Scenario& s) {
    return poses_of(s) >= 300 && (!manoeuvres || (has(s, TrafficManoeuvre::kLeave) && has(s, TrafficManoeuvre::kEnter)));
  };
  Scenario sc = gen.generate(1);
  for (uint64_t seed = 2; seed < 40 && !wanted(sc); ++seed) sc = gen.generate(seed);
  ASSERT_TRUE(wanted(sc));
  const fs::path dir = test::temp_dir("export_traffic_" + GetParam());
  const SumoFiles files = export_scenario_to_sumo(sc, dir.string(), "lot");
  const std::string cmd = "cd " + dir.string() + " && sumo -c " + files.config +
                          " --xml-validation always --no-step-log > sumo.log 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;

  const double period_s = sc.traffic.period_s;
  libsumo::Simulation::start({"sumo", "-c", (dir / files.config).string(), "--no-step-log", "--no-warnings"});
  const long start_steps = std::lround(traffic_start_s(sc) / period_s);
  for (long k = 0; k < start_steps; ++k) libsumo::Simulation::step();
  int compared = 0;
  for (long k = 0; k < std::lround(30.0 / period_s); ++k) {
    libsumo::Simulation::step();
    const double t_s = static_cast<double>(k) * period_s;  // the pose after the step from t is recorded at t
    for (const TrafficVehicle& v : sc.traffic.vehicles) {
      const auto box = traffic_box_at(v, period_s, t_s);
      if (v.pedestrian) {  // SUMO's person position is the track's centre
        const std::vector<std::string> people = libsumo::Person::getIDList();
        ASSERT_EQ(box.has_value(), std::find(people.begin(), people.end(), v.id) != people.end()) << v.id << " at " << t_s;
        if (!box) continue;
        const libsumo::TraCIPosition p = libsumo::Person::getPosition(v.id);
        ASSERT_LT((Vec2(p.x, p.y) - box->centre_m).norm(), 0.05) << v.id << " at " << t_s << " s";
        ++compared;
        continue;
      }
      const std::vector<std::string> ids = libsumo::Vehicle::getIDList();
      const bool in_sumo = std::find(ids.begin(), ids.end(), v.id) != ids.end();
      const double eps_s = 1e-6;
      if (v.manoeuvre == TrafficManoeuvre::kLeave && t_s < v.depart_s - eps_s) {
        ASSERT_FALSE(in_sumo) << v.id << " at " << t_s << " s";  // parked or on its path: parkrl's
        continue;
      }
      if (v.manoeuvre == TrafficManoeuvre::kEnter && t_s > v.manoeuvre_start_s + eps_s) continue;
      ASSERT_EQ(box.has_value(), in_sumo) << v.id << " at " << t_s << " s";
      if (!box) continue;
      const libsumo::TraCIPosition p = libsumo::Vehicle::getPosition(v.id);
      const double heading = navi_deg_to_heading_rad(libsumo::Vehicle::getAngle(v.id));
      const Vec2 centre = Vec2(p.x, p.y) - 0.5 * v.length_m * heading_dir(heading);
      ASSERT_LT((centre - box->centre_m).norm(), 0.05) << v.id << " at " << t_s << " s";
      ++compared;
    }
  }
  libsumo::Simulation::close();
  EXPECT_GT(compared, 200);
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Tiers, ExportTraffic,
                         ::testing::Values("bay_traffic", "parallel_traffic", "bay_sumo_traffic", "bay_manoeuvres",
                                           "bay_pedestrians"));

}  // namespace
}  // namespace parkrl
