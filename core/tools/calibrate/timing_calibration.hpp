#pragma once
// `seafuse calibrate timing`: the time offsets of a survey's sensors against the
// GPS positions, from the motion they all see (docs/timing-calibration.md):
//   - the GPS velocity's lag: the positions against the integrated velocity;
//   - the IMU's offset: the course over ground against the integrated yaw rate;
//   - the compass's lag: its heading against the integrated yaw rate.

#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "calibrate/time_shift.hpp"
#include "dataset/dataset_reader.hpp"

namespace sf::calibrate {

struct TimingOptions {
  /// Courses slower than this are too noisy to follow a turn (σ_course = σ_v / v).
  double min_speed_mps = 1.0;
  /// The GPS antenna's lever arm (body frame FRD, m): the antenna of a mast
  /// swings across the track as the boat rolls, 7 cm/s at 1.2 m for a 3°
  /// roll every 6 s, a 2° wobble of the course that is taken off with the
  /// IMU's rates (the IMU's stream must be in body axes: its mounting applied).
  Eigen::Vector3d gps_lever_arm_b_m = Eigen::Vector3d::Zero();
  ShiftOptions shift;
};

/// Each offset is a stamp minus the true time of what it reports (seconds),
/// the GPS positions' time being the truth; unset where the data cannot tell
/// (no heading stream, no turn, no velocity).
struct TimingCalibration {
  std::optional<ShiftEstimate> gps_velocity_lag;
  std::optional<ShiftEstimate> imu_offset;
  std::optional<ShiftEstimate> compass_lag;
  double duration_s = 0;
  std::size_t imu_samples = 0, fixes = 0, velocities = 0, headings = 0;
};

/// The estimate fed one measurement at a time, in time order (IMU samples in
/// body axes): from a dataset, or from a vessel's recordings as they replay.
class TimingCalibrator {
 public:
  explicit TimingCalibrator(const TimingOptions& options = {});
  ~TimingCalibrator();
  TimingCalibrator(const TimingCalibrator&) = delete;
  TimingCalibrator& operator=(const TimingCalibrator&) = delete;

  void add(const Measurement& m);
  /// The three offsets from everything added.
  TimingCalibration finish();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Reads every measurement of `reader` and estimates the three offsets.
TimingCalibration calibrate_timing(DatasetReader& reader, const TimingOptions& options = {});

/// The report: each offset with its 1σ and what it rests on, and what to put
/// in the vessel file (the sensors named as the mapping names them).
void print_timing(const TimingCalibration& c, const DatasetMapping& mapping, std::FILE* out);

}  // namespace sf::calibrate
