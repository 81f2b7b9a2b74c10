#pragma once
// One vessel's survey read back from the fleet database (`seafuse report
// --database`), in the same form as a GeoPackage's.

#include <cstdint>
#include <limits>
#include <string>

#include "report/survey_data.hpp"

namespace sf {

struct FleetSelection {
  std::string connection;  ///< libpq connection string (GDAL's "PG:" driver reads it)
  std::string schema = "seafuse";
  std::string vessel;
  std::int64_t from_ns = std::numeric_limits<std::int64_t>::min();  ///< inclusive
  std::int64_t to_ns = std::numeric_limits<std::int64_t>::max();    ///< exclusive
};

/// Its samples, soundings and track (one segment per run of states without a
/// gap over 30 s). Throws std::runtime_error naming the database.
SurveyData read_fleet_survey(const FleetSelection& selection);

}  // namespace sf
