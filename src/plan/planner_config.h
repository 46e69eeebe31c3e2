// PlannerConfig: the settings of the Hybrid A* parker (docs/architecture.md: one
// definition struct, units in the names, defaults measured on the tiers in
// docs/planner.md). Plain data; thread-safe to share.
#pragma once

namespace parkrl {

struct PlannerConfig {
  // The lattice: states closer than this share a cell (and only the cheaper stays).
  double xy_resolution_m = 0.3;
  double heading_resolution_deg = 6.0;
  // Motion primitives: arcs of this length at `steer_samples` curvatures from
  // -max to +max of the planning steer limit, forwards and backwards.
  double primitive_length_m = 0.6;
  int steer_samples = 5;
  // The car plans within this share of its steering limit, so that the
  // tracker keeps steering authority to correct errors on the tightest arcs.
  double steer_limit_fraction = 0.92;
  // Collision checks along arcs and shots: at most this far apart. Not more
  // than the slot margin: a corner can slip between checks spaced wider
  // than the clearance they keep (seen at 0.2 m with a 0.05 m margin).
  double check_step_m = 0.05;
  // Clearance kept to every static (the footprint is grown by it). The last
  // approach into the slot uses `slot_margin_m` (tight parallel slots).
  double margin_m = 0.1;
  double slot_margin_m = 0.05;
  // When nothing is found with that, a last search with this near the slot
  // (the tightest parallel slots; the ODE car then touches now and then).
  double last_resort_slot_margin_m = 0.03;
  // Costs, in metres of forward driving.
  double reverse_cost_factor = 1.5;   // per metre driven backwards
  double gear_change_cost_m = 3.0;    // per cusp
  double steer_change_cost_m = 1.0;   // per full-scale change of steering between primitives
  double steer_cost_m_per_m = 0.05;   // per metre at full steering
  // Heuristic weight (1: A*; > 1 trades optimality for speed).
  double heuristic_weight = 1.6;
  // Analytic expansion: a Reeds-Shepp shot to the goal every this many
  // expansions, and every `shot_every_near` once the grid distance is below
  // `shot_near_within_m` (the shots cost more than the rest of an expansion).
  int shot_every = 8;
  int shot_every_near = 4;
  double shot_near_within_m = 8.0;
  // Shots end with a straight of this length into the goal, in either gear
  // (then half of it, then none), so that the car arrives aligned.
  double final_straight_m = 1.0;
  // After the first solution, keep expanding this many nodes and keep the
  // cheapest solution found (fewer cusps, less reversing).
  int refine_expansions = 150;
  // Funnels: back-and-forth moves at the planning steer limit out of the
  // slot (at most this many, each at most `funnel_move_m` long).
  int funnel_moves = 8;
  double funnel_move_m = 2.0;
  // 2-D grid heuristic (Dijkstra from the goal over obstacles).
  double grid_resolution_m = 0.3;
  // The search's stages (HybridAStar::plan) and their shares of the limits:
  // plain shots; then funnel goals too; then those with the last-resort slot
  // clearance. Into a parallel slot the way in is the funnel's back and
  // forth, and a plain stage that cannot end in a tight slot spends its
  // whole share first, so parallel slots have their own shares.
  struct StageShares {
    double plain = 0.3;
    double funnel = 0.4;
    double last_resort = 0.3;
  };
  StageShares stage_shares;           // bays and angled stalls
  StageShares stage_shares_parallel;  // parallel slots (is_parallel_slot)
  // Limits: "no path" when either is reached.
  int max_expansions = 60000;
  double max_time_s = 2.0;
  // The output path's spacing.
  double path_step_m = 0.05;
};

}  // namespace parkrl
