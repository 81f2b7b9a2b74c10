#pragma once
// `seafuse evaluate`: runs a vessel's filters (their parameters from its file)
// over a dataset folder in the CSV layout and prints the accuracy table against
// the dataset's truth.csv.

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

namespace sf {

struct VesselConfig;
struct DatasetMapping;

struct EvaluateOptions {
  std::filesystem::path vessel;
  std::filesystem::path dataset;
  std::string filter;  ///< only this filter; empty: all
  bool json = false;
  std::vector<std::string> maps;  ///< "stream=sensor" overrides (imu, gps, mag, heading)
  /// gps.csv velocities' 1σ per axis where it has no sigma_vel_mps column.
  double gps_velocity_sigma_mps = 0.1;
  bool imu_stamp_at_start = false;       ///< imu.csv rows stamped at the start of their interval
  std::filesystem::path trajectory_dir;  ///< empty: no trajectories written
  std::string window;                    ///< "t0:t1" seconds from the start; empty: all
  std::string outages;                   ///< "N:S"; empty: none
  /// Also smooth each GPS/INS filter's pass (Rauch–Tung–Striebel) and score the
  /// smoothed trajectory beside it, as "<filter>_smoothed".
  bool smooth = false;
};

/// Which vessel sensor each dataset stream belongs to: by default the first
/// microstrain_gx2 (imu, mag), topcon_gps or csv_gnss (gps) and nmea_compass
/// (heading); "stream=sensor" overrides. Throws std::runtime_error for an
/// override that names no stream or no sensor of the vessel.
DatasetMapping dataset_mapping_for(const VesselConfig& v, const std::vector<std::string>& overrides);

/// Exit status when a filter never produced a state to score.
inline constexpr int kExitNeverAligned = 3;

/// Returns the process exit status (0, or kExitNeverAligned); throws ConfigError
/// for a bad vessel file or mapping, std::runtime_error for a malformed dataset,
/// std::invalid_argument for a bad option value.
int evaluate_dataset(const EvaluateOptions& options, std::FILE* out);

}  // namespace sf
