#pragma once
/// @file
/// The contract every measurement keeps (measurement.hpp), checked in one place: the
/// runtime applies it to what every sensor plugin emits and to what DDS input
/// receives, and the fuzz targets to what the parsers make of any input. A
/// measurement that breaks it is never fused: one NaN latitude would make every
/// later state of a Kalman filter NaN.

#include <optional>
#include <string>

#include "sf/measurement.hpp"

namespace sf {

/// Why `m` breaks the contract — the first rule it breaks, e.g. "GnssFix latitude
/// not finite or outside [-90, 90]" — or nullopt when it keeps it:
///  - every number finite;
///  - positions on the globe (latitude in [-90, 90], longitude in [-180, 180]);
///  - headings and courses in [0, 360); 1σ values positive;
///  - covariances with finite entries and a non-negative diagonal;
///  - orientations unit quaternions (to 1e-6);
///  - a water-quality sample with at least one parameter, each named, each value finite;
///  - depths not negative;
///  - a Quantity named in [a-z0-9_] (a letter first, at most 64), a unit of at most 32
///    characters, 1 to kMaxQuantityValues values and no sigma or one per value.
std::optional<std::string> contract_violation(const Measurement& m);

}  // namespace sf
