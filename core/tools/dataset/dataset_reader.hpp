#pragma once
// Reads a dataset folder in the documented CSV layout (docs/dataset-format.md)
// as one time-ordered stream of measurements, so data from elsewhere runs
// through the filters without the parsers. The files are read row by row as
// the measurements are taken: memory does not grow with the dataset's length.

#include <filesystem>
#include <map>
#include <memory>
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

class DatasetStream;

class DatasetReader {
 public:
  /// Opens imu.csv and gps.csv and, when present, mag.csv and heading.csv, of
  /// the streams `mapping` uses. The measurements' sensor names point into
  /// `mapping`, which must outlive them. Throws std::runtime_error
  /// "file:line: …" for a missing file or column.
  DatasetReader(const std::filesystem::path& folder, const DatasetMapping& mapping, const DatasetOptions& options = {});
  ~DatasetReader();
  DatasetReader(DatasetReader&&) noexcept;

  /// The next measurement by time of validity (at equal times: IMU, GPS fix,
  /// GPS velocity, magnetometer, heading), nullopt after the last. Each row is
  /// checked against the SDK's contract (sf/validate.hpp) as a plugin's output
  /// is. Throws std::runtime_error "file:line: column 'name' (n) …" for a
  /// malformed row, and for a row dated before the one above it (each file is
  /// in time order, as a recording is).
  std::optional<Measurement> next();

  /// Rows read so far: each file's count once next() has given nullopt.
  std::size_t imu_rows() const, gps_rows() const, mag_rows() const, heading_rows() const;
  /// truth.csv, when the folder has one.
  const std::optional<std::filesystem::path>& truth() const { return truth_; }

 private:
  std::size_t rows_of(std::size_t stream) const;

  std::vector<std::unique_ptr<DatasetStream>> streams_;  ///< imu, gps, mag, heading; null: not read
  std::optional<std::filesystem::path> truth_;
};

}  // namespace sf
