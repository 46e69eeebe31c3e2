// parkrl bench decide: what one decision of a planner-free policy costs on
// one core, sensing and observation included (median, p99), beside what
// Hybrid A* costs to plan the same scenarios (median, p95).
#pragma once

#include <string>
#include <vector>

namespace parkrl {

// Drives `episodes` held-out scenarios (parkrl eval's, seed 1000) of each
// spec with the checkpoint's policy; prints a row per spec. `mask`: the
// action mask's settings as `parkrl eval --mask` takes them (empty: the
// run's own).
int bench_decide(const std::string& checkpoint, const std::vector<std::string>& spec_files, int episodes,
                 const std::string& mask = "");

}  // namespace parkrl
