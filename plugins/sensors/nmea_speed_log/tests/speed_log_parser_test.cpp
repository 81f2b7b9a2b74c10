// The speed-log parser against hand-checked sentences (docs/nmea-speed-log.md §2):
// units, which sentence makes a measurement, calibration, σ, every rejection counted.

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "collecting_sink.hpp"
#include "nmea_speed_log_parser.hpp"
#include "sf/config_error.hpp"
#include "speed_log_config.hpp"

namespace sf {
namespace {

using test::CollectingSink;

constexpr TimeNs kMs = 1'000'000;
constexpr double kKnot = 1852.0 / 3600.0;
constexpr double kTol = 1e-12;  // one multiplication of a two-decimal input

struct Log {
  explicit Log(const std::string& yaml = "")
      : parser(speed_log_config_from_yaml(YamlNode{YAML::Load(yaml), "log.yaml", "params"})) {}
  void feed(std::string_view line, TimeNs t = 0) {
    parser.feed({reinterpret_cast<const std::uint8_t*>(line.data()), line.size()}, t, sink);
  }
  void sentence(std::string_view body, TimeNs t = 0) { feed(nmea::with_checksum(body), t); }
  NmeaSpeedLogParser parser;
  CollectingSink sink;
};

TEST(SpeedLogParser, VbwGivesBothWaterComponentsInMetresPerSecond) {
  Log log;
  log.feed("$VWVBW,5.20,-0.30,A,5.40,-0.10,A*46\r\n", 2000 * kMs);
  ASSERT_EQ(log.sink.all<WaterSpeed>().size(), 1u) << log.sink.rejected.size();
  const WaterSpeed w = log.sink.all<WaterSpeed>()[0];
  EXPECT_NEAR(w.forward_mps, 5.20 * kKnot, kTol);
  ASSERT_TRUE(w.starboard_mps.has_value());
  EXPECT_NEAR(*w.starboard_mps, -0.30 * kKnot, kTol);  // to port
  EXPECT_FALSE(w.heading_true_deg.has_value());
  EXPECT_EQ(log.sink.measurements[0].header.t_valid_ns, 2000 * kMs);
}

TEST(SpeedLogParser, VhwGivesTheForwardSpeedAndTheHeading) {
  Log log;
  log.sentence("VWVHW,245.1,T,242.6,M,5.20,N,9.63,K");
  ASSERT_EQ(log.sink.all<WaterSpeed>().size(), 1u);
  EXPECT_NEAR(log.sink.all<WaterSpeed>()[0].forward_mps, 5.20 * kKnot, kTol);
  EXPECT_FALSE(log.sink.all<WaterSpeed>()[0].starboard_mps.has_value());
  EXPECT_DOUBLE_EQ(*log.sink.all<WaterSpeed>()[0].heading_true_deg, 245.1);
  Log kmh;
  kmh.sentence("VWVHW,,T,,M,,N,9.63,K");  // knots missing: the km/h field
  ASSERT_EQ(kmh.sink.all<WaterSpeed>().size(), 1u);
  EXPECT_NEAR(kmh.sink.all<WaterSpeed>()[0].forward_mps, 9.63 / 3.6, kTol);
  EXPECT_FALSE(kmh.sink.all<WaterSpeed>()[0].heading_true_deg.has_value());
}

TEST(SpeedLogParser, AutoPrefersVbwAndFallsBackWhenItFallsSilent) {
  Log log;
  log.sentence("VWVHW,,T,,M,5.20,N,,K", 0);
  log.sentence("VWVBW,5.20,0.10,A,,,V", 1 * kMs);  // VBW from here on
  log.sentence("VWVHW,,T,,M,5.20,N,,K", 1000 * kMs);
  log.sentence("VWVBW,5.30,0.10,A,,,V", 1001 * kMs);
  EXPECT_EQ(log.sink.all<WaterSpeed>().size(), 3u);
  EXPECT_EQ(log.parser.source(), WaterSpeedSource::vbw);
  log.sentence("VWVHW,,T,,M,5.40,N,,K", 7000 * kMs);  // VBW silent for 6 s
  EXPECT_EQ(log.sink.all<WaterSpeed>().size(), 4u);
  EXPECT_EQ(log.parser.source(), WaterSpeedSource::vhw);
}

TEST(SpeedLogParser, CalibrationScalesAndSigmaGrowsWithSpeed) {
  Log log("calibration_factor: 1.04\nsigma_mps: 0.03\nsigma_fraction: 0.01\nlatency_ms: 200");
  log.sentence("VWVBW,6.00,0.00,A,,,V", 1000 * kMs);
  ASSERT_EQ(log.sink.all<WaterSpeed>().size(), 1u);
  const WaterSpeed w = log.sink.all<WaterSpeed>()[0];
  const double speed = 1.04 * 6.0 * kKnot;
  EXPECT_NEAR(w.forward_mps, speed, kTol);
  EXPECT_NEAR(w.sigma_mps, std::hypot(0.03, 0.01 * speed), kTol);
  EXPECT_EQ(log.sink.measurements[0].header.t_valid_ns, 800 * kMs);
}

TEST(SpeedLogParser, InvalidEmptyAndCorruptInputIsCountedNeverEmitted) {
  Log log;
  log.sentence("VWVBW,5.20,0.10,V,,,V");  // the log flags its water speed invalid
  log.sentence("VWVBW,,,A,,,V");
  log.sentence("VWVHW,,T,,M,,N,,K");
  log.sentence("VWVHW,361.0,T,,M,5.2,N,,K");
  log.sentence("VWVBW,5.x,0.10,A,,,V");
  log.sentence("VWVHW,,T,,M,5.2,K,,N");                 // letters swapped: not the units the positions say
  log.feed("$VWVBW,5.20,-0.30,A,5.40,-0.10,A*47\r\n");  // checksum off
  EXPECT_TRUE(log.sink.measurements.empty());
  EXPECT_EQ(log.sink.rejected["water speed flagged invalid (status not A)"], 1);
  EXPECT_EQ(log.sink.rejected["no water speed (empty)"], 2);
  EXPECT_EQ(log.sink.rejected["heading not in [0, 360)"], 1);
  EXPECT_EQ(log.sink.rejected["malformed speed or heading field"], 1);
  EXPECT_EQ(log.sink.rejected["unit letter not where the sentence puts it"], 1);
  EXPECT_EQ(log.sink.rejected["bad checksum"], 1);
}

TEST(SpeedLogParser, ASentenceSplitAnywhereGivesTheSameSpeed) {
  const std::string line = nmea::with_checksum("VWVBW,5.20,-0.30,A,5.40,-0.10,A");
  for (std::size_t cut = 1; cut < line.size(); ++cut) {
    Log log;
    log.feed(std::string_view(line).substr(0, cut));
    log.feed(std::string_view(line).substr(cut));
    ASSERT_EQ(log.sink.all<WaterSpeed>().size(), 1u) << "cut at " << cut;
  }
}

TEST(SpeedLogConfig, BadValuesNameTheKey) {
  auto error = [](const std::string& yaml) {
    try {
      speed_log_config_from_yaml(YamlNode{YAML::Load(yaml), "log.yaml", "params"});
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(error("source: VWB").find("did you mean 'VBW'"), std::string::npos);
  EXPECT_NE(error("calibration_factor: 3").find("calibration_factor"), std::string::npos);
  EXPECT_EQ(error("source: VHW\ncalibration_factor: 0.97\nsigma_mps: 0.1"), "");
}

}  // namespace
}  // namespace sf
