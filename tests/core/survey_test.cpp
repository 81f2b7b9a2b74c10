// The survey end to end: a simulated sonde in its RS-232 format, through the
// plugin, the queue and georeferencing, into the GeoPackage — read back with
// GDAL's own ogrinfo, not our code — and scored against the simulated truth.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>

#include "config/vessel_config.hpp"
#include "evaluation/csv_table.hpp"
#include "run/runtime.hpp"
#include "sf/geodesy.hpp"
#include "sf/iho_s44.hpp"
#include "sim/survey_simulator.hpp"
#include "temp_dir.hpp"

namespace sf {
namespace {

std::string run_command(const std::string& command) {
  std::string out;
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(command.c_str(), "r"), pclose);
  char buffer[4096];
  while (pipe && fgets(buffer, sizeof buffer, pipe.get())) out += buffer;
  return out;
}

// "name (Type) = value" lines of `ogrinfo -al -q` output, one map per feature.
std::vector<std::map<std::string, std::string>> ogr_features(const std::filesystem::path& gpkg,
                                                             const std::string& layer) {
  std::stringstream in(run_command("ogrinfo -al -q " + gpkg.string() + " " + layer + " 2>&1"));
  std::vector<std::map<std::string, std::string>> features;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("OGRFeature(", 0) == 0) {
      features.emplace_back();
      continue;
    }
    const auto paren = line.find(" ("), eq = line.find(") = ");
    if (features.empty() || paren == std::string::npos || eq == std::string::npos) continue;
    std::string name = line.substr(0, paren);
    name.erase(0, name.find_first_not_of(' '));
    features.back()[name] = line.substr(eq + 4);
  }
  return features;
}

class SurveyTest : public ::testing::Test {
 protected:
  void SetUp() override {
    sim::SurveyConfig survey;
    survey.write_dataset = false;
    survey.scenario.seed = 9;
    survey.scenario.start_ns = *utc_to_ns(2026, 6, 15, 9, 0, 0);
    survey.scenario.path.duration_s = 240;
    files_ = sim::write_survey(survey, dir_.path());
  }

  RunSummary run() {
    const std::string yaml = R"(vessel: survey-boat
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
  - {name: sonde, plugin: ysi_sonde, transport: {type: replay, file: sonde.sfcap},
     mounting: {lever_arm_m: [0.5, 0.0, 0.6]}, params: {latency_ms: 100, lag_s: {do_saturation: 8, do_concentration: 8}}}
  - {name: sounder, plugin: nmea_depth, transport: {type: replay, file: sounder.sfcap},
     mounting: {lever_arm_m: [-1.0, 0.0, 0.5]}, params: {latency_ms: 50, sigma_m: 0.03, sigma_fraction: 0.002}}
filters:
  - {name: ekf, plugin: gps_ins_ekf, inputs: [imu, gps, compass], params: {heading_source: compass}}
outputs:
  survey: {filter: ekf, geopackage: out/survey.gpkg, geojson: out/survey.geojson, csv: out/samples.csv}
)";
    Runtime runtime(load_vessel_config(dir_.write("boat.yaml", yaml)));
    return runtime.run();
  }

  test::TempDir dir_;
  sim::SurveyFiles files_;
};

TEST_F(SurveyTest, EverySampleLandsInTheGeoPackageWhereItWasTaken) {
  const RunSummary s = run();
  // One line a second, each split into the lagged DO pair and the rest.
  EXPECT_EQ(s.samples.placed, 2 * files_.sonde_lines);
  const auto features = ogr_features(dir_ / "out/survey.gpkg", "samples");
  ASSERT_EQ(features.size(), 2 * files_.sonde_lines) << "ogrinfo read a different number of samples";

  // The truth: the probe's true position and the water's true values at each second.
  const CsvTable truth =
      CsvTable::load(files_.sonde_truth, {"t_s", "probe_lat_deg", "probe_lon_deg", "probe_h_m", "Temp"});
  const int c_t = truth.column("t_s"), c_lat = truth.column("probe_lat_deg"), c_lon = truth.column("probe_lon_deg");
  const int c_temp = truth.column("Temp");
  const double t0 = truth.at(0, c_t);
  int scored = 0, inside = 0, no_fix = 0;
  double sum_sq = 0;
  for (const auto& f : features) {
    if (!f.count("temperature_degC") || f.at("temperature_degC") == "(null)") continue;  // the lagged DO rows
    const double t = std::stoll(f.at("t_ns")) * 1e-9;
    const auto row = static_cast<std::size_t>(std::lround(t - t0));  // the line of that second
    ASSERT_LT(row, truth.rows());
    // The value written is the sonde's reading: truth plus 0.01 °C noise, printed to 0.01.
    EXPECT_NEAR(std::stod(f.at("temperature_degC")), truth.at(row, c_temp), 0.06);
    if (f.at("flags_text").find("no_fix") != std::string::npos) {
      ++no_fix;
      continue;
    }
    const LocalTangentPlane plane(truth.at(row, c_lat), truth.at(row, c_lon), 0.0);
    const Eigen::Vector3d e = plane.ned_from_lla_deg(std::stod(f.at("lat_deg")), std::stod(f.at("lon_deg")), 0.0);
    const double h = e.head<2>().norm();
    sum_sq += h * h;
    inside += h <= std::stod(f.at("h95_m"));
    ++scored;
    // Its IHO S-44 order is the one its stated h95 meets at the probe's depth.
    ASSERT_TRUE(f.count("depth_m"));
    EXPECT_EQ(f.at("iho_s44_order"), iho_s44_name(iho_s44_order(std::stod(f.at("h95_m")), std::stod(f.at("depth_m")))));
  }
  const double fraction = static_cast<double>(inside) / scored;
  std::printf(
      "georeferencing: %d samples scored, horizontal RMS %.2f m, %.1f %% inside their stated 95 %% "
      "circle, %d without a fix (before alignment)\n",
      scored, std::sqrt(sum_sq / scored), 100 * fraction, no_fix);
  EXPECT_GT(scored, 200);
  EXPECT_GE(fraction, 0.95);  // the water-quality issue's criterion
  EXPECT_LE(no_fix, 10);      // only the seconds before the EKF aligns
  EXPECT_TRUE(std::filesystem::exists(dir_ / "out/survey.geojson"));
  EXPECT_TRUE(std::filesystem::exists(dir_ / "out/samples.csv"));
}

