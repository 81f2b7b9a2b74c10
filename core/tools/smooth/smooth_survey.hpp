#pragma once
// `seafuse smooth`: the survey smoothed after it is over. The vessel's
// recordings are replayed through its GPS/INS filter, which keeps the record
// of its forward pass (or a record kept during the survey is read); the
// Rauch–Tung–Striebel smoother runs backwards over it; the smoothed trajectory
// is written with its covariance, and every water-quality sample of the
// survey's GeoPackage is placed again on it, beside its real-time placement.

#include <cstdio>
#include <filesystem>
#include <string>

namespace sf {

struct SmoothOptions {
  std::filesystem::path vessel;
  std::string filter;             ///< empty: the survey's filter, else the vessel's first gps_ins_ekf
  std::filesystem::path record;   ///< a record the filter kept during the survey; empty: replay the recordings
  std::filesystem::path out_dir;  ///< the smoothed trajectory goes to <out_dir>/<filter>_smoothed.csv
  double rate_hz = 0;             ///< states written at most this often (0: every IMU sample)
  std::filesystem::path scratch;  ///< where the forward pass's record goes; empty: the system's temporary folder
};

/// Prints what it did; returns the exit status. Throws ConfigError for a bad
/// vessel file, std::runtime_error for what cannot be smoothed (a live sensor
/// and no record, no GPS/INS filter) and for file errors.
int smooth_survey(const SmoothOptions& options, std::FILE* out);

}  // namespace sf
