// The car's own recent poses as observation inputs (EnvConfig::pose_history_steps):
// a memory that a policy of the current observation alone lacks. A car
// that has stood, or shuttled on one spot, for seconds reads the same
// observation as one that has just arrived, and a deterministic policy
// repeats the action that got it there (docs/planner_free_parker.md, "A
// memory of its own poses").
#pragma once

#include <vector>

#include "core/geometry.h"

namespace parkrl {

// Inputs per remembered pose: x and y in the car's body frame / kPoseHistoryScaleM,
// then cos and sin of its heading relative to the car's.
inline constexpr int kPoseHistoryFeatures = 4;
// The scale of one manoeuvre's move: 2 s at the full 2.5 m/s.
inline constexpr double kPoseHistoryScaleM = 5.0;

// A ring of the last poses, one per decision. Not thread-safe.
class PoseHistory {
 public:
  // Holds poses up to `depth` decisions back.
  explicit PoseHistory(int depth = 0);
  // A new episode: the car has stood at `start` for as long as is remembered.
  void reset(const Pose2& start);
  // The pose after one more decision.
  void push(const Pose2& now);
  // The pose `decisions_ago` decisions back (0: the newest, at most depth);
  // the episode's start when it began later than that.
  const Pose2& ago(int decisions_ago) const;

 private:
  std::vector<Pose2> ring_;  // depth + 1 poses, the newest at head_
  int head_ = 0;
};

// Writes kPoseHistoryFeatures floats for each of `decisions_ago`, in [-1, 1].
void write_pose_history(const Pose2& now, const PoseHistory& history, const std::vector<int>& decisions_ago, float* out);

}  // namespace parkrl