TEST_F(SurveyTest, EverySoundingLandsAtTheBottomItSounded) {
  const RunSummary s = run();
  EXPECT_EQ(s.soundings.placed, files_.sounder_pings);             // DPT makes them; DBT (the same pings) does not
  EXPECT_EQ(s.quantities.placed, (files_.sounder_pings + 1) / 2);  // MTW once a second
  const auto features = ogr_features(dir_ / "out/survey.gpkg", "soundings");
  ASSERT_EQ(features.size(), files_.sounder_pings) << "ogrinfo read a different number of soundings";

  // The truth: the bottom point each ping's beam reached.
  const CsvTable truth =
      CsvTable::load(files_.sounder_truth, {"t_s", "bottom_lat_deg", "bottom_lon_deg", "bottom_h_m"});
  const int c_t = truth.column("t_s"), c_lat = truth.column("bottom_lat_deg");
  const int c_lon = truth.column("bottom_lon_deg"), c_h = truth.column("bottom_h_m");
  const double t0 = truth.at(0, c_t), rate_hz = 2.0;
  int scored = 0, inside_h = 0, inside_v = 0;
  double sum_sq_v = 0;
  for (const auto& f : features) {
    if (f.at("flags_text").find("no_fix") != std::string::npos) continue;
    const double t = std::stoll(f.at("t_ns")) * 1e-9;
    const auto row = static_cast<std::size_t>(std::lround((t - t0) * rate_hz));  // the ping at that time
    ASSERT_LT(row, truth.rows());
    ASSERT_NEAR(truth.at(row, c_t), t, 0.01) << "the sounding's time is not its ping's";
    EXPECT_NEAR(std::stod(f.at("draft_m")), 0.5, 1e-12);  // from DPT's offset
    const LocalTangentPlane plane(truth.at(row, c_lat), truth.at(row, c_lon), truth.at(row, c_h));
    const Eigen::Vector3d e =
        plane.ned_from_lla_deg(std::stod(f.at("lat_deg")), std::stod(f.at("lon_deg")), std::stod(f.at("height_m")));
    inside_h += e.head<2>().norm() <= std::stod(f.at("h95_m"));
    inside_v += std::abs(e.z()) <= std::stod(f.at("v95_m"));
    sum_sq_v += e.z() * e.z();
    ++scored;
  }
  std::printf(
      "soundings: %d scored, bottom height RMS %.3f m, %.1f %% inside their stated 95 %% circle, "
      "%.1f %% inside their 95 %% vertical bound\n",
      scored, std::sqrt(sum_sq_v / scored), 100.0 * inside_h / scored, 100.0 * inside_v / scored);
  EXPECT_GT(scored, 400);
  EXPECT_GE(static_cast<double>(inside_h) / scored, 0.95);
  EXPECT_GE(static_cast<double>(inside_v) / scored, 0.95);
}

TEST_F(SurveyTest, TheTrackLayerHoldsTheFusedTrack) {
  run();
  const std::string info = run_command("ogrinfo -so " + (dir_ / "out/survey.gpkg").string() + " track 2>&1");
  EXPECT_NE(info.find("Geometry: Line String"), std::string::npos) << info;
  const auto count = info.find("Feature Count: ");
  ASSERT_NE(count, std::string::npos) << info;
  EXPECT_GT(std::stoi(info.substr(count + 15)), 0);
}

}  // namespace
}  // namespace sf
