// The proof that parkrl reads SUMO lots right: SUMO itself parks one vehicle
// in every space of every shipped template and held-out lot, and parkrl's
// slot centres and headings must match where SUMO put the vehicles (0.1 m,
// 1 degree). Also checks that every one loads in `sumo` with XML validation on.
#include <gtest/gtest.h>
#include <libsumo/libsumo.h>

#include <cstdlib>
#include <filesystem>
#include <map>

#include "sumo/occupancy_sim.h"
#include "sumo/readers.h"
#include "test_paths.h"

namespace parkrl {
namespace {

// Starts libsumo on the lot's files and has SUMO park one vehicle in every
// slot, each as long as its slot; returns vehicle id -> slot index. SUMO
// fills a parking area's lots in order, so the k-th arrival takes lot k.
std::map<std::string, int> park_every_slot(const LotSpec& lot) {
  libsumo::Simulation::start({"sumo", "-n", lot.net_file, "-a", lot.additional_file, "--no-step-log", "--no-warnings",
                              "--xml-validation", "never"});
  std::map<std::string, int> vehicle_slot;
  int depart = 0;
  for (const ParkingAreaSpec& area : lot.areas) {
    libsumo::Route::add("r_" + area.id, {lot.find_lane(area.lane_id)->edge_id});
    for (int s : area.slot_indices) {
      const std::string v = "v" + std::to_string(s);
      libsumo::VehicleType::copy("DEFAULT_VEHTYPE", "t" + v);
      libsumo::VehicleType::setLength("t" + v, lot.slots[s].box.length_m);
      libsumo::VehicleType::setWidth("t" + v, std::min(1.8, lot.slots[s].box.width_m));
      libsumo::Vehicle::add(v, "r_" + area.id, "t" + v, std::to_string(3 * depart++));
      libsumo::Vehicle::setStop(v, area.id, 1.0, 0, 1e5, libsumo::STOP_PARKING | libsumo::STOP_PARKING_AREA);
      vehicle_slot[v] = s;
    }
  }
  for (int t = 0; t < 3 * depart + 300; ++t) libsumo::Simulation::step();
  return vehicle_slot;
}

// The parameter: a lot's folder under the source tree, its files named after it.
class SumoOracle : public ::testing::TestWithParam<std::string> {
 protected:
  std::string dir() const { return test::source_path(GetParam()); }
  std::string name() const { return std::filesystem::path(GetParam()).filename().string(); }
};

TEST_P(SumoOracle, EverySlotWhereSumoParks) {
  ensure_sumo_home();
  const LotSpec lot = load_lot_dir(dir());
  ASSERT_FALSE(lot.slots.empty());
  // A vehicle as long as its slot has its centre at the slot centre (SUMO
  // puts a parked car's front at the space's front).
  const std::map<std::string, int> vehicle_slot = park_every_slot(lot);
  int parked = 0;
  for (const auto& [v, s] : vehicle_slot) {
    const SlotSpec& slot = lot.slots[s];
    ASSERT_TRUE(libsumo::Vehicle::getStopState(v) & 2) << v << " did not park in " << slot.id;
    const libsumo::TraCIPosition p = libsumo::Vehicle::getPosition(v);
    const double heading_rad = navi_deg_to_heading_rad(libsumo::Vehicle::getAngle(v));
    const Vec2 centre = Vec2(p.x, p.y) - 0.5 * slot.box.length_m * heading_dir(heading_rad);
    EXPECT_LT((centre - slot.box.centre_m).norm(), 0.1) << slot.id << " sumo centre " << centre.transpose()
                                                        << " parkrl " << slot.box.centre_m.transpose();
    EXPECT_LT(std::abs(rad_to_deg(wrap_angle_rad(heading_rad - slot.box.heading_rad))), 1.0) << slot.id;
    ++parked;
  }
  libsumo::Simulation::close();
  EXPECT_EQ(parked, static_cast<int>(lot.slots.size()));
}

TEST_P(SumoOracle, LoadsInSumoWithValidation) {
  ensure_sumo_home();
  const std::string cmd = "sumo --xml-validation always --xml-validation.net always --no-step-log --end 1 -n " + dir() +
                          "/" + name() + ".net.xml -a " + dir() + "/" + name() + ".add.xml > /dev/null 2>&1";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
}

std::string lot_name(const ::testing::TestParamInfo<std::string>& info) {
  return std::filesystem::path(info.param).filename().string();
}
INSTANTIATE_TEST_SUITE_P(Templates, SumoOracle,
                         ::testing::Values("sumo_net/bay", "sumo_net/parallel", "sumo_net/angled", "sumo_net/rarlap"),
                         lot_name);
// The lots no run trains on (tools/build_heldout_lots.sh).
INSTANTIATE_TEST_SUITE_P(HeldOut, SumoOracle,
                         ::testing::Values("sumo_heldout/street", "sumo_heldout/curb", "sumo_heldout/curb_kerbed",
                                           "sumo_heldout/yard"),
                         lot_name);

// Roadside placement off the axes and with the angles whose SUMO geometry
// differs (0, (0, 180], > 180, < 0), on a diagonal lane; each case written
// and checked against libsumo.
TEST(SumoOracleRoadside, DiagonalLaneAllAngleCases) {
  ensure_sumo_home();
  const std::string net = test::source_path("tests/data/diagonal/diagonal.net.xml");
  const std::string add = test::source_path("tests/data/diagonal/diagonal.add.xml");
  const LotSpec lot = load_lot(net, add);
  const std::map<std::string, int> vehicle_slot = park_every_slot(lot);
  for (const auto& [v, s] : vehicle_slot) {
    const SlotSpec& slot = lot.slots[s];
    ASSERT_TRUE(libsumo::Vehicle::getStopState(v) & 2) << v;
    const libsumo::TraCIPosition p = libsumo::Vehicle::getPosition(v);
    const double heading_rad = navi_deg_to_heading_rad(libsumo::Vehicle::getAngle(v));
    EXPECT_LT((Vec2(p.x, p.y) - slot.sumo_front_m()).norm(), 0.1) << slot.id;
    EXPECT_LT(std::abs(rad_to_deg(wrap_angle_rad(heading_rad - slot.box.heading_rad))), 1.0) << slot.id;
  }
  libsumo::Simulation::close();
}

}  // namespace
}  // namespace parkrl
