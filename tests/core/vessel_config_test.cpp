// Every class of vessel-file error stops start-up with file:line:col.

#include <gtest/gtest.h>

#include "config/vessel_config.hpp"
#include "run/runtime.hpp"
#include "temp_dir.hpp"

namespace sf {
namespace {

class VesselConfigTest : public ::testing::Test {
 protected:
  VesselConfigTest() { dir_.write("gps.nmea", ""); }

  // Loads the text as a vessel file; returns the error message ("" if none).
  std::string error_of(const std::string& yaml) {
    const auto file = dir_.write("boat.yaml", yaml);
    try {
      Runtime runtime(load_vessel_config(file));
    } catch (const ConfigError& e) {
      const std::string what = e.what();
      const std::string prefix = file.string() + ":";
      EXPECT_EQ(what.rfind(prefix, 0), 0u) << what;
      return what.substr(prefix.size());
    }
    return "";
  }

  test::TempDir dir_;
};

constexpr const char* kValid = R"(vessel: test-boat
sensors:
  - name: gps_main
    plugin: topcon_gps
    transport: {type: replay, file: gps.nmea}
filters:
  - {name: kf, plugin: linear_kf, inputs: [gps_main]}
)";

TEST_F(VesselConfigTest, AValidFileLoads) {
  EXPECT_EQ(error_of(kValid), "");
  const auto v = load_vessel_config(dir_ / "boat.yaml");
  EXPECT_EQ(v.vessel, "test-boat");
  ASSERT_EQ(v.sensors.size(), 1u);
  EXPECT_EQ(v.sensors[0].transport.type, TransportConfig::Type::replay);
  EXPECT_EQ(v.sensors[0].transport.file, dir_ / "gps.nmea");  // relative to the vessel file
  EXPECT_EQ(v.queue.reorder_window_ms, 100.0);
}

TEST(ShippedVesselFiles, TheCommentedExampleIsValidAndSetsEveryKey) {
  const auto file = std::filesystem::path(SF_TEST_SOURCE_DIR) / "config/example-vessel.yaml";
  const VesselConfig v = load_vessel_config(file);
  EXPECT_EQ(v.vessel, "example-boat");
  ASSERT_EQ(v.dds.size(), 2u);
  EXPECT_EQ(v.dds[0].topics.size(), 12u);
  EXPECT_EQ(v.dds[0].topics[5].type, DdsTopicType::water_speed);
  EXPECT_EQ(v.dds[1].profile, DdsLinkConfig::Profile::shore);
  ASSERT_EQ(v.files.size(), 4u);
  EXPECT_EQ(v.files[2].filter, "ekf");
  EXPECT_EQ(v.files[2].rate_hz, 10.0);
  EXPECT_EQ(v.sensors.size(), 6u);  // GPS, IMU, compass, sonde, sounder, speed log
  ASSERT_TRUE(v.survey);
  EXPECT_EQ(v.survey->filter, "ekf");
  EXPECT_EQ(v.filters.size(), 2u);
  EXPECT_EQ(v.sensors.at(0).transport.type, TransportConfig::Type::serial);
  EXPECT_EQ(v.sensors.at(0).mounting.lever_arm_b_m, Eigen::Vector3d(0, 0, -1.2));
  EXPECT_NO_THROW(Runtime runtime(v));  // every plugin accepts its documented params
}

TEST_F(VesselConfigTest, SyntaxError) {
  EXPECT_EQ(error_of("vessel: boat\nsensors: [\n  - a: b\n"), "3:3: illegal block entry");
}

TEST_F(VesselConfigTest, UnknownKeyWithHint) {
  EXPECT_EQ(error_of(R"(vessel: b
sensors:
  - name: gps_main
    plugin: topcon_gps
    transport: {type: replay, file: gps.nmea}
    mounting: {lever_arm: [0, 0, 1]}
)"),
            "6:16: sensors[0].mounting: unknown key 'lever_arm' (did you mean 'lever_arm_m'?)");
}

TEST_F(VesselConfigTest, WrongType) {
  EXPECT_EQ(error_of(R"(vessel: b
queue: {reorder_window_ms: soon}
sensors:
  - name: gps_main
    plugin: topcon_gps
    transport: {type: replay, file: gps.nmea}
)"),
            "2:28: queue.reorder_window_ms: expected a finite number, got 'soon'");
}

TEST_F(VesselConfigTest, AMisspeltRequiredKeyIsReportedAsTheTypo) {
  EXPECT_EQ(error_of(R"(vessel: b
sensors:
  - name: gps_main
    plugin: topcon_gps
    transprot: {type: udp, port: 10110}
)"),
            "5:5: sensors[0]: unknown key 'transprot' (did you mean 'transport'?)");
}

TEST_F(VesselConfigTest, MissingField) {
  EXPECT_EQ(error_of(R"(vessel: b
sensors:
  - name: gps_main
    transport: {type: replay, file: gps.nmea}
)"),
            "3:5: sensors[0]: missing required key 'plugin'");
}

TEST_F(VesselConfigTest, UnknownTransportType) {
  EXPECT_EQ(error_of(R"(vessel: b
sensors:
  - name: gps_main
    plugin: topcon_gps
    transport: {type: serail, device: /dev/ttyUSB0, baud: 9600}
)"),
            "5:23: sensors[0].transport.type: unknown value 'serail' (did you mean 'serial'?)");
}

TEST_F(VesselConfigTest, FilterInputThatNamesNoSensor) {
  EXPECT_EQ(error_of(R"(vessel: b
sensors:
  - name: gps_main
    plugin: topcon_gps
    transport: {type: replay, file: gps.nmea}
filters:
  - {name: kf, plugin: linear_kf, inputs: [gps_mian]}
)"),
            "7:44: filters[0].inputs[0]: filter input 'gps_mian' names no sensor (did you mean 'gps_main'?)");
}

TEST_F(VesselConfigTest, DuplicateSensorName) {
  EXPECT_EQ(error_of(R"(vessel: b
sensors:
  - {name: gps, plugin: topcon_gps, transport: {type: replay, file: gps.nmea}}
  - {name: gps, plugin: topcon_gps, transport: {type: replay, file: gps.nmea}}
)"),
            "4:12: sensors[1].name: duplicate sensor name 'gps'");
}

TEST_F(VesselConfigTest, StateFileSelectionAppliesToStatesAndNamesAFilter) {
  const std::string head = std::string(kValid) + "outputs:\n  files:\n";
  EXPECT_EQ(error_of(head + "    - {type: jsonl, content: states, filter: ekf, path: s.jsonl}\n"),
            "10:46: outputs.files[0].filter: names no filter of this vessel");
  EXPECT_EQ(error_of(head + "    - {type: jsonl, content: measurements, rate_hz: 5, path: m.jsonl}\n"),
            "10:53: outputs.files[0].rate_hz: applies to content: states only");
  EXPECT_EQ(error_of(head + "    - {type: csv, rate_hz: 0, path: s.csv}\n"),
            "10:28: outputs.files[0].rate_hz: must be greater than 0");
  EXPECT_EQ(error_of(head + "    - {type: jsonl, content: states, filter: kf, rate_hz: 10, path: s.jsonl}\n"), "");
}

TEST_F(VesselConfigTest, TheLinearKfsOldGateKeysNameTheirNewSpelling) {
  const std::string head = R"(vessel: b
sensors:
  - {name: gps, plugin: topcon_gps, transport: {type: replay, file: gps.nmea}}
filters:
  - name: kf
    plugin: linear_kf
    inputs: [gps]
    params:
)";
  EXPECT_EQ(error_of(head + "      gate_probability: 0.99\n"),
            "9:25: filters[0].params.gate_probability: renamed: `gates: {gps_position: …, "
            "gps_velocity: …, heading: …}`, as the GPS/INS EKF's");
  EXPECT_EQ(error_of(head + "      reset_after_s: 5\n"),
            "9:22: filters[0].params.reset_after_s: renamed: `gps_reset_after_s`");
  EXPECT_EQ(error_of(head + "      gates: {gps_position: 0.99, gps_velocity: 0, heading: 0.999}\n"
                            "      gps_reset_after_s: 5\n"),
            "");
}

