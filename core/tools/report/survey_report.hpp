#pragma once
// `seafuse report`: a picture of a survey — the track, the samples coloured by
// one parameter with a colour bar and a scale bar, and every parameter's time
// series — as SVG written directly, and a one-page summary in Markdown.

#include <filesystem>
#include <optional>
#include <string>

#include "report/fleet_survey_data.hpp"

namespace sf {

struct ReportOptions {
  std::filesystem::path survey;         ///< the GeoPackage
  std::optional<FleetSelection> fleet;  ///< instead: a vessel and a time range in the fleet database
  std::filesystem::path output_dir;
  std::string parameter;  ///< column to colour by; empty: the first with values
  std::string title;      ///< empty: the file's name (the vessel's, from the database)
};

struct ReportFiles {
  std::filesystem::path svg, summary;
};

ReportFiles write_report(const ReportOptions& options);

/// "temperature_degC" → {"temperature", "°C"}; "specific_conductance_uS_per_cm" →
/// {"specific conductance", "µS/cm"}.
std::pair<std::string, std::string> parameter_label(const std::string& column);

}  // namespace sf
