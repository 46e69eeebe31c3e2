// Moving traffic below the scenario: the recorded track's interpolation, and
// SUMO's own run of departures on a shipped lot (where its vehicles drive,
// how fast, the same tracks for the same seed, a blocked departure dropped).
#include <gtest/gtest.h>

#include <cmath>

#include "sumo/readers.h"
#include "sumo/traffic_sim.h"
#include "test_paths.h"

namespace parkrl {
namespace {

TrafficVehicle two_pose_vehicle() {
  TrafficVehicle v;
  v.id = "v";
  v.length_m = 4.0;
  v.width_m = 2.0;
  v.start_s = 1.0;
  v.poses = {{0.0, 0.0, kPi - 0.1}, {1.0, 2.0, -kPi + 0.1}};  // across the +-pi seam
  return v;
}

TEST(TrafficTrack, InterpolatesBetweenPosesTheShortWayRound) {
  const TrafficVehicle v = two_pose_vehicle();
  const auto mid = traffic_box_at(v, 0.5, 1.25);
  ASSERT_TRUE(mid.has_value());
  EXPECT_NEAR(mid->centre_m.x(), 0.5, 1e-12);
  EXPECT_NEAR(mid->centre_m.y(), 1.0, 1e-12);
  EXPECT_NEAR(std::abs(mid->heading_rad), kPi, 1e-12);  // through pi, not through 0
  EXPECT_EQ(mid->length_m, 4.0);
  const Vec2 vel = traffic_velocity_at(v, 0.5, 1.25);
  EXPECT_NEAR(vel.x(), 2.0, 1e-12);
  EXPECT_NEAR(vel.y(), 4.0, 1e-12);
}

TEST(TrafficTrack, AbsentBeforeItsStartAndAfterItsLastPose) {
  const TrafficVehicle v = two_pose_vehicle();
  EXPECT_FALSE(traffic_box_at(v, 0.5, 0.99).has_value());
  EXPECT_TRUE(traffic_box_at(v, 0.5, 1.0).has_value());
  EXPECT_TRUE(traffic_box_at(v, 0.5, 1.5).has_value());
  EXPECT_FALSE(traffic_box_at(v, 0.5, 1.51).has_value());
  EXPECT_EQ(traffic_velocity_at(v, 0.5, 2.0), Vec2::Zero());
}

const LaneSpec& lane_of_edge(const LotSpec& lot, const std::string& edge) {
  for (const LaneSpec& l : lot.lanes) {
    if (l.edge_id == edge) return l;
  }
  throw std::logic_error("no lane on " + edge);
}

TEST(TrafficSim, SumoDrivesEachDepartureAlongItsLaneAtMostAtItsSpeed) {
  const LotSpec lot = load_lot_dir(test::lot_dir("bay"));
  const std::vector<TrafficDeparture> departures = {{"aisle_e", 0.0, 5.0, 4.5, 1.8, 2.5}, {"aisle_w", 2.0, 5.0, 4.2, 1.7, 3.0}};
  const ScenarioTraffic t = simulate_traffic(lot, departures, {20.0, 0.1}, 7);
  ASSERT_EQ(t.vehicles.size(), 2u);
  EXPECT_EQ(t.period_s, 0.1);
  for (size_t i = 0; i < 2; ++i) {
    const TrafficVehicle& v = t.vehicles[i];
    const LaneSpec& lane = lane_of_edge(lot, departures[i].edge_id);
    EXPECT_NEAR(v.start_s, departures[i].depart_s, 1e-9) << v.id;
    EXPECT_EQ(v.length_m, departures[i].length_m);
    ASSERT_GT(v.poses.size(), 50u) << v.id;
    for (size_t k = 0; k < v.poses.size(); ++k) {
      const Pose2& p = v.poses[k];
      const PolylineProjection on = polyline_project(lane.shape_m, p.position());
      EXPECT_LT(on.distance_m, 0.05) << v.id << " pose " << k;  // on the lane's centre line
      EXPECT_GT(heading_dir(p.heading_rad).dot(polyline_dir_at(lane.shape_m, on.s_m)), 0.999) << v.id;
      if (k > 0) {
        const double speed = (p.position() - v.poses[k - 1].position()).norm() / t.period_s;
        EXPECT_LE(speed, departures[i].max_speed_m_s + 1e-6) << v.id << " pose " << k;
      }
    }
    // It got going: over a second at the end of 20 s or before it left the lane.
    EXPECT_GT((v.poses.back().position() - v.poses.front().position()).norm(), 10.0) << v.id;
  }
}

// Two pedestrians beside a car: SUMO walks each along its lane, within the
// lane, at most at its speed, the way it was told (with the lane or against
// it), to its arrival point.
TEST(TrafficSim, SumoWalksEachPedestrianAlongItsLaneToItsArrival) {
  const LotSpec lot = load_lot_dir(test::lot_dir("bay"));
  TrafficDeparture car{"aisle_e", 0.0, 5.0, 4.5, 1.8, 2.5};
  TrafficDeparture with{"aisle_e", 0.0, 10.0, 0.5, 0.6, 1.2};
  with.pedestrian = true;
  with.walk_to_pos_m = 30.0;
  TrafficDeparture against = with;
  against.edge_id = "aisle_w";
  against.depart_pos_m = 40.0;
  against.walk_to_pos_m = 25.0;
  against.max_speed_m_s = 1.0;
  const std::vector<TrafficDeparture> departures = {car, with, against};
  const ScenarioTraffic t = simulate_traffic(lot, departures, {30.0, 0.1}, 7);
  ASSERT_EQ(t.vehicles.size(), 3u);
  EXPECT_FALSE(t.vehicles[0].pedestrian);
  for (size_t i = 1; i < 3; ++i) {
    const TrafficVehicle& v = t.vehicles[i];
    const TrafficDeparture& d = departures[i];
    const LaneSpec& lane = lane_of_edge(lot, d.edge_id);
    EXPECT_TRUE(v.pedestrian) << v.id;
    EXPECT_EQ(v.walk_to_pos_m, d.walk_to_pos_m);
    EXPECT_EQ(v.width_m, 0.6);
    ASSERT_GT(v.poses.size(), 20u) << v.id;
    const double sign = d.walk_to_pos_m > d.depart_pos_m ? 1.0 : -1.0;
    for (size_t k = 0; k < v.poses.size(); ++k) {
      const PolylineProjection on = polyline_project(lane.shape_m, v.poses[k].position());
      EXPECT_LE(on.distance_m, 0.5 * lane.width_m) << v.id << " pose " << k;  // on its lane, beside the centre line
      if (k == 0) {
        EXPECT_NEAR(on.s_m, d.depart_pos_m, 0.2) << v.id;
      }
      if (k > 0) {
        const PolylineProjection was = polyline_project(lane.shape_m, v.poses[k - 1].position());
        EXPECT_LE(std::abs(on.s_m - was.s_m), d.max_speed_m_s * t.period_s + 1e-6) << v.id << " pose " << k;
        EXPECT_GE(sign * (on.s_m - was.s_m), -1e-6) << v.id << " walks the way it was told, pose " << k;
      }
    }
    // 15-20 m in 30 s at 1-1.2 m/s: it arrived, and its track ends there.
    EXPECT_NEAR(polyline_project(lane.shape_m, v.poses.back().position()).s_m, d.walk_to_pos_m, 0.5) << v.id;
    EXPECT_LT(v.start_s + t.period_s * static_cast<double>(v.poses.size()), 29.0) << v.id;
  }
}

TEST(TrafficSim, TheSameSeedGivesTheSameTracks) {
  const LotSpec lot = load_lot_dir(test::lot_dir("parallel"));
  const std::vector<TrafficDeparture> departures = {{"street_e", 0.0, 5.0}, {"street_e", 3.0, 5.0}, {"street_w", 1.0, 5.0}};
  EXPECT_EQ(simulate_traffic(lot, departures, {15.0, 0.1}, 3), simulate_traffic(lot, departures, {15.0, 0.1}, 3));
}

TEST(TrafficSim, ADepartureOntoAStandingVehicleIsDroppedNotHeldBack) {
  const LotSpec lot = load_lot_dir(test::lot_dir("bay"));
  // The same place and time: SUMO can insert only the first.
  const std::vector<TrafficDeparture> departures = {{"aisle_e", 0.0, 20.0}, {"aisle_e", 0.0, 20.0}};
  const ScenarioTraffic t = simulate_traffic(lot, departures, {10.0, 0.1}, 1);
  ASSERT_EQ(t.vehicles.size(), 1u);
  EXPECT_EQ(t.vehicles[0].id, "traffic0");
}

TEST(TrafficSim, AnUnknownEdgeIsBadInput) {
  const LotSpec lot = load_lot_dir(test::lot_dir("bay"));
  const std::string m = test::message_of([&] { simulate_traffic(lot, {{"no_such_edge", 0.0, 5.0}}, {5.0, 0.1}, 1); });
  EXPECT_NE(m.find("lot 'bay': SUMO traffic run failed"), std::string::npos) << m;
  EXPECT_NE(m.find("no_such_edge"), std::string::npos) << m;
}

}  // namespace
}  // namespace parkrl
