#pragma once
// Runs the GPS/INS filter in-process on a simulated survey (no wire formats): the
// simulator's readings become SDK measurements, and each published state is
// compared with the truth of its instant.

#include <functional>
#include <string>
#include <vector>

#include "gps_ins_filter.hpp"
#include "sim/survey_scenario.hpp"

namespace sf::ins::test {

struct StateError {
  double t_s;
  sim::TrueState truth;
  Eigen::Matrix<double, 9, 1> error;  ///< [pos NED m, vel NED m/s, attitude NED rad]
  Eigen::Matrix<double, 9, 9> cov;
  bool gps_present;
  std::uint32_t status;
};

/// [position NED m, velocity NED m/s, attitude NED rad] of `state` − `truth`.
Eigen::Matrix<double, 9, 1> state_error(const FusedState& state, const sim::TrueState& truth);

/// A survey of `duration_s` from 2026-06-15 09:00 UTC with the simulator's defaults.
sim::ScenarioConfig survey(double duration_s, std::uint64_t seed);

/// The filter configuration whose noise model matches the simulator's IMU.
GpsInsConfig matched_config(const sim::ScenarioConfig& scenario);
/// The same with the magnetometer fused, its field and noise the simulator's.
GpsInsConfig with_magnetometer(GpsInsConfig config, const sim::ScenarioConfig& scenario);

/// Which of the simulated readings reach the filter, and how.
struct RunOptions {
  bool gps_velocity = true;  ///< false: the receiver gives fixes only
  /// The compass's headings come from this sensor ("compass"; "gps" for a
  /// dual-antenna receiver's HDT); empty: no headings at all.
  std::string heading_sensor = "compass";
  /// The IMU's magnetometer as measurements of a sensor of its own ("mag",
  /// without specific force or angular rate), as a dataset's mag.csv is.
  bool separate_magnetometer = false;
  /// The speed log's VBW readings as WaterSpeed of sensor "log".
  bool speed_log = false;
};

/// Runs the scenario; `each` sees every published state's error (at `rate_hz`).
/// Returns the filter for inspection.
GpsInsFilter run_filter(const sim::ScenarioConfig& scenario, const GpsInsConfig& config, double rate_hz,
                        const std::function<void(const StateError&)>& each, const RunOptions& options = {});

}  // namespace sf::ins::test
