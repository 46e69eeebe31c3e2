#include "env/pose_history.h"

#include <algorithm>
#include <cmath>

namespace parkrl {

PoseHistory::PoseHistory(int depth) : ring_(static_cast<size_t>(std::max(depth, 0)) + 1) {}

void PoseHistory::reset(const Pose2& start) {
  std::fill(ring_.begin(), ring_.end(), start);
  head_ = 0;
}

void PoseHistory::push(const Pose2& now) {
  head_ = (head_ + 1) % static_cast<int>(ring_.size());
  ring_[static_cast<size_t>(head_)] = now;
}

const Pose2& PoseHistory::ago(int decisions_ago) const {
  const int n = static_cast<int>(ring_.size());
  const int back = std::clamp(decisions_ago, 0, n - 1);
  return ring_[static_cast<size_t>((head_ - back + n) % n)];
}

void write_pose_history(const Pose2& now, const PoseHistory& history, const std::vector<int>& decisions_ago, float* out) {
  const double c = std::cos(now.heading_rad), s = std::sin(now.heading_rad);
  auto clip = [](double v) { return static_cast<float>(std::clamp(v, -1.0, 1.0)); };
  int k = 0;
  for (int back : decisions_ago) {
    const Pose2& then = history.ago(back);
    const double dx = then.x_m - now.x_m, dy = then.y_m - now.y_m;
    out[k++] = clip((c * dx + s * dy) / kPoseHistoryScaleM);
    out[k++] = clip((-s * dx + c * dy) / kPoseHistoryScaleM);
    const double dpsi = wrap_angle_rad(then.heading_rad - now.heading_rad);
    out[k++] = clip(std::cos(dpsi));
    out[k++] = clip(std::sin(dpsi));
  }
}

}  // namespace parkrl
