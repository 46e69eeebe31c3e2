#include "plan/grid_heuristic.h"

#include <algorithm>
#include <cmath>
#include <queue>
#include <utility>

namespace parkrl {

GridHeuristic::GridHeuristic(const Scenario& scenario, const Vec2& goal_m, double clearance_m, double resolution_m)
    : origin_m_(scenario.bounds.min_m), resolution_m_(resolution_m) {
  const Vec2 extent = scenario.bounds.max_m - scenario.bounds.min_m;
  nx_ = std::max(1, static_cast<int>(std::ceil(extent.x() / resolution_m_)));
  ny_ = std::max(1, static_cast<int>(std::ceil(extent.y() / resolution_m_)));
  std::vector<unsigned char> blocked(static_cast<size_t>(nx_ * ny_), 0);
  for (const StaticBox& s : scenario.statics) {
    Bounds2 b = Bounds2::empty();
    b.expand(s.box);
    const int x0 = std::max(0, static_cast<int>(std::floor((b.min_m.x() - clearance_m - origin_m_.x()) / resolution_m_)));
    const int x1 = std::min(nx_ - 1, static_cast<int>(std::floor((b.max_m.x() + clearance_m - origin_m_.x()) / resolution_m_)));
    const int y0 = std::max(0, static_cast<int>(std::floor((b.min_m.y() - clearance_m - origin_m_.y()) / resolution_m_)));
    const int y1 = std::min(ny_ - 1, static_cast<int>(std::floor((b.max_m.y() + clearance_m - origin_m_.y()) / resolution_m_)));
    for (int iy = y0; iy <= y1; ++iy) {
      for (int ix = x0; ix <= x1; ++ix) {
        const Vec2 c = origin_m_ + Vec2((ix + 0.5) * resolution_m_, (iy + 0.5) * resolution_m_);
        if (s.box.distance_m(c) < clearance_m) blocked[static_cast<size_t>(index(ix, iy))] = 1;
      }
    }
  }
  distance_m_.assign(static_cast<size_t>(nx_ * ny_), std::numeric_limits<float>::infinity());
  const int gx = static_cast<int>(std::floor((goal_m.x() - origin_m_.x()) / resolution_m_));
  const int gy = static_cast<int>(std::floor((goal_m.y() - origin_m_.y()) / resolution_m_));
  if (gx < 0 || gy < 0 || gx >= nx_ || gy >= ny_) return;
  blocked[static_cast<size_t>(index(gx, gy))] = 0;
  // Dijkstra with a binary heap; lazy deletion of stale entries.
  using Entry = std::pair<float, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
  distance_m_[static_cast<size_t>(index(gx, gy))] = 0.0f;
  open.push({0.0f, index(gx, gy)});
  const float straight = static_cast<float>(resolution_m_);
  const float diagonal = static_cast<float>(resolution_m_ * std::sqrt(2.0));
  while (!open.empty()) {
    const auto [d, i] = open.top();
    open.pop();
    if (d > distance_m_[static_cast<size_t>(i)]) continue;
    const int ix = i % nx_, iy = i / nx_;
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        if (dx == 0 && dy == 0) continue;
        const int jx = ix + dx, jy = iy + dy;
        if (jx < 0 || jy < 0 || jx >= nx_ || jy >= ny_) continue;
        const int j = index(jx, jy);
        if (blocked[static_cast<size_t>(j)]) continue;
        const float nd = d + (dx != 0 && dy != 0 ? diagonal : straight);
        if (nd < distance_m_[static_cast<size_t>(j)]) {
          distance_m_[static_cast<size_t>(j)] = nd;
          open.push({nd, j});
        }
      }
    }
  }
}

double GridHeuristic::distance_m(const Vec2& p_m) const {
  const int ix = static_cast<int>(std::floor((p_m.x() - origin_m_.x()) / resolution_m_));
  const int iy = static_cast<int>(std::floor((p_m.y() - origin_m_.y()) / resolution_m_));
  if (ix < 0 || iy < 0 || ix >= nx_ || iy >= ny_) return kUnreached;
  const float d = distance_m_[static_cast<size_t>(index(ix, iy))];
  // Cell-centre distances: a point may be up to half a diagonal off.
  return std::isinf(d) ? kUnreached : std::max(0.0, d - resolution_m_ * std::sqrt(0.5));
}

}  // namespace parkrl
