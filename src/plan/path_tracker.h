// PathTracker: follows a planned path with the car, segment by segment
// between cusps. Steering: the path's curvature a little ahead (the steering
// actuator lags), plus feedback on the rear axle's lateral and heading error
// in the frame of the path: kappa = kappa_path - k_lat * e - k_head * gear *
// psi, which makes e'' + k_head e' + k_lat e = 0 along the driven distance
// in either gear (no integral term: docs/planner.md says what it did).
// Speed: cruise, then brake evenly to stop at each cusp and at the goal; at a cusp it waits until the car stands and the wheels point
// where the next segment needs them. Pure computation, no simulator; one
// tracker per car (it keeps its progress).
#pragma once

#include <vector>

#include "plan/reeds_shepp.h"
#include "scenario/vehicle_params.h"

namespace parkrl {

struct TrackerConfig {
  double cruise_forward_m_s = 1.5;
  double cruise_reverse_m_s = 1.0;
  double final_approach_m_s = 0.6;      // on the last metres into the slot
  double tight_m_s = 0.5;               // where the path is clear only with the slot margin
  double tight_lookahead_m = 1.5;       // ... within this distance ahead
  double steer_lookahead_m = 2.0;       // slow down for steering changes this far ahead
  double final_approach_within_m = 2.0;
  double decel_m_s2 = 0.6;
  double creep_m_s = 0.15;              // the least speed while still short of a stop
  double stop_tolerance_m = 0.03;       // a segment ends this close to its end
  // ... or, with the car standing, this close (and within the last fifth of
  // the segment): a follower that stops a little short of a cusp goes on.
  double standing_tolerance_m = 0.03;
  double standstill_m_s = 0.05;
  double k_lateral_per_m2 = 0.6;        // k_lat
  double k_heading_per_m = 1.5;         // k_head
  // Curvature feed-forward this far ahead, plus this many seconds at the
  // current speed: forwards, and backwards.
  double preview_m = 0.3;
  double preview_s = 0.3;
  double preview_reverse_m = 0.3;
  double preview_reverse_s = 0.3;
  // The steering may start turning this far before a change of curvature
  // when the speed is chosen that lets it reach the new angle in time.
  double steer_room_m = 0.3;
  double max_steer_wait_s = 1.5;        // at a cusp: steer in place at most this long
  double steer_ready_rad = 0.12;        // ... until within this of the wanted angle
  double off_track_lateral_m = 0.5;     // beyond these the tracker asks for a new plan
  double off_track_heading_deg = 25.0;
  double replan_below_m_s = 0.3;        // ... from a car slower than this (a driver brakes to it first)
};

struct TrackerCommand {
  double steer_rad = 0.0;   // single-track angle
  double speed_m_s = 0.0;   // signed: negative drives backwards
  bool done = false;        // stopped at the end of the path
  bool off_track = false;   // the error passed the bounds: replan
  bool slow_to_replan = false;  // off track, and slow enough to plan from where the car is
  double lateral_error_m = 0.0;
  double heading_error_rad = 0.0;
  int segment = 0;
};

class PathTracker {
 public:
  PathTracker(const VehicleParams& vehicle, const TrackerConfig& config = {});

  // Body-centre poses with gears (PlannedPath::poses); restarts the tracking.
  void set_path(const std::vector<GearPose>& path_centre);
  // One decision: the car's body-centre pose, signed speed, actual steering
  // angle, and the decision period.
  TrackerCommand command(const Pose2& pose_centre, double speed_m_s, double steer_rad, double dt_s);

  int segments() const { return static_cast<int>(segments_.size()); }
  bool finished() const { return current_ >= static_cast<int>(segments_.size()); }
  int segment() const { return current_; }  // the one being driven

  // Where the tracking stands after the last command(): what a learner that
  // drives the same path is shown (env/route_guide.h).
  struct Preview {
    int gear = 0;               // of the segment being driven; 0 when finished
    bool last_segment = true;
    double remaining_m = 0.0;   // to the segment's end (a cusp or the goal)
    bool tight_ahead = false;   // slot-margin poses within tight_lookahead_m
  };
  Preview preview() const;
  // The rear-axle path pose `ahead_m` beyond the progress along the current
  // segment, clamped to the segment's end (ground frame). After the last
  // segment: the path's final pose.
  Pose2 rear_ahead(double ahead_m) const;
  // The same, but past a cusp into the segments after it (clamped to the
  // path's end): where the car will be, for the speed planning.
  Pose2 rear_beyond(double ahead_m) const;
  // The lengths still to drive, segment by segment: the current one's rest
  // first, then each later one's. Empty when finished.
  std::vector<double> segment_lengths_ahead_m() const;

 private:
  struct Segment {
    std::vector<Pose2> rear;    // rear-axle poses
    std::vector<double> s_m;    // driven distance from the segment's start
    std::vector<double> kappa;  // path curvature in the heading frame, per pose
    std::vector<bool> tight;    // GearPose::tight
    int gear = 1;
  };
  Pose2 rear_of(const Pose2& centre) const;
  // The pose at driven distance s_m along segment `seg` (clamped to it).
  static Pose2 rear_at(const Segment& seg, double s_m);
  // A slot-margin pose within tight_lookahead_m beyond the progress.
  bool tight_ahead(const Segment& seg) const;
  // command()'s stages: the progress along the segment (the nearest path
  // pose ahead); the steering for the errors; the speed the segment allows
  // (cruise, final approach, tight poses, the steering's rate, braking).
  int advance_progress(const Segment& seg, const Pose2& rear);
  double steer_command(const Segment& seg, double driven_m, double speed_m_s, double lateral_m, double heading_rad) const;
  double cruise_speed(const Segment& seg, int best, double driven_m, double remaining_m, double steer_rad) const;

  VehicleParams vehicle_;
  TrackerConfig config_;
  std::vector<Segment> segments_;
  int current_ = 0;
  int progress_ = 0;
  double driven_m_ = 0.0;  // along the current segment at the last command()
  double waited_s_ = 0.0;
};

}  // namespace parkrl
