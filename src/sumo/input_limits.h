// Bounds on what a SUMO file may ask parkrl to build, checked while reading,
// before any work or memory is spent on it (docs/input_limits.md gives the
// reasons and the table). A value beyond a bound is bad input: an InputError
// naming the file, the line, the attribute and the bound.
#pragma once

namespace parkrl::sumo_limits {

// Every position parkrl reads (m): SUMO networks of whole regions span tens
// of kilometres (netconvert's offsets included).
inline constexpr double kMaxCoordinateM = 100'000.0;

// The lot's extent on either axis (m): the largest surface car parks are a
// few hundred metres across. The planner's grid heuristic (0.3 m cells) and
// the bird's-eye image (16 px/m) grow with its square: 500 m is 2.8 million
// cells and an 8,000-pixel image.
inline constexpr double kMaxLotExtentM = 500.0;

// A slot, lane or area width or length (m): a bus bay is 15 m, a lane 3-5 m.
inline constexpr double kMaxSizeM = 50.0;

// Points in one shape: SUMO's own lanes have tens.
inline constexpr int kMaxShapePoints = 10'000;

// Slots of one parkingArea (roadsideCapacity plus <space> elements), and of
// the whole lot: the largest car parks hold a few thousand; beyond this a
// scenario's JSON and every scan over the slots grow without purpose.
inline constexpr int kMaxSlotsPerArea = 10'000;
inline constexpr int kMaxSlotsPerLot = 20'000;

}  // namespace parkrl::sumo_limits
