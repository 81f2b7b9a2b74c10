#pragma once
// `seafuse sim`: a deterministic (seeded) synthetic survey written as the
// recordings each sensor plugin would read, plus the true trajectory and the
// same data in the dataset CSV layout (docs/dataset-format.md).

#include <cstdint>
#include <filesystem>

#include "sim/survey_scenario.hpp"

namespace sf::sim {

struct SurveyConfig {
  ScenarioConfig scenario;
  /// Fraction of NMEA sentences with one bit flipped (tests the parser's counting).
  double corrupt_fraction = 0.0;
  double truth_rate_hz = 20.0;
  /// The GX2 reply written (accel + rate + magnetometer).
  std::uint8_t gx2_command = 0xCB;
  bool write_dataset = true;
};

struct SurveyFiles {
  std::filesystem::path gps, imu, imu_b, compass, sonde, sonde_truth, sounder, sounder_truth, speed_log, truth, dataset;
  std::uint64_t gps_epochs = 0;         ///< with a fix
  std::uint64_t gps_no_fix_epochs = 0;  ///< during an outage
  std::uint64_t corrupted_sentences = 0;
  std::uint64_t imu_frames = 0, compass_lines = 0, sonde_lines = 0, sounder_pings = 0, speed_log_readings = 0;
};

/// Writes into `dir` (created if needed): gps_main.nmea (GGA, GST, RMC), imu.sfcap
/// (GX2 frames with receive times), imu_b.sfcap with a second IMU, compass.sfcap
/// (HDG lines with receive times), sonde.sfcap (YSI 6-series lines with receive
/// times) and sonde_truth.csv (the probe's true position and the water's true
/// values), sounder.sfcap (echo-sounder DPT, DBT and MTW with receive times) and
/// sounder_truth.csv (the true bottom point of each ping), speed_log.sfcap (VBW and
/// VHW of a speed log in a steady current), truth.csv, and dataset/ in the CSV layout.
SurveyFiles write_survey(const SurveyConfig& config, const std::filesystem::path& dir);

/// The compass-swing table of the simulated compass: [sensor heading, correction]
/// every `step_deg`, the correction being what turns the sensor's heading magnetic.
std::vector<std::pair<double, double>> compass_swing(const CompassSimConfig& c, double step_deg = 30.0);

}  // namespace sf::sim
