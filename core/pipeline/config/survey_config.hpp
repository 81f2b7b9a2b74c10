#pragma once
// outputs.survey of a vessel file: where the survey
// database goes and which filter places its records.

#include <cstdint>
#include <filesystem>
#include <string>

namespace sf {

struct SurveyOutputConfig {
  std::string filter;  ///< whose states make the track and place the samples
  double max_wait_s = 5.0;
  double history_s = 30.0;  ///< states kept for lagged samples (≥ the longest lag)
  std::filesystem::path geopackage;
  bool overwrite = false;              ///< replace an existing file (else append to it)
  std::filesystem::path geojson, csv;  ///< exports written at the end; may be empty
  double track_rate_hz = 1.0;
  /// Records (samples, soundings, quantities) held in memory while the file
  /// cannot be written (a full disk), the oldest given up beyond: ~28 h of a
  /// 1 Hz sonde, ~3 h of a 10 Hz sounder, at most ~60 MB.
  int hold_records = 100000;
};

}  // namespace sf
