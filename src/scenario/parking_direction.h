// Which way the car may end up in its slot: nose in, backed in, or either.
// Shared by the spec (what to draw) and the scenario (what was drawn).
#pragma once

namespace parkrl {

enum class ParkingDirection { kForward, kReverse, kEither };
const char* to_string(ParkingDirection v);  // forward | reverse | either

}  // namespace parkrl
