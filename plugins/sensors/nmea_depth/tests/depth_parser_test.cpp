// The echo-sounder parser against hand-checked sentences (docs/nmea-depth.md §2):
// which sentence makes a sounding, units, draft, σ, and every rejection counted.

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "collecting_sink.hpp"
#include "depth_config.hpp"
#include "nmea_depth_parser.hpp"
#include "sf/config_error.hpp"

namespace sf {
namespace {

using test::CollectingSink;

constexpr TimeNs kMs = 1'000'000;
// Inputs have two decimals; a conversion by a foot (0.3048 m) or a fathom leaves
// only double rounding.
constexpr double kTol = 1e-9;

// Real examples (gpsd's NMEA reference): their checksums are the published ones.
constexpr const char* kDbt = "$SDDBT,7.8,f,2.4,M,1.3,F*0D\r\n";
constexpr const char* kDpt = "$INDPT,2.3,0.0*46\r\n";

DepthConfig config_of(const std::string& yaml) {
  return depth_config_from_yaml(YamlNode{YAML::Load(yaml), "sounder.yaml", "params"});
}

struct Sounder {
  explicit Sounder(const std::string& yaml = "") : parser(config_of(yaml)) {}
  void feed(std::string_view line, TimeNs t = 0) {
    parser.feed({reinterpret_cast<const std::uint8_t*>(line.data()), line.size()}, t, sink);
  }
  void sentence(std::string_view body, TimeNs t = 0) { feed(nmea::with_checksum(body), t); }
  NmeaDepthParser parser;
  CollectingSink sink;
};

TEST(DepthParser, DbtGivesTheMetresFieldBelowTheTransducer) {
  Sounder s;
  s.feed(kDbt, 5000 * kMs);
  ASSERT_EQ(s.sink.all<DepthSounding>().size(), 1u);
  EXPECT_NEAR(s.sink.all<DepthSounding>()[0].depth_m, 2.4, kTol);
  EXPECT_FALSE(s.sink.all<DepthSounding>()[0].draft_m.has_value());
  EXPECT_EQ(s.sink.measurements[0].header.t_valid_ns, 5000 * kMs);
  EXPECT_EQ(s.sink.measurements[0].header.t_receive_ns, 5000 * kMs);
}

TEST(DepthParser, DbtWithoutMetresConvertsFeetThenFathoms) {
  Sounder feet;
  feet.sentence("SDDBT,41.30,f,,M,,F");
  ASSERT_EQ(feet.sink.all<DepthSounding>().size(), 1u);
  EXPECT_NEAR(feet.sink.all<DepthSounding>()[0].depth_m, 41.30 * 0.3048, kTol);
  Sounder fathoms;
  fathoms.sentence("SDDBT,,f,,M,6.90,F");
  ASSERT_EQ(fathoms.sink.all<DepthSounding>().size(), 1u);
  EXPECT_NEAR(fathoms.sink.all<DepthSounding>()[0].depth_m, 6.90 * 1.8288, kTol);
}

TEST(DepthParser, DptPositiveOffsetIsTheDraftAndTheRangeBoundsTheDepth) {
  Sounder s;
  s.sentence("SDDPT,12.60,0.50,100");
  ASSERT_EQ(s.sink.all<DepthSounding>().size(), 1u);
  EXPECT_NEAR(s.sink.all<DepthSounding>()[0].depth_m, 12.60, kTol);
  ASSERT_TRUE(s.sink.all<DepthSounding>()[0].draft_m.has_value());
  EXPECT_NEAR(*s.sink.all<DepthSounding>()[0].draft_m, 0.50, kTol);
  s.sentence("SDDPT,120.00,0.50,100");  // deeper than the 100 m range in use
  EXPECT_EQ(s.sink.all<DepthSounding>().size(), 1u);
  EXPECT_EQ(s.sink.rejected["deeper than the range the sounder states"], 1);
}

TEST(DepthParser, DptNegativeOffsetIsTheKeelAndSaysNothingOfTheDraft) {
  Sounder s;
  s.sentence("SDDPT,12.60,-1.20");
  ASSERT_EQ(s.sink.all<DepthSounding>().size(), 1u);
  EXPECT_FALSE(s.sink.all<DepthSounding>()[0].draft_m.has_value());
  Sounder configured("draft_m: 0.8");
  configured.sentence("SDDPT,12.60,-1.20");
  EXPECT_NEAR(*configured.sink.all<DepthSounding>()[0].draft_m, 0.8, kTol);
}

TEST(DepthParser, GpsdDptExampleWithZeroOffset) {
  Sounder s;
  s.feed(kDpt);
  ASSERT_EQ(s.sink.all<DepthSounding>().size(), 1u);
  EXPECT_NEAR(s.sink.all<DepthSounding>()[0].depth_m, 2.3, kTol);
  EXPECT_FALSE(s.sink.all<DepthSounding>()[0].draft_m.has_value());
}

TEST(DepthParser, AutoPrefersDptFromItsFirstSentenceOnSoEachPingCountsOnce) {
  Sounder s;
  s.sentence("SDDBT,41.34,f,12.60,M,6.89,F", 0);
  s.sentence("SDDPT,12.60,0.50", 1 * kMs);  // from here on DPT is the source
  s.sentence("SDDBT,41.34,f,12.60,M,6.89,F", 1000 * kMs);
  s.sentence("SDDPT,12.70,0.50", 1001 * kMs);
  ASSERT_EQ(s.sink.all<DepthSounding>().size(), 3u);  // DBT, DPT, DPT: the second DBT is not a sounding
  EXPECT_EQ(s.parser.source(), DepthSource::dpt);
  EXPECT_NEAR(s.sink.all<DepthSounding>()[2].depth_m, 12.70, kTol);
}

TEST(DepthParser, AutoFallsBackWhenThePreferredSourceFallsSilent) {
  Sounder s;
  s.sentence("SDDPT,12.60,0.50", 0);
  s.sentence("SDDBT,41.34,f,12.60,M,6.89,F", 1000 * kMs);  // DPT chosen: not a sounding
  s.sentence("SDDBT,41.34,f,12.60,M,6.89,F", 6001 * kMs);  // DPT silent for 6 s: DBT takes over
  EXPECT_EQ(s.sink.all<DepthSounding>().size(), 2u);
  EXPECT_EQ(s.parser.source(), DepthSource::dbt);
}

TEST(DepthParser, ConfiguredSourceIgnoresTheOthers) {
  Sounder s("source: DBT");
  s.sentence("SDDPT,12.60,0.50");
  s.sentence("SDDBT,41.34,f,12.60,M,6.89,F");
  EXPECT_EQ(s.sink.all<DepthSounding>().size(), 1u);
  // The DPT still told where the transducer is.
  EXPECT_NEAR(*s.sink.all<DepthSounding>()[0].draft_m, 0.50, kTol);
}

TEST(DepthParser, DbsMinusDbtOfOnePingIsTheDraft) {
  Sounder s("source: DBS");
  s.sentence("SDDBT,41.34,f,12.60,M,6.89,F", 0);
  s.sentence("SDDBS,42.98,f,13.10,M,7.16,F", 100 * kMs);
  ASSERT_EQ(s.sink.all<DepthSounding>().size(), 1u);
  EXPECT_NEAR(*s.sink.all<DepthSounding>()[0].draft_m, 0.50, kTol);
  EXPECT_NEAR(s.sink.all<DepthSounding>()[0].depth_m, 12.60, kTol);  // below the transducer again
}

TEST(DepthParser, DbsWithoutAnyDraftIsRejectedNotGuessed) {
  Sounder s("source: DBS");
  s.sentence("SDDBS,42.98,f,13.10,M,7.16,F");
  EXPECT_TRUE(s.sink.all<DepthSounding>().empty());
  EXPECT_EQ(s.sink.rejected.size(), 1u);
  Sounder configured("source: DBS\ndraft_m: 0.5");
  configured.sentence("SDDBS,42.98,f,13.10,M,7.16,F");
  ASSERT_EQ(configured.sink.all<DepthSounding>().size(), 1u);
  EXPECT_NEAR(configured.sink.all<DepthSounding>()[0].depth_m, 12.60, kTol);
}

TEST(DepthParser, SigmaGrowsWithDepthAsConfigured) {
  Sounder s("sigma_m: 0.03\nsigma_fraction: 0.01");
  s.sentence("SDDPT,40.00,0.50");
  ASSERT_EQ(s.sink.all<DepthSounding>().size(), 1u);
  EXPECT_NEAR(s.sink.all<DepthSounding>()[0].sigma_m, std::sqrt(0.03 * 0.03 + 0.4 * 0.4), kTol);
}

TEST(DepthParser, LatencyMovesTheTimeOfValidityBack) {
  Sounder s("latency_ms: 120");
  s.sentence("SDDPT,12.60,0.50", 1000 * kMs);
  ASSERT_EQ(s.sink.measurements.size(), 1u);
  EXPECT_EQ(s.sink.measurements[0].header.t_valid_ns, 880 * kMs);
}

TEST(DepthParser, NoBottomAndBlankingAreCountedNeverEmitted) {
  Sounder s;
  s.sentence("SDDBT,,f,,M,,F");
  s.sentence("SDDPT,,0.50");
  s.sentence("SDDPT,0.0,0.50");  // many sounders report a lost bottom as 0
  s.sentence("SDDPT,0.2,0.50");  // inside the default 0.3 m blanking distance
  s.sentence("SDMTW,,C");
  EXPECT_TRUE(s.sink.measurements.empty());
  EXPECT_EQ(s.sink.rejected["no water temperature (empty)"], 1);
  EXPECT_EQ(s.sink.rejected["no bottom (empty depth)"], 2);
  EXPECT_EQ(s.sink.rejected["shallower than min_depth_m (no bottom lock, or inside the blanking distance)"], 2);
}

TEST(DepthParser, CorruptInputIsCountedAndTheNextSentenceStillRead) {
  Sounder s;
  s.feed("$SDDBT,7.8,f,2.4,M,1.3,F*0E\r\n");  // checksum off by one
  s.sentence("SDDPT,1x.5,0.5");
  s.sentence("SDDBT,7.8,f,2.4,F,1.3,M");  // letters swapped: not the units the positions say
  s.feed(kDbt);
  EXPECT_EQ(s.sink.all<DepthSounding>().size(), 1u);
  EXPECT_EQ(s.sink.rejected["bad checksum"], 1);
  EXPECT_EQ(s.sink.rejected["malformed depth field"], 1);
  EXPECT_EQ(s.sink.rejected["depth unit letter not where the sentence puts it"], 1);
}

TEST(DepthParser, SentenceSplitAnywhereGivesTheSameSounding) {
  const std::string line = kDbt;
  for (std::size_t cut = 1; cut < line.size(); ++cut) {
    Sounder s;
    s.feed(std::string_view(line).substr(0, cut));
    s.feed(std::string_view(line).substr(cut));
    ASSERT_EQ(s.sink.all<DepthSounding>().size(), 1u) << "cut at " << cut;
    EXPECT_NEAR(s.sink.all<DepthSounding>()[0].depth_m, 2.4, kTol);
  }
}

TEST(DepthParser, WaterTemperatureIsAQuantity) {
  Sounder s;
  s.sentence("SDMTW,15.5,C", 7 * kMs);
  ASSERT_EQ(s.sink.measurements.size(), 1u);
  const auto* q = s.sink.measurements[0].get_if<Quantity>();
  ASSERT_NE(q, nullptr);
  EXPECT_EQ(q->name, "water_temperature");
  EXPECT_EQ(q->unit, "degC");
  ASSERT_EQ(q->values.size(), 1u);
  EXPECT_DOUBLE_EQ(q->values[0], 15.5);
}

TEST(DepthParser, OtherInstrumentsSentencesAreIgnoredSilently) {
  Sounder s;
  s.sentence("GPGGA,123519,4807.038,N,01131.000,E,1,08,0.9,545.4,M,46.9,M,,");
  s.sentence("PGRME,15.0,M,45.0,M,25.0,M");
  EXPECT_TRUE(s.sink.measurements.empty());
  EXPECT_TRUE(s.sink.rejected.empty());
}

TEST(DepthConfig, BadValuesNameTheKey) {
  auto error = [](const std::string& yaml) {
    try {
      config_of(yaml);
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(error("source: DTP").find("did you mean 'DPT'"), std::string::npos);
  EXPECT_NE(error("draft_m: -1").find("draft_m"), std::string::npos);
  EXPECT_NE(error("sigma: 0.1").find("sigma"), std::string::npos);  // unknown key
  EXPECT_EQ(error("source: DBS\ndraft_m: 0.6\nsigma_m: 0.02\nlatency_ms: 50"), "");
}

}  // namespace
}  // namespace sf
