// The tiers table (tools/benchmark_tiers.sh): from a folder of `parkrl
// drive` and `parkrl eval` outputs, one row per tier and controller
// (success, collision and timeout with their intervals, path, gears, steps,
// compute; the policy with the Reeds-Shepp shot is a row of its own, and so
// are a planner-free policy and its shot), the
// paired time to park of the policy against the planner, and the oracle's
// share of scenarios without a path. A tier whose episodes are all the same
// problem (every controller's episodes identical: a fixed scene such as the
// paper's) is reported as one scene, without intervals.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace parkrl {

struct TiersTableOptions {
  std::string dir;                 // DIR/<tier>/<controller>/metrics.json, planner.json; DIR/<tier>/policy_time.json, oracle.log
  std::vector<std::string> tiers;  // in table order; tiers without outputs are left out
  int episodes = 100;              // as run (for the header)
  uint64_t seed = 1000;
  std::string checkpoint;          // the policy's run folder, empty without one
  bool shot = false;               // the policy also ran with the shot (DIR/<tier>/policy_shot/)
  // A planner-free policy's run folder (DIR/<tier>/planner_free/, with the
  // shot planner_free_shot/), empty without one; and the eval flags it ran
  // with (its action mask), for the header.
  std::string planner_free;
  std::string planner_free_flags;
  int max_steps = 600;             // the built-in controllers' decision limit
};

// The Markdown. InputError naming the file for a malformed output.
std::string tiers_table_markdown(const TiersTableOptions& options);

}  // namespace parkrl
