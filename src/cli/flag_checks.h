// Bounds of the command-line counts, checked once the flags are parsed and
// before any work (docs/input_limits.md, "Flags"): each episode or
// scenario a count asks for is simulated, held in memory or written.
#pragma once

#include <string>

namespace parkrl {

// Episodes of eval, drive, render and the benchmarks: each is kept whole
// (its steps, its scenario) until the metrics are written.
constexpr int kMaxEpisodesFlag = 10'000;

// Throws InputError "FLAG must be in [LO, HI], found V".
void require_flag_in(const std::string& flag, long long value, long long lo, long long hi);
// The same for a real value; NaN is outside every range.
void require_flag_within(const std::string& flag, double value, double lo, double hi);

}  // namespace parkrl
