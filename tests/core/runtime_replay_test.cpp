// The runtime end to end in-process: replayed recordings and a live UDP sensor,
// through the real plugins, the queue and the outputs.

#include <gtest/gtest.h>

#include <fstream>
#include <set>
#include <thread>

#include <boost/asio/ip/udp.hpp>
#include <nlohmann/json.hpp>

#include "config/vessel_config.hpp"
#include "json/json_conversion.hpp"
#include "run/runtime.hpp"
#include "sf/nmea.hpp"
#include "sim/nmea_writer.hpp"
#include "sim/survey_simulator.hpp"
#include "temp_dir.hpp"

namespace sf {
namespace {

using namespace std::chrono_literals;

std::vector<std::string> lines_of(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

class RuntimeReplayTest : public ::testing::Test {
 protected:
  void SetUp() override {
    sim::SurveyConfig survey;
    survey.write_dataset = false;
    survey.scenario.start_ns = *utc_to_ns(2026, 6, 15, 9, 0, 0);
    survey.scenario.path.duration_s = 120;
    survey.scenario.seed = 1;
    a_ = sim::write_survey(survey, dir_ / "a");
    survey.scenario.seed = 2;
    survey.scenario.gps.rate_hz = 1.0;  // a second, slower receiver
    survey.corrupt_fraction = 0.05;
    b_ = sim::write_survey(survey, dir_ / "b");
  }

  std::string vessel(const std::string& extra_outputs = "") const {
    return R"(vessel: test-boat
sensors:
  - name: gps_a
    plugin: topcon_gps
    transport: {type: replay, file: a/gps_main.nmea, chunk_bytes: 100}
    mounting: {lever_arm_m: [0, 0, -1.2]}
  - name: gps_b
    plugin: topcon_gps
    transport: {type: replay, file: b/gps_main.nmea, chunk_bytes: 333}
    mounting: {lever_arm_m: [0, 0, -1.2]}
filters:
  - {name: kf, plugin: linear_kf, inputs: [gps_a, gps_b]}
  - {name: kf_a, plugin: linear_kf, inputs: [gps_a]}
outputs:
  files:
    - {type: csv, path: out/state.csv}
    - {type: jsonl, content: measurements, path: out/measurements.jsonl}
  truth: {file: a/truth.csv}
)" + extra_outputs;
  }

  RunSummary run(const std::string& yaml) {
    const auto file = dir_.write("boat.yaml", yaml);
    Runtime runtime(load_vessel_config(file));
    return runtime.run();
  }

  test::TempDir dir_;
  sim::SurveyFiles a_, b_;
};

TEST_F(RuntimeReplayTest, TwoReceiversMergeInTimeOrderIntoTwoFilters) {
  const RunSummary s = run(vessel());
  // Each epoch gives a GGA (a fix) and an RMC (a velocity; GST only sets the fix's
  // covariance); corrupted sentences are counted, not passed on, so each one costs
  // at most one measurement (a corrupted GST costs none: the fix still comes).
  const std::uint64_t max_a = 2 * a_.gps_epochs, max_b = 2 * b_.gps_epochs;
  ASSERT_EQ(s.sensors.size(), 2u);
  EXPECT_EQ(s.sensors[0].counters.messages, max_a - a_.corrupted_sentences);
  EXPECT_LE(s.sensors[1].counters.messages, max_b);
  EXPECT_GE(s.sensors[1].counters.messages, max_b - b_.corrupted_sentences);
  EXPECT_EQ(s.sensors[1].counters.parse_errors, b_.corrupted_sentences);
  EXPECT_GT(b_.corrupted_sentences, 0u);
  EXPECT_EQ(s.measurements_in, s.sensors[0].counters.messages + s.sensors[1].counters.messages);
  EXPECT_EQ(s.queue.late + s.queue.overflow + s.queue.forced, 0u);

  // The measurements left the queue in time order, across both sensors.
  const auto measurements = lines_of(dir_ / "out/measurements.jsonl");
  ASSERT_EQ(measurements.size(), s.measurements_in);
  TimeNs previous = 0;
  std::set<std::string> sensors;
  for (const auto& line : measurements) {
    const auto j = nlohmann::json::parse(line);
    const TimeNs t = j["t_valid_ns"];
    EXPECT_GE(t, previous);
    previous = t;
    sensors.insert(j["sensor"]);
  }
  EXPECT_EQ(sensors.size(), 2u);

  // One state per fix: kf sees both receivers' fixes, kf_a only gps_a's.
  const auto states = lines_of(dir_ / "out/state.csv");
  ASSERT_EQ(states.size(), 1 + s.states_out);
  ASSERT_EQ(s.filters.size(), 2u);
  EXPECT_EQ(s.filters[1].states_out, s.sensor_errors.at("gps_a").count);  // one per gps_a fix
  EXPECT_EQ(s.filters[0].states_out + s.filters[1].states_out, s.states_out);
  EXPECT_GT(s.filters[0].states_out, s.filters[1].states_out);

  // Fusion beats either raw receiver against the truth.
  const double fused = s.filter_errors.at("kf").horizontal_rms_m();
  EXPECT_LT(fused, s.sensor_errors.at("gps_a").horizontal_rms_m());
  EXPECT_LT(fused, s.sensor_errors.at("gps_b").horizontal_rms_m());
}

TEST_F(RuntimeReplayTest, AStateFileOfOneFilterIsDecimatedByDataTimeAndReadsBack) {
  std::string yaml = vessel();
  const std::string csv_line = "    - {type: csv, path: out/state.csv}\n";
  yaml.replace(yaml.find(csv_line), csv_line.size(),
               csv_line + "    - {type: jsonl, content: states, filter: kf_a, rate_hz: 0.5, path: out/kf_a.jsonl}\n");
  const RunSummary s = run(yaml);
  const auto lines = lines_of(dir_ / "out/kf_a.jsonl");
  ASSERT_FALSE(lines.empty());
  constexpr TimeNs kPeriodNs = 2 * kNsPerSecond;
  TimeNs first = 0, previous = 0;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const auto j = nlohmann::json::parse(lines[i]);
    EXPECT_EQ(j["filter"], "kf_a");
    // Read back, the state writes the same JSON (its filter name aside, which the
    // reader leaves to the caller).
    FusedState back = fused_state_from_json(j);
    back.filter = "kf_a";
    EXPECT_EQ(to_json(back).dump(), j.dump());
    const TimeNs t = j["t_ns"];
    if (i == 0) first = t;
    // At most one state per period of data time (the decimator allows 0.1 % early).
    if (i > 0) {
      EXPECT_GE(t - previous, kPeriodNs - kPeriodNs / 1000);
    }
    previous = t;
  }
  // And no fewer: kf_a's states come at the GPS rate, far above 0.5 Hz, so every
  // period holds one.
  const double span_s = ns_to_seconds(previous - first);
  EXPECT_GE(static_cast<double>(lines.size()), span_s / 2.0);
  EXPECT_LE(static_cast<double>(lines.size()), span_s / 2.0 + 1.0);
  EXPECT_GT(s.filters[1].states_out, 4 * lines.size());
}

TEST_F(RuntimeReplayTest, ReplayIsDeterministic) {
  run(vessel());
  const auto first = lines_of(dir_ / "out/state.csv");
  run(vessel());
  const auto second = lines_of(dir_ / "out/state.csv");
  ASSERT_GT(first.size(), 100u);
  EXPECT_EQ(first, second);
}

TEST_F(RuntimeReplayTest, ALiveUdpSensorIsFusedAndDrainedOnStop) {
  const auto file = dir_.write("live.yaml", R"(vessel: live-boat
queue: {reorder_window_ms: 20}
sensors:
  - name: gps
    plugin: topcon_gps
    transport: {type: udp, bind: 127.0.0.1, port: 47311}
filters:
  - {name: kf, plugin: linear_kf, inputs: [gps]}
outputs:
  files: [{type: csv, path: out/live.csv}]
)");
  Runtime runtime(load_vessel_config(file));
  RunSummary summary;
  std::thread run([&] { summary = runtime.run(); });
  std::this_thread::sleep_for(300ms);  // the socket binds when run() starts

  boost::asio::io_context io;
  boost::asio::ip::udp::socket sender(io, {boost::asio::ip::make_address("127.0.0.1"), 0});
  const boost::asio::ip::udp::endpoint target(boost::asio::ip::make_address("127.0.0.1"), 47311);
  const int epochs = 20;
  for (int i = 0; i < epochs; ++i) {
    sim::GpsEpoch e;
    e.t_ns = *utc_to_ns(2026, 6, 15, 9, 0, 0) + i * 200'000'000LL;
    e.lat_deg = 46.49 + 1e-6 * i;
    e.lon_deg = 6.62;
    e.height_msl_m = 372;
    sender.send_to(boost::asio::buffer(sim::rmc_sentence(e) + sim::gga_sentence(e)), target);
    std::this_thread::sleep_for(5ms);
  }
  std::this_thread::sleep_for(200ms);
  runtime.stop();
  run.join();
  EXPECT_EQ(summary.sensors.at(0).counters.messages, 2u * epochs);
  EXPECT_EQ(summary.measurements_in, 2u * epochs);
  EXPECT_EQ(summary.states_out, static_cast<std::uint64_t>(epochs));
  EXPECT_EQ(lines_of(dir_ / "out/live.csv").size(), 1u + epochs);
}

}  // namespace
}  // namespace sf

namespace sf {
namespace {

TEST(FilterParameters, ATimeParameterOutOfRangeStopsStartUpAtItsLine) {
  // Given a GPS/INS EKF whose alignment window would overflow a nanosecond count,
  test::TempDir dir;
  dir.write("gps.nmea", "");
  const auto file = dir.write("boat.yaml", R"(vessel: x
sensors:
  - {name: gps, plugin: topcon_gps, transport: {type: replay, file: gps.nmea}}
  - {name: imu, plugin: microstrain_gx2, transport: {type: replay, file: gps.nmea}}
filters:
  - name: ekf
    plugin: gps_ins_ekf
    inputs: [imu, gps]
    params:
      alignment_s: 1e300
)");
  // when the runtime is built, then start-up stops with the file, line and column.
  try {
    Runtime runtime(load_vessel_config(file));
    FAIL() << "accepted alignment_s: 1e300";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("boat.yaml:10:20:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("must be in (0, 3600] s"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace sf
