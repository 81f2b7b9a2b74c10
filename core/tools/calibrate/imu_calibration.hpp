#pragma once
// `seafuse calibrate imu`: the Allan deviation of each axis of a static IMU
// recording, the three noise terms fitted to it, the vessel file's imu_noise
// block they give, and the log–log plot (docs/imu-calibration.md).

#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include "calibrate/allan_deviation.hpp"
#include "calibrate/noise_fit.hpp"

namespace sf::calibrate {

struct AxisCalibration {
  std::vector<AllanPoint> curve;
  NoiseTerms terms;
};

struct ImuCalibration {
  std::array<AxisCalibration, 3> gyro, accel;  ///< x, y, z of the body (or sensor) frame
  double rate_hz = 0;
  double duration_s = 0;
  std::size_t samples = 0;
};

/// A static recording's samples: times (s) and the six axes (gx, gy, gz in
/// rad/s, ax, ay, az in m/s²), and where each came from, for errors.
struct ImuRecording {
  std::string source;  ///< the file
  std::vector<double> t_s;
  std::array<std::vector<double>, 6> axes;
  std::vector<int> lines;  ///< each sample's line in a CSV; empty: samples are counted

  void add(double t, const std::array<double, 6>& values) {
    t_s.push_back(t);
    for (int i = 0; i < 6; ++i) axes[i].push_back(values[i]);
  }
  /// "file:line" or "file: IMU sample n".
  std::string where(std::size_t i) const {
    return lines.empty() ? source + ": IMU sample " + std::to_string(i + 1) : source + ":" + std::to_string(lines[i]);
  }
};

/// Checks that the recording is long and unbroken (no gap over 1.5 sample
/// intervals: "where: …"), and fits each axis.
ImuCalibration calibrate_imu(const ImuRecording& recording);

/// Reads a dataset's imu.csv (docs/dataset-format.md: t_s, ax, ay, az, gx, gy,
/// gz) recorded at rest, checks that it is unbroken (no gap over 1.5 sample
/// intervals: "file:line: …"), and fits each axis.
ImuCalibration calibrate_imu_csv(const std::filesystem::path& imu_csv);

/// The `imu_noise:` block for gps_ins_ekf's params: per sensor the largest
/// axis's white noise and random walk (the filter takes one figure for all
/// three axes), each axis's figures and the bias instability in comments.
std::string imu_noise_yaml(const ImuCalibration& c);

/// The log–log plot: the gyro's and the accelerometer's Allan deviation per
/// axis, with the fitted model dashed and the slopes −½ and +½ marked.
void write_allan_svg(const ImuCalibration& c, const std::filesystem::path& file);

}  // namespace sf::calibrate
