#pragma once
// JSON forms of measurements and states, for `seafuse decode`, `seafuse echo
// --json` and JSON-lines files. Field names carry units, as in the SDK.

#include <nlohmann/json.hpp>

#include "sf/fused_state.hpp"
#include "sf/measurement.hpp"

namespace sf {

nlohmann::json to_json(const Measurement& measurement);
nlohmann::json to_json(const FusedState& state);

/// A state written by to_json, back (its `filter` left empty: the caller keeps the
/// name, since FusedState only views it). Throws nlohmann::json::exception or
/// std::invalid_argument naming the field for a missing or malformed one.
FusedState fused_state_from_json(const nlohmann::json& j);

}  // namespace sf
