#pragma once
// Reads a dataset folder in the documented CSV layout (docs/dataset-format.md)
// into time-ordered measurements, so data from elsewhere runs through the
// filters without the parsers.

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "sf/measurement.hpp"
#include "sf/mounting.hpp"

namespace sf {

/// Which vessel sensor each dataset stream is attributed to (its mounting and
/// filter inputs apply); empty: the stream is not used.
struct DatasetMapping {
  std::string imu, gps, mag, heading;
};

struct DatasetOptions {
  /// Where each sensor sits: imu.csv and mag.csv are in their sensor's frame and
  /// are rotated into the body frame as an IMU plugin does (rotate_into_body).
  std::map<std::string, Mounting, std::less<>> mountings;
  /// The 1σ per axis of gps.csv's velocities when it has no sigma_vel_mps column
  /// (or the field is empty).
  double gps_velocity_sigma_mps = 0.1;
  /// What an imu.csv row's t_s marks in the interval its values cover: its end
  /// (seafuse's convention: the filters hold a sample over the interval that
  /// ends at its time, as an IMU's integrated outputs mean) or its start (a
  /// simulator integrating forward, state(t + dt) = f(state(t), imu(t))): each
  /// row is then dated at the next row's time.
  enum class ImuStamp { end, start };
  ImuStamp imu_stamp = ImuStamp::end;
};

struct Dataset {
  std::vector<Measurement> measurements;  ///< sorted by time of validity
  std::optional<std::filesystem::path> truth;
  std::size_t imu_rows = 0, gps_rows = 0, mag_rows = 0, heading_rows = 0;
};

/// Loads imu.csv, gps.csv and, when present, mag.csv, heading.csv and truth.csv.
/// Throws std::runtime_error "file:line: column 'name' (n) …" for a malformed file.
Dataset load_dataset(const std::filesystem::path& folder, const DatasetMapping& mapping,
                     const DatasetOptions& options = {});

}  // namespace sf
