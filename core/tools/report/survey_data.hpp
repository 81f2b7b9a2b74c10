#pragma once
// A survey database read back for reporting: the samples' times, positions,
// flags and parameter columns, and the track.

#include <filesystem>
#include <map>
#include <string>
#include <vector>

class OGRLayer;

namespace sf {

struct SurveyData {
  struct Sample {
    double t_s = 0;  ///< seconds since the UTC epoch
    double lat_deg = 0, lon_deg = 0, h95_m = 0;
    std::string iho_s44_order;  ///< the IHO S-44 order its h95 meets (empty in older files)
    bool has_fix = false;
    std::uint32_t flags = 0;
    std::map<std::string, double> values;  ///< column name → value (present only when set)
  };
  std::vector<Sample> samples;
  std::vector<std::vector<std::pair<double, double>>> track;  ///< segments of (lon, lat)
  std::vector<std::string> parameters;                        ///< parameter column names, in table order
  /// The "soundings" layer the same way (empty when the survey has none).
  std::vector<Sample> soundings;
  std::vector<std::string> sounding_columns;
};

/// The points of a layer (or an SQL result) with the survey layers' columns: a
/// time (t_ns), a position, flags and every other real column as a value.
/// `source` names the file or database in errors.
void read_survey_points(const std::string& source, OGRLayer* layer, std::vector<SurveyData::Sample>& out,
                        std::vector<std::string>& columns);

/// Reads the "samples", "soundings" and "track" layers. Throws std::runtime_error naming the file.
SurveyData read_survey(const std::filesystem::path& gpkg);

}  // namespace sf
