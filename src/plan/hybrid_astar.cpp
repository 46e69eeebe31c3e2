#include "plan/hybrid_astar.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <queue>
#include <unordered_map>
#include <unordered_set>

#include "plan/rear_axle.h"

namespace parkrl {

namespace {

// A start nearer a static than the margin keeps its own clearance within this distance.
constexpr double kStartZoneM = 1.5;
// Shots are checked at this spacing before the fine check_step_m pass.
constexpr double kCoarseCheckM = 0.25;
// A funnel move shorter than this ends the funnel.
constexpr double kMinFunnelMoveM = 0.2;
// Shifted goals keep this much of the slot's spare length at each end.
constexpr double kGoalShiftSpareM = 0.1;
// The smaller slot margin applies while the car's centre is within this of the target slot.
constexpr double kSlotZoneM = 1.0;

}  // namespace

int count_cusps(const std::vector<GearPose>& poses) {
  int n = 0;
  for (size_t i = 1; i < poses.size(); ++i) n += poses[i].gear != poses[i - 1].gear ? 1 : 0;
  return n;
}

double path_length_m(const std::vector<GearPose>& poses) {
  double len = 0.0;
  for (size_t i = 1; i < poses.size(); ++i) len += (poses[i].pose.position() - poses[i - 1].pose.position()).norm();
  return len;
}

// One search's scratch state: nodes, the open heap and the lattice table.
struct HybridAStar::Search {
  struct Node {
    Pose2 rear;
    double g = 0.0;
    int parent = -1;
    int gear = 1;         // of the primitive that reached it
    int steer = -1;       // index of its steering sample; -1 for the start
  };
  std::vector<Node> nodes;
  using Entry = std::pair<double, int>;  // f, node
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
  std::unordered_map<uint64_t, int> best;  // lattice cell -> its cheapest node so far
  std::unordered_set<uint64_t> closed;
  std::vector<GearPose> shot_poses;  // a shot's samples while it is checked
};

// A candidate analytic expansion: the Reeds-Shepp path (with its final
// straight) from a node, the goal it reaches and the solution's total cost.
struct HybridAStar::Shot {
  RsPath path;
  int goal = -1;
  double cost = 0.0;
};

HybridAStar::HybridAStar(const Scenario& scenario, const VehicleParams& vehicle, const PlannerConfig& config)
    : scenario_(scenario), vehicle_(vehicle), config_(config),
      max_steer_rad_(config.steer_limit_fraction * vehicle.max_steer_rad),
      radius_m_(vehicle.wheelbase_m / std::tan(max_steer_rad_)),
      checker_(scenario, vehicle.length_m, vehicle.width_m, config.margin_m) {
  near_slot_ = scenario.target.box;
  near_slot_.length_m += 2.0 * kSlotZoneM;
  near_slot_.width_m += 2.0 * kSlotZoneM;
  // The disc about the rear axle that the footprint always covers: a rear
  // axle whose grid cell lies nearer a static than that (less the cell's
  // half diagonal) is certainly in collision, so the grid distance never
  // overestimates.
  const double rear_overhang_m = 0.5 * (vehicle.length_m - vehicle.wheelbase_m);
  const double disc_m = std::min(0.5 * vehicle.width_m, rear_overhang_m);
  const double clearance_m = std::max(0.0, disc_m - std::sqrt(0.5) * config.grid_resolution_m);
  // Goals: the slot centre at each accepted heading, and shifted along the
  // slot's length as far as the footprint stays inside it; the grid
  // heuristic of the centre serves the shifted goals too.
  const OrientedBox& slot = scenario.target.box;
  const double shift_m = std::max(0.0, 0.5 * (slot.length_m - vehicle.length_m) - kGoalShiftSpareM);
  const Vec2 along = heading_dir(slot.heading_rad);
  for (size_t hi = 0; hi < scenario.target.goal_headings_rad.size(); ++hi) {
    const double h = scenario.target.goal_headings_rad[hi];
    const Pose2 centre_rear = rear_of({slot.centre_m.x(), slot.centre_m.y(), h});
    auto grid = std::make_shared<const GridHeuristic>(scenario, centre_rear.position(), clearance_m,
                                                      config.grid_resolution_m);
    for (double shift : {0.0, shift_m, -shift_m}) {
      const Vec2 c = slot.centre_m + shift * along;
      Goal g;
      g.rear = rear_of({c.x(), c.y(), h});
      g.heading = static_cast<int>(hi);
      g.shifted = shift != 0.0;
      g.grid = grid;
      goals_.push_back(std::move(g));
      if (shift_m <= 0.0) break;
    }
  }
  const size_t base_goals = goals_.size();
  for (size_t i = 0; i < base_goals; ++i) {
    if (!goals_[i].shifted) add_funnels(Goal(goals_[i]));
  }
  rs_ = std::make_unique<ReedsShepp>(radius_m_);
}

void HybridAStar::add_funnels(const Goal& goal) {
  const double step = config_.path_step_m;
  // Full lock: the moves are short and slow, and the slot is where every
  // centimetre of turning counts.
  const double lock_kappa = std::tan(vehicle_.max_steer_rad) / vehicle_.wheelbase_m;
  for (int first_gear : {1, -1}) {
    for (int side : {1, -1}) {
      for (bool straight_first : {false, true}) {
        // The way out: poses with the gear of the move that reaches them.
        std::vector<GearPose> out{{goal.rear, 0}};
        const int moves = config_.funnel_moves + (straight_first ? 1 : 0);
        for (int move = 0; move < moves; ++move) {
          // A straight first move backs up to the room behind, then the turning starts the other way.
          const bool straight = straight_first && move == 0;
          const int gear = ((move + (straight_first ? 1 : 0)) % 2 == 0) ? first_gear : -first_gear;
          // Steering that keeps the heading turning towards `side` in either gear.
          const double kappa = straight ? 0.0 : side * gear * lock_kappa;
          const Pose2 from = out.back().pose;
          const size_t before = out.size();
          for (double d = step; d <= config_.funnel_move_m + 1e-9; d += step) {
            const Pose2 q = arc_advance(from, kappa, gear * d);
            if (!pose_free(centre_of(q))) break;
            out.push_back({q, gear});
          }
          if (out.size() - before < static_cast<size_t>(kMinFunnelMoveM / step)) {
            out.resize(before);
            if (straight) continue;  // no room behind: start turning at once
            break;
          }
          if (straight) continue;  // a funnel goal only once the turning has begun
          // A funnel goal at the end of this move: the way back in is `out` reversed.
          Goal g = goal;
          g.shifted = true;
          g.rear = out.back().pose;
          g.tail.clear();
          g.tail_cost_m = 0.0;
          for (size_t k = out.size() - 1; k-- > 0;) {
            const int park_gear = -out[k + 1].gear;
            g.tail.push_back({out[k].pose, park_gear});
            g.tail_cost_m += step * (park_gear < 0 ? config_.reverse_cost_factor : 1.0);
          }
          g.tail_cost_m += config_.gear_change_cost_m * count_cusps(g.tail);
          goals_.push_back(std::move(g));
        }
      }
    }
  }
}

HybridAStar::~HybridAStar() = default;

Pose2 HybridAStar::rear_of(const Pose2& centre) const { return rear_axle_pose(centre, vehicle_.wheelbase_m); }

Pose2 HybridAStar::centre_of(const Pose2& rear) const { return body_centre_pose(rear, vehicle_.wheelbase_m); }

bool HybridAStar::pose_free(const Pose2& centre) const {
  return pose_free(centre, std::min(config_.slot_margin_m, config_.margin_m));
}

bool HybridAStar::pose_free(const Pose2& centre, double slot_margin_m) const {
  const bool near = near_slot_.contains(centre.position());
  return checker_.free_with_margin(centre, near ? slot_margin_m : config_.margin_m);
}

double HybridAStar::heuristic_m(const Pose2& rear) const {
  double h = GridHeuristic::kUnreached;
  for (const Goal& g : goals_) {
    if (!g.shifted) h = std::min(h, std::max(rs_->distance_m(rear, g.rear), g.grid->distance_m(rear.position())));
  }
  return h;
}

PlanResult HybridAStar::plan(const Pose2& start) const {
  // Stages, each with a share of the limits: plain shots first; then funnel
  // goals, whose full-lock wiggles leave the tracker no steering to correct
  // with; last, both with the smaller last-resort slot clearance.
  struct Stage {
    bool funnels;
    double slot_margin_m;
    double share;
  };
  const bool has_funnels = std::any_of(goals_.begin(), goals_.end(), [](const Goal& g) { return !g.tail.empty(); });
  const double slot = std::min(config_.slot_margin_m, config_.margin_m);
  const double last = std::min(config_.last_resort_slot_margin_m, slot);
  std::vector<Stage> stages;
  if (!has_funnels) {
    stages = {{false, slot, 1.0}};
  } else if (last < slot) {
    const PlannerConfig::StageShares& sh =
        is_parallel_slot(scenario_.target) ? config_.stage_shares_parallel : config_.stage_shares;
    stages = {{false, slot, sh.plain}, {true, slot, sh.funnel}, {true, last, sh.last_resort}};
  } else {
    // A slot margin already at the last resort: no last stage.
    stages = {{false, slot, 0.4}, {true, slot, 0.6}};
  }
  PlanResult result;
  int expansions = 0;
  double time_s = 0.0;
  for (const Stage& st : stages) {
    result = search(start, st.funnels, st.share, st.slot_margin_m, false);
    expansions += result.expansions;
    time_s += result.time_s;
    if (result.found) break;
  }
  result.expansions = expansions;
  result.time_s = time_s;
  return result;
}

PlanResult HybridAStar::shot(const Pose2& start) const {
  // The start node's own shot decides; nothing is expanded.
  return search(start, true, 1.0, std::min(config_.slot_margin_m, config_.margin_m), true);
}

// What one search fixes before it starts: the lattice, the primitives, the
// clearances (the start's own, when it stands closer to a static than the
// margin) and which goals it shoots at.
struct HybridAStar::Query {
  bool funnels = false;
  double slot_margin_m = 0.0;
  double res_xy = 0.0, res_th = 0.0;
  int heading_bins = 1;
  Vec2 origin = Vec2::Zero();
  std::vector<double> steer_rad;  // the primitives' steering samples
  double step = 0.0;              // a primitive's arc length
  // Children are checked coarsely when generated; the few that are expanded
  // are checked finely first (lazy checking: most children never are).
  int sub = 1, fine_sub = 1;
  double start_margin_m = 0.0;
  Vec2 start_centre = Vec2::Zero();
};

HybridAStar::Query HybridAStar::make_query(const Pose2& start, bool funnels, double slot_margin_m) const {
  Query q;
  q.funnels = funnels;
  q.slot_margin_m = slot_margin_m;
  q.res_xy = config_.xy_resolution_m;
  q.res_th = deg_to_rad(config_.heading_resolution_deg);
  q.heading_bins = std::max(1, static_cast<int>(std::lround(2.0 * kPi / q.res_th)));
  q.origin = scenario_.bounds.min_m;
  const int n_steer = std::max(1, config_.steer_samples);
  q.steer_rad.resize(static_cast<size_t>(n_steer));
  for (int k = 0; k < n_steer; ++k) q.steer_rad[k] = n_steer == 1 ? 0.0 : max_steer_rad_ * (-1.0 + 2.0 * k / (n_steer - 1));
  q.step = config_.primitive_length_m;
  q.sub = std::max(1, static_cast<int>(std::ceil(q.step / kCoarseCheckM)));
  q.fine_sub = std::max(1, static_cast<int>(std::ceil(q.step / config_.check_step_m)));
  // A start already closer to a static than the margin (a car put down by
  // hand, or stopped after a tracking error) gets the clearance it has
  // while it is still near where it stands, so that it can drive away.
  q.start_margin_m = config_.margin_m;
  while (q.start_margin_m > 0.0 && !checker_.free_with_margin(start, q.start_margin_m)) {
    q.start_margin_m = q.start_margin_m > 0.02 ? 0.5 * q.start_margin_m : 0.0;
  }
  q.start_centre = start.position();
  return q;
}

uint64_t HybridAStar::cell_of(const Query& q, const Pose2& rear) const {
  const uint64_t ix = static_cast<uint64_t>(std::max(0.0, std::floor((rear.x_m - q.origin.x()) / q.res_xy)));
  const uint64_t iy = static_cast<uint64_t>(std::max(0.0, std::floor((rear.y_m - q.origin.y()) / q.res_xy)));
  const double th = rear.heading_rad < 0.0 ? rear.heading_rad + 2.0 * kPi : rear.heading_rad;
  const uint64_t it = static_cast<uint64_t>(std::lround(th / q.res_th)) % static_cast<uint64_t>(q.heading_bins);
  return (ix << 40) | (iy << 16) | it;
}

bool HybridAStar::clear(const Query& q, const Pose2& centre) const {
  if (q.start_margin_m < config_.margin_m && (centre.position() - q.start_centre).norm() < kStartZoneM) {
    return checker_.free_with_margin(centre, q.start_margin_m);
  }
  return pose_free(centre, q.slot_margin_m);
}

bool HybridAStar::arc_clear(const Query& q, const Search& s, int ni) const {
  const Search::Node& n = s.nodes[ni];
  if (n.parent < 0) return true;
  const Pose2& from = s.nodes[n.parent].rear;
  const double kappa = std::tan(q.steer_rad[n.steer]) / vehicle_.wheelbase_m;
  for (int j = 1; j < q.fine_sub; ++j) {
    if (!clear(q, centre_of(arc_advance(from, kappa, n.gear * q.step * j / q.fine_sub)))) return false;
  }
  return true;
}

// Collision-free shots from a node to a goal: a Reeds-Shepp path to a pose
// short of the goal, then a straight into it. Checked from the end
// backwards, where the obstacles are.
bool HybridAStar::shot_clear(const Query& q, Search& s, const Pose2& from, const Shot& c) const {
  // A coarse pass first: most shots fail, and fail fast.
  for (double step_m : {kCoarseCheckM, config_.check_step_m}) {
    s.shot_poses.clear();
    rs_sample(from, c.path, radius_m_, step_m, &s.shot_poses);
    for (auto it = s.shot_poses.rbegin(); it != s.shot_poses.rend(); ++it) {
      if (!clear(q, centre_of(it->pose))) return false;
    }
  }
  return true;
}

double HybridAStar::shot_cost(const Search& s, int ni, const Shot& c) const {
  const Search::Node& node = s.nodes[ni];
  double cost = 0.0;
  int gear = node.steer >= 0 ? node.gear : 0;
  for (const RsSegment& seg : c.path.segments) {
    const int g = seg.length_m < 0.0 ? -1 : 1;
    cost += std::abs(seg.length_m) * (g < 0 ? config_.reverse_cost_factor : 1.0);
    if (gear != 0 && g != gear) cost += config_.gear_change_cost_m;
    gear = g;
  }
  const Goal& goal = goals_[static_cast<size_t>(c.goal)];
  if (!goal.tail.empty()) {
    cost += goal.tail_cost_m;
    if (gear != 0 && goal.tail.front().gear != gear) cost += config_.gear_change_cost_m;
  }
  return node.g + cost;
}

// The cheapest collision-free shot from node `ni` to any goal the query
// shoots at; per goal, the longest final straight that fits.
bool HybridAStar::try_shot(const Query& q, Search& s, int ni, Shot* out) const {
  const Pose2 from = s.nodes[ni].rear;
  bool any = false;
  for (size_t gi = 0; gi < goals_.size(); ++gi) {
    if (!q.funnels && !goals_[gi].tail.empty()) continue;
    const Pose2& goal = goals_[gi].rear;
    bool this_goal = false;
    const bool funnel = !goals_[gi].tail.empty();
    for (double straight : {config_.final_straight_m, 0.5 * config_.final_straight_m, 0.0}) {
      if (funnel && straight > 0.0) continue;
      for (int gear : {1, -1}) {
        if (straight <= 0.0 && gear < 0) continue;
        const Pose2 pre{goal.x_m - gear * straight * std::cos(goal.heading_rad),
                        goal.y_m - gear * straight * std::sin(goal.heading_rad), goal.heading_rad};
        // A straight that starts blocked fails shot_clear whatever the curve
        // before it: skip the Reeds-Shepp words (most of a shot's cost; in a
        // tight slot most straights start in a neighbour).
        if (straight > 0.0 && !clear(q, centre_of(pre))) continue;
        Shot c;
        c.path = rs_->path(from, pre);
        if (straight > 0.0) {
          c.path.segments.push_back({RsSegmentKind::kStraight, gear * straight});
          c.path.length_m += straight;
        }
        c.goal = static_cast<int>(gi);
        c.cost = shot_cost(s, ni, c);
        if (any && c.cost >= out->cost) continue;
        if (!shot_clear(q, s, from, c)) continue;
        *out = std::move(c);
        any = this_goal = true;
      }
      if (this_goal) break;  // the longest straight that fits
    }
  }
  return any;
}

// Node `ni`'s children, one per gear and steering sample, each kept only
// when its cell has no cheaper node.
void HybridAStar::expand(const Query& q, Search& s, int ni) const {
  const Search::Node node = s.nodes[ni];
  const int n_steer = static_cast<int>(q.steer_rad.size());
  for (int gear : {1, -1}) {
    for (int k = 0; k < n_steer; ++k) {
      const double kappa = std::tan(q.steer_rad[k]) / vehicle_.wheelbase_m;
      Pose2 r = node.rear;
      bool free = true;
      for (int j = 1; j <= q.sub && free; ++j) {
        r = arc_advance(node.rear, kappa, gear * q.step * j / q.sub);
        free = clear(q, centre_of(r));
      }
      if (!free) continue;
      const uint64_t ck = cell_of(q, r);
      if (s.closed.count(ck)) continue;
      double g = node.g + q.step * (gear < 0 ? config_.reverse_cost_factor : 1.0) +
                 config_.steer_cost_m_per_m * q.step * std::abs(q.steer_rad[k]) / max_steer_rad_;
      if (node.steer >= 0) {
        if (gear != node.gear) g += config_.gear_change_cost_m;
        g += config_.steer_change_cost_m * std::abs(q.steer_rad[k] - q.steer_rad[node.steer]) / max_steer_rad_;
      }
      auto it = s.best.find(ck);
      if (it != s.best.end() && s.nodes[it->second].g <= g) continue;
      const double h = heuristic_m(r);
      if (!std::isfinite(h)) continue;
      s.nodes.push_back({r, g, ni, gear, k});
      const int idx = static_cast<int>(s.nodes.size()) - 1;
      s.best[ck] = idx;
      s.open.push({g + config_.heuristic_weight * h, idx});
    }
  }
}

// The path: the primitives from the start to the shot's node, then the
// shot, then the funnel's tail; sampled at path_step_m, as body centres.
void HybridAStar::write_path(const Query& q, const Search& s, int found_node, const Shot& found,
                             PlanResult* result) const {
  std::vector<int> chain;
  for (int i = found_node; i >= 0; i = s.nodes[i].parent) chain.push_back(i);
  std::reverse(chain.begin(), chain.end());
  std::vector<GearPose> rear;
  rear.push_back({s.nodes[0].rear, chain.size() > 1 ? s.nodes[chain[1]].gear : 1});
  const double out_step = config_.path_step_m;
  const int out_sub = std::max(1, static_cast<int>(std::ceil(q.step / out_step)));
  for (size_t c = 1; c < chain.size(); ++c) {
    const Search::Node& from = s.nodes[chain[c - 1]];
    const Search::Node& to = s.nodes[chain[c]];
    const double kappa = std::tan(q.steer_rad[to.steer]) / vehicle_.wheelbase_m;
    for (int j = 1; j <= out_sub; ++j) rear.push_back({arc_advance(from.rear, kappa, to.gear * q.step * j / out_sub), to.gear});
  }
  rs_sample(s.nodes[found_node].rear, found.path, radius_m_, out_step, &rear);
  const Goal& reached = goals_[static_cast<size_t>(found.goal)];
  rear.insert(rear.end(), reached.tail.begin(), reached.tail.end());
  if (rear.size() > 1 && chain.size() == 1) rear[0].gear = rear[1].gear;
  result->found = true;
  result->shot_length_m = found.path.length_m;
  result->path.goal = reached.heading;
  result->path.poses.reserve(rear.size());
  for (const GearPose& r : rear) {
    const Pose2 c = centre_of(r.pose);
    result->path.poses.push_back({c, r.gear, !checker_.free(c)});
  }
  result->path.length_m = path_length_m(result->path.poses);
  result->path.cusps = count_cusps(result->path.poses);
}

PlanResult HybridAStar::search(const Pose2& start, bool funnels, double budget_share, double slot_margin_m,
                               bool shot_only) const {
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  PlanResult result;
  auto finish = [&](const std::string& why) {
    result.time_s = std::chrono::duration<double>(Clock::now() - t0).count();
    result.why_not = why;
    return result;
  };
  if (goals_.empty()) return finish("the target has no goal heading");
  if (std::none_of(goals_.begin(), goals_.end(), [&](const Goal& g) { return pose_free(centre_of(g.rear), slot_margin_m); })) {
    return finish("the goal pose itself is blocked");
  }
  const Pose2 start_rear = rear_of(start);
  const double h0 = heuristic_m(start_rear);
  if (!std::isfinite(h0)) return finish("the goal cannot be reached from the start (the grid search finds no way)");

  const Query q = make_query(start, funnels, slot_margin_m);
  Search s;
  s.nodes.reserve(4096);
  s.nodes.push_back({start_rear, 0.0, -1, 1, -1});
  s.open.push({config_.heuristic_weight * h0, 0});
  s.best[cell_of(q, start_rear)] = 0;

  int found_node = -1;
  Shot found;
  int expansions = 0;
  int refine_left = -1;  // expansions left to look for a cheaper solution once one is found
  while (!s.open.empty()) {
    const auto [f, ni] = s.open.top();
    s.open.pop();
    const uint64_t key = cell_of(q, s.nodes[ni].rear);
    if (s.closed.count(key)) continue;
    if (!arc_clear(q, s, ni)) {
      // The cell stays open for another way in.
      if (auto it = s.best.find(key); it != s.best.end() && it->second == ni) s.best.erase(it);
      continue;
    }
    s.closed.insert(key);
    ++expansions;
    const bool out_of_time = (expansions & 255) == 0 &&
                             std::chrono::duration<double>(Clock::now() - t0).count() > budget_share * config_.max_time_s;
    if (out_of_time || expansions > budget_share * config_.max_expansions) {
      if (found_node >= 0) break;  // the best solution so far
      result.expansions = expansions;
      return finish(out_of_time ? "time limit reached" : "expansion limit reached");
    }
    // Analytic expansion, more often near the goal.
    double grid_m = GridHeuristic::kUnreached;
    for (const Goal& g : goals_) grid_m = std::min(grid_m, g.grid->distance_m(s.nodes[ni].rear.position()));
    const int every = grid_m < config_.shot_near_within_m ? config_.shot_every_near : config_.shot_every;
    if (shot_only || expansions % std::max(1, every) == 1 || every == 1) {
      Shot c;
      if (try_shot(q, s, ni, &c) && (found_node < 0 || c.cost < found.cost)) {
        found_node = ni;
        found = std::move(c);
        if (refine_left < 0) refine_left = config_.refine_expansions;
      }
    }
    if (shot_only) break;
    if (refine_left >= 0 && refine_left-- == 0) break;
    if (found_node >= 0 && f >= found.cost) break;  // nothing left in the heap can be cheaper
    expand(q, s, ni);
  }
  result.expansions = expansions;
  if (found_node < 0) return finish(shot_only ? "no collision-free shot from here" : "the search space is exhausted: no collision-free path");
  write_path(q, s, found_node, found, &result);
  return finish("");
}

}  // namespace parkrl
