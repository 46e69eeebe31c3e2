// Bounds on what a scenario spec or vehicle file may ask for, checked while
// reading, before any work or memory is spent (docs/input_limits.md gives
// the reasons). A value beyond a bound is an InputError at its key and line.
#pragma once

#include "sumo/input_limits.h"

namespace parkrl::spec_limits {

// A slot (m): from a motorcycle bay to a coach bay.
inline constexpr double kMaxSlotWidthM = 10.0;
inline constexpr double kMaxSlotLengthM = 25.0;
// A road vehicle (m): the EU's maxima are 18.75 m by 2.55 m by 4 m.
inline constexpr double kMaxVehicleLengthM = 20.0;
inline constexpr double kMaxVehicleWidthM = 4.0;
inline constexpr double kMaxVehicleHeightM = 5.0;
// Obstacles scattered in one lot: each is placed by rejection sampling.
inline constexpr int kMaxObstacles = 1'000;
inline constexpr double kMaxObstacleSizeM = 20.0;
// Offsets and jitters inside the lot (m) and angles (deg).
inline constexpr double kMaxJitterM = 5.0;
inline constexpr double kMaxHeadingDeg = 180.0;
// Attempts to draw one scenario, and the feasibility oracle's search.
inline constexpr int kMaxAttempts = 100'000;
inline constexpr int kMaxExpansions = 10'000'000;
// Their product: the oracle's worst case for one scenario (minutes, at a
// few hundred thousand expansions per second).
inline constexpr double kMaxAttemptExpansions = 1e8;
// Moving traffic: vehicles, recorded time (s), its period (s), speeds
// (m/s), and the poses a scenario holds (vehicles x horizon / period; each
// a few dozen bytes in memory, more in a scenario's JSON).
inline constexpr int kMaxTrafficVehicles = 50;
inline constexpr double kMaxTrafficHorizonS = 600.0;
inline constexpr double kMinTrafficPeriodS = 0.02;
inline constexpr double kMaxTrafficSpeedM_S = 30.0;
inline constexpr double kMaxWalkingSpeedM_S = 5.0;  // a runner
inline constexpr double kMaxTrafficPoses = 200'000;
// Positions and distances: within the lot's largest extent.
inline constexpr double kMaxCoordinateM = sumo_limits::kMaxCoordinateM;
inline constexpr double kMaxDistanceM = sumo_limits::kMaxLotExtentM;

}  // namespace parkrl::spec_limits
