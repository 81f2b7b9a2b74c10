#pragma once
// `seafuse import-sonde`: a sonde's own log (an EcoWatch or KorEXO export, or a
// capture of its output) placed on a recorded track (docs/ysi-sonde.md §8). The file goes through the vessel's sonde
// plugin with the sonde's clock as the time (time_source: sonde); each sample is placed from the recorded states
// exactly as live samples are (interpolated at its time, the probe's lever arm rotated by the attitude, the uncertainty
// of both), then appended to the survey database.

#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "survey/clock_offset.hpp"

namespace sf {

struct ImportSondeOptions {
  std::filesystem::path file;          ///< the sonde's log
  std::filesystem::path vessel;        ///< the sonde's params and mounting
  std::filesystem::path states;        ///< fused states as JSON lines (outputs.files jsonl states)
  std::filesystem::path survey;        ///< the GeoPackage to append to (created if missing)
  std::string sensor;                  ///< the vessel's sonde; empty: its only ysi_sonde sensor
  std::string filter;                  ///< whose states; empty: outputs.survey's, else the file's first
  std::optional<double> utc_offset_h;  ///< the sonde clock minus UTC; default: the vessel's
  std::optional<std::string> date_order;
  /// The sonde clock's error after the UTC offset, seconds (t_true = t_log − offset),
  /// or "auto": estimated from the survey's live samples of the same readings.
  std::string clock_offset = "0";
  double max_wait_s = 5.0;  ///< how far outside the recorded track a sample is still placed
  std::vector<std::filesystem::path> plugin_path;
};

struct ImportSondeResult {
  std::uint64_t measurements = 0;  ///< samples the file gave (a lagged reading gives several)
  std::uint64_t parse_errors = 0;
  std::uint64_t states = 0;
  std::uint64_t written = 0, placed = 0, extrapolated = 0, state_gap = 0, no_fix = 0;
  std::uint64_t already_in_survey = 0;  ///< the same reading, already there (live, or imported before)
  double clock_offset_s = 0;
  std::optional<ClockOffsetEstimate> estimate;
  double median_h95_m = 0, max_h95_m = 0;  ///< of the samples written with a fix
};

/// Throws ConfigError, PluginLoadError or std::runtime_error naming the file.
ImportSondeResult import_sonde(const ImportSondeOptions& options);

/// The figures, one line each; returns the exit code (1 when nothing was written).
int print_import_sonde(const ImportSondeResult& result, std::FILE* out);

}  // namespace sf
