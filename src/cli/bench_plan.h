// parkrl bench plan: the planner controller's planning time per tier (median,
// p95), success of its searches, and the cost of one footprint check in a
// full lot.
#pragma once

#include <string>
#include <vector>

namespace parkrl {

// Plans `episodes` scenarios of each spec; prints a table row per spec.
int bench_plan(const std::vector<std::string>& spec_files, int episodes, double seconds);

}  // namespace parkrl
