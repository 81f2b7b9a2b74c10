#pragma once
/// @file
/// The SDK's ABI version. A plugin built against one version is refused by a
/// runtime of another, because the measurement, state and interface layouts a
/// plugin compiles in must be the ones the runtime hands it.

#include <cstdint>

namespace sf {

/// Bump whenever a type or virtual interface in core/include/sf/ changes layout.
// 2: FilterPlugin::health(); 3: resets, NIS mean, GnssFix 2-D/geoid/sources;
// 4: Measurement gained DepthSounding, WaterSpeed, WaterCurrent and Quantity (the
//    variant's size and alternatives changed: every plugin must be rebuilt).
// 5: FilterContext::wants_state() (a virtual added: a plugin built for 4 must be rebuilt).
inline constexpr std::uint32_t kAbiVersion = 5;

}  // namespace sf
