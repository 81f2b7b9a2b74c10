#pragma once
// A vessel's recordings read back through its own sensor plugins: every sensor
// a replay, played as fast as it can be read, into a consumer (and, for
// seafuse smooth, one filter), with nothing published or written.

#include <string>

#include "config/vessel_config.hpp"
#include "fusion/pipeline.hpp"

namespace sf {

/// The vessel as a pass over its recordings runs it: speed 0, no filter, no
/// output. Throws std::runtime_error naming the first live sensor, with
/// `live_hint` (what to do instead) appended.
VesselConfig recordings_pass(const VesselConfig& vessel, const std::string& live_hint);

/// Runs `pass` with `consumer` fed every measurement in time order; returns
/// the measurements released.
std::uint64_t replay_recordings(const VesselConfig& pass, FusionConsumer& consumer);

}  // namespace sf
