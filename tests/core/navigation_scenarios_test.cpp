// The navigation scenarios end to end: simulated recordings in their wire formats
// (NMEA text, GX2 binary frames, compass NMEA), through the real plugins, the
// time-ordered queue and the GPS/INS EKF plugin, scored against the truth.

#include <gtest/gtest.h>

#include <algorithm>

#include <fstream>
#include <sstream>

#include "config/vessel_config.hpp"
#include "run/runtime.hpp"
#include "sim/survey_simulator.hpp"
#include "temp_dir.hpp"

namespace sf {
namespace {

struct Row {
  double t_s;
  std::uint32_t status, faulty;
};

std::vector<Row> ekf_rows(const std::filesystem::path& csv) {
  std::ifstream in(csv);
  std::vector<Row> rows;
  std::string line;
  const auto fields = [](const std::string& text) {
    std::vector<std::string> f;
    std::stringstream ss(text);
    for (std::string x; std::getline(ss, x, ',');) f.push_back(x);
    if (!text.empty() && text.back() == ',') f.emplace_back();
    return f;
  };
  std::getline(in, line);
  const auto header = fields(line);
  const auto at = [&](const char* name) {
    return static_cast<std::size_t>(std::find(header.begin(), header.end(), name) - header.begin());
  };
  const std::size_t t = at("t_ns"), filter = at("filter"), status = at("status"), faulty = at("faulty_inputs");
  while (std::getline(in, line)) {
    const auto f = fields(line);
    if (f.size() != header.size() || f[filter] != "ekf") continue;
    rows.push_back({std::stod(f[t]) * 1e-9, static_cast<std::uint32_t>(std::stoul(f[status], nullptr, 16)),
                    static_cast<std::uint32_t>(std::stoul(f[faulty], nullptr, 16))});
  }
  return rows;
}

class NavigationScenarioTest : public ::testing::Test {
 protected:
  RunSummary run(const sim::SurveyConfig& survey, bool second_imu = false) {
    files_ = sim::write_survey(survey, dir_.path());
    std::string yaml = R"(vessel: scenario-boat
sensors:
  - {name: gps, plugin: topcon_gps, transport: {type: replay, file: gps_main.nmea},
     mounting: {lever_arm_m: [0, 0, -1.2]}}
  - {name: imu, plugin: microstrain_gx2, transport: {type: replay, file: imu.sfcap}, params: {command: 0xCB}}
  - name: compass
    plugin: nmea_compass
    transport: {type: replay, file: compass.sfcap}
    params:
      declination_deg: 2.5
      sigma_heading_deg: 0.55
      latency_ms: 20
      deviation_table: [[0, 0.83], [30, 1.41], [60, 1.32], [90, 1.20], [120, 1.34], [150, 1.39],
                        [180, 0.77], [210, -0.57], [240, -2.04], [270, -2.79], [300, -2.22], [330, -0.63]]
)";
    if (second_imu)
      yaml +=
          "  - {name: imu_b, plugin: microstrain_gx2, transport: {type: replay, file: imu_b.sfcap}, params: {command: "
          "0xCB}}\n";
    yaml += std::string("filters:\n  - {name: ekf, plugin: gps_ins_ekf, inputs: [imu, gps, compass") +
            (second_imu ? ", imu_b" : "") + R"(], params: {heading_source: compass}}
outputs:
  files: [{type: csv, path: state.csv}]
  truth: {file: truth.csv}
)";
    Runtime runtime(load_vessel_config(dir_.write("boat.yaml", yaml)));
    return runtime.run();
  }

  sim::SurveyConfig survey(double duration_s) const {
    sim::SurveyConfig s;
    s.write_dataset = false;
    s.scenario.seed = 3;
    s.scenario.start_ns = *utc_to_ns(2026, 6, 15, 9, 0, 0);
    s.scenario.path.duration_s = duration_s;
    return s;
  }
  double start_s() const { return 1781514000.0; }

  test::TempDir dir_;
  sim::SurveyFiles files_;
};

TEST_F(NavigationScenarioTest, NominalSurveyThroughTheWireFormats) {
  const RunSummary s = run(survey(180));
  const ErrorStats& ekf = s.filter_errors.at("ekf");
  const ErrorStats& raw = s.sensor_errors.at("gps");
  EXPECT_EQ(s.sensors.at(1).counters.messages, files_.imu_frames);  // every GX2 frame parsed
  EXPECT_EQ(s.sensors.at(2).counters.messages, files_.compass_lines);
  EXPECT_EQ(s.queue.late + s.queue.overflow + s.queue.forced, 0u);
  EXPECT_LT(ekf.horizontal_rms_m(), 0.5 * raw.horizontal_rms_m());  // the navigation issue's aim
  EXPECT_LT(ekf.heading_rms_deg(), 1.0);
  EXPECT_GE(ekf.nees_in_band_fraction(), 0.8);
}

TEST_F(NavigationScenarioTest, GpsOutageIsFlaggedAsDeadReckoningAndRecovered) {
  auto config = survey(240);
  config.scenario.gps_outage_start_s = 150;
  config.scenario.gps_outage_s = 60;
  const RunSummary s = run(config);
  int flagged_during = 0, flagged_after = 0, during = 0;
  for (const Row& r : ekf_rows(dir_ / "state.csv")) {
    const double t = r.t_s - start_s();
    if (t > 153 && t < 210) {
      ++during;
      flagged_during += (r.status & kDeadReckoning) != 0;
    }
    if (t > 215) flagged_after += (r.status & kDeadReckoning) != 0;
  }
  EXPECT_GT(during, 5000);  // states kept flowing at 100 Hz through the outage
  EXPECT_EQ(flagged_during, during);
  EXPECT_EQ(flagged_after, 0);
  EXPECT_EQ(files_.gps_no_fix_epochs, 300u);  // the receiver said "no fix" for 60 s at 5 Hz
  const ErrorStats& ekf = s.filter_errors.at("ekf");
  EXPECT_GT(ekf.outage_states, 500u);  // scored at 10 Hz while no fix came
  EXPECT_GT(ekf.max_outage_drift_m, 0.0);
}

TEST_F(NavigationScenarioTest, AHundredMetreJumpDoesNotMoveTheFusedPosition) {
  auto config = survey(180);
  config.scenario.gps_jump_start_s = 120;
  config.scenario.gps_jump_s = 5;
  config.scenario.gps_jump_east_m = 100;
  const RunSummary s = run(config);
  EXPECT_GT(s.sensor_errors.at("gps").max_horizontal_m, 95.0);
  // Following the jump would put the error near 100 m; the worst error (at the
  // alignment transient, not at the jump) is an order of magnitude below that.
  EXPECT_LT(s.filter_errors.at("ekf").max_horizontal_m, 10.0);
}

TEST_F(NavigationScenarioTest, AFaultyImuIsReportedInTheFusedState) {
  auto config = survey(240);
  config.scenario.second_imu = true;
  config.scenario.faulty_imu_start_s = 120;
  config.scenario.faulty_imu_gyro_ramp_dps_per_s = 0.05;
  run(config, true);
  double first_flag = -1;
  std::uint32_t faulty = 0;
  for (const Row& r : ekf_rows(dir_ / "state.csv")) {
    if (first_flag < 0 && (r.status & kSensorFault)) first_flag = r.t_s - start_s();
    faulty = r.faulty;
  }
  EXPECT_GT(first_flag, 120);
  EXPECT_LT(first_flag, 180);
  EXPECT_EQ(faulty, 1u << 3);  // imu_b, the fourth input
}

}  // namespace
}  // namespace sf