TEST_F(VesselConfigTest, MissingReplayFile) {
  EXPECT_EQ(error_of(R"(vessel: b
sensors:
  - {name: gps, plugin: topcon_gps, transport: {type: replay, file: nope.nmea}}
)"),
            "3:69: sensors[0].transport.file: replay file '" + (dir_ / "nope.nmea").string() + "' does not exist");
}

TEST_F(VesselConfigTest, UnknownPlugin) {
  const std::string e = error_of(R"(vessel: b
sensors:
  - {name: gps, plugin: topcon_gsp, transport: {type: replay, file: gps.nmea}}
)");
  EXPECT_EQ(e.rfind("3:25: topcon_gsp.so: plugin not found; looked for:", 0), 0u) << e;
}

TEST_F(VesselConfigTest, PluginRejectsItsParams) {
  EXPECT_EQ(error_of(R"(vessel: b
sensors:
  - name: gps
    plugin: topcon_gps
    transport: {type: replay, file: gps.nmea}
    params:
      uere_m: {gps: 3.0, rtk_fxed: 0.02}
)"),
            "7:26: sensors[0].params.uere_m: unknown key 'rtk_fxed' (did you mean 'rtk_fixed'?)");
}

TEST_F(VesselConfigTest, FilterPluginNamedAsSensor) {
  const std::string e = error_of(R"(vessel: b
sensors:
  - {name: gps, plugin: linear_kf, transport: {type: replay, file: gps.nmea}}
)");
  EXPECT_NE(e.find("'linear_kf' is a filter plugin, not a sensor plugin"), std::string::npos) << e;
}

}  // namespace
}  // namespace sf
