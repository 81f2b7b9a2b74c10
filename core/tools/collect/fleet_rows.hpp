#pragma once
// Fleet rows from what the vessels publish on DDS: a georeferenced sample or
// sounding, a state of the track, and the three kinds of diagnostics.

#include "Diagnostics.h"
#include "FusedState.h"
#include "WaterQualitySample.h"
#include "collect/fleet_schema.hpp"

namespace sf {

/// A water-quality sample or a sounding (`table`: samples or soundings).
FleetRow placed_record_row(FleetTable table, const msg::WaterQualitySample& m);
FleetRow track_row(const msg::FusedState& m);
FleetRow health_row(const msg::SensorDiagnostics& m);
FleetRow health_row(const msg::FilterDiagnostics& m);
FleetRow health_row(const msg::OutputDiagnostics& m);

}  // namespace sf
