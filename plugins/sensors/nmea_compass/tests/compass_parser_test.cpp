// The compass parser against hand-checked lines (docs/compass.md §3–§5 examples;
// the HMR3000 manual's §3.12 examples for the status letters).

#include <gtest/gtest.h>

#include <string>

#include "compass_config.hpp"
#include "deviation_table.hpp"
#include "nmea_compass_parser.hpp"
#include "recording_context.hpp"
#include "sf/config_error.hpp"
#include "sf/nmea.hpp"

namespace sf {
namespace {

using test::bytes_of;
using test::RecordingContext;

// Expected values are sums of one-decimal inputs: only rounding of doubles remains.
constexpr double kTolDeg = 1e-9;
constexpr TimeNs kMs = 1'000'000;

constexpr const char* kHcHdg = "$HCHDG,271.1,10.7,E,12.2,W*52\r\n";
constexpr const char* kSdHdg = "$SDHDG,234.6,,,1.3,E*34\r\n";
constexpr const char* kGpHdt = "$GPHDT,274.07,T*03\r\n";
constexpr const char* kHcHdt = "$HCHDT,86.2,T*15\r\n";
constexpr const char* kHcXdr = "$HCXDR,A,171,D,PITCH,A,-37,D,ROLL,G,367,,MAGX,G,2420,,MAGY,G,-8984,,MAGZ*41\r\n";
constexpr const char* kHpr = "$PTNTHPR,85.9,N,-0.9,N,0.8,N*2C\r\n";
constexpr const char* kOs5000 = "$C320.5P0.2R-18.3T19.0*3C\r\n";

CompassConfig config_of(const std::string& yaml) {
  return compass_config_from_yaml(YamlNode{YAML::Load(yaml), "compass.yaml", "params"});
}

// Runs `f` and returns the ConfigError's what(), or "" if nothing was thrown.
template <class F>
std::string config_error_of(F f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

struct Compass {
  explicit Compass(const std::string& yaml = "") : parser(config_of(yaml)) {}
  void feed(std::string_view line, TimeNs t_receive_ns = 0) { parser.feed(bytes_of(line), t_receive_ns, ctx); }
  std::vector<Attitude> attitudes() const { return ctx.all<Attitude>(); }
  int log_lines_containing(std::string_view word) const {
    int n = 0;
    for (const auto& line : ctx.log_.lines) n += line.find(word) != std::string::npos;
    return n;
  }
  NmeaCompassParser parser;
  RecordingContext ctx;
};

TEST(NmeaCompass, HdgAppliesItsDeviationAndVariation) {
  Compass run;
  run.feed(kHcHdg);
  const auto a = run.attitudes();
  ASSERT_EQ(a.size(), 1u);
  // 271.1 + 10.7 E (deviation) − 12.2 W (variation) = 269.6 true.
  EXPECT_NEAR(a[0].heading_true_deg, 269.6, kTolDeg);
  EXPECT_FALSE(a[0].pitch_deg);
  EXPECT_FALSE(a[0].roll_deg);
  EXPECT_EQ(a[0].sigma_heading_deg, 1.0);
  EXPECT_EQ(run.ctx.error_count(), 0);
  EXPECT_EQ(run.log_lines_containing("declination"), 0);  // the sentence gave a variation
}

TEST(NmeaCompass, HdgWithEmptyDeviationUsesItsVariation) {
  Compass run;
  run.feed(kSdHdg);
  ASSERT_EQ(run.attitudes().size(), 1u);
  EXPECT_NEAR(run.attitudes()[0].heading_true_deg, 234.6 + 1.3, kTolDeg);
  EXPECT_EQ(run.ctx.error_count(), 0);
}

TEST(NmeaCompass, YamlDeclinationWinsOverTheSentencesVariation) {
  Compass run("declination_deg: -3.0");
  run.feed(kHcHdg);
  ASSERT_EQ(run.attitudes().size(), 1u);
  EXPECT_NEAR(run.attitudes()[0].heading_true_deg, 271.1 + 10.7 - 3.0, kTolDeg);
}

TEST(NmeaCompass, HdtIsTrueAlreadyNeitherDeclinationNorTableApply) {
  Compass run("declination_deg: 5.0\ndeviation_table: [[0, 2.0], [180, 2.0]]");
  run.feed(kGpHdt);
  run.feed(kHcHdt);
  const auto a = run.attitudes();
  ASSERT_EQ(a.size(), 2u);
  EXPECT_NEAR(a[0].heading_true_deg, 274.07, kTolDeg);
  EXPECT_NEAR(a[1].heading_true_deg, 86.2, kTolDeg);
  EXPECT_EQ(run.log_lines_containing("declination"), 0);
}

TEST(NmeaCompass, HdmUsesDeclinationOrWarnsOnceWithout) {
  Compass with("declination_deg: 2.5");
  with.feed(nmea::with_checksum("HCHDM,100.0,M"));
  ASSERT_EQ(with.attitudes().size(), 1u);
  EXPECT_NEAR(with.attitudes()[0].heading_true_deg, 102.5, kTolDeg);
  EXPECT_EQ(with.log_lines_containing("declination"), 0);

  Compass without;
  without.feed(nmea::with_checksum("HCHDM,100.0,M"));
  without.feed(nmea::with_checksum("HCHDM,101.0,M"));
  ASSERT_EQ(without.attitudes().size(), 2u);
  EXPECT_NEAR(without.attitudes()[0].heading_true_deg, 100.0, kTolDeg);
  EXPECT_EQ(without.log_lines_containing("declination"), 1);
}

TEST(NmeaCompass, TrueHeadingWrapsIntoZeroTo360) {
  Compass east("declination_deg: 0.5");
  east.feed(nmea::with_checksum("HCHDM,359.9,M"));
  Compass west("declination_deg: -10.0");
  west.feed(nmea::with_checksum("HCHDM,5.0,M"));
  west.feed(nmea::with_checksum("HCHDM,10.0,M"));
  ASSERT_EQ(east.attitudes().size(), 1u);
  ASSERT_EQ(west.attitudes().size(), 2u);
  EXPECT_NEAR(east.attitudes()[0].heading_true_deg, 0.4, 1e-9);
  EXPECT_NEAR(west.attitudes()[0].heading_true_deg, 355.0, kTolDeg);
  EXPECT_GE(west.attitudes()[1].heading_true_deg, 0.0);
  EXPECT_LT(west.attitudes()[1].heading_true_deg, 360.0);
  EXPECT_NEAR(west.attitudes()[1].heading_true_deg, 0.0, kTolDeg);
  // 360 − 1e-14 rounds to 360.0 in a double: still reported as 0.
  EXPECT_EQ(wrap_360_deg(-1e-14), 0.0);
  EXPECT_NEAR(wrap_360_deg(-725.0), 355.0, kTolDeg);
}

TEST(NmeaCompass, DeviationTableInterpolatesLinearlyAcross360) {
  const DeviationTable table({{90, -2.0}, {0, 2.0}, {270, 3.0}, {180, 1.0}});  // any order
  EXPECT_NEAR(table.correction_deg(0.0), 2.0, kTolDeg);
  EXPECT_NEAR(table.correction_deg(45.0), 0.0, kTolDeg);
  EXPECT_NEAR(table.correction_deg(135.0), -0.5, kTolDeg);
  EXPECT_NEAR(table.correction_deg(315.0), 2.5, kTolDeg);  // 270 → 360 (= 0)
  EXPECT_NEAR(table.correction_deg(350.0), 3.0 - 80.0 / 90.0, kTolDeg);
  EXPECT_NEAR(table.correction_deg(-10.0), 3.0 - 80.0 / 90.0, kTolDeg);  // wrapped

  // No entry at 0: the segment from 350 to 10 runs through north.
  const DeviationTable gap({{10, 1.0}, {350, -1.0}});
  EXPECT_NEAR(gap.correction_deg(0.0), 0.0, kTolDeg);
  EXPECT_NEAR(gap.correction_deg(5.0), 0.5, kTolDeg);
  EXPECT_NEAR(gap.correction_deg(355.0), -0.5, kTolDeg);
  EXPECT_NEAR(gap.correction_deg(180.0), 0.0, kTolDeg);  // between 10 and 350

  EXPECT_EQ(DeviationTable({{123, 4.5}}).correction_deg(300.0), 4.5);
  EXPECT_EQ(DeviationTable().correction_deg(300.0), 0.0);
}

TEST(NmeaCompass, DeviationTableAppliesToMagneticHeadingsButHdgsOwnFieldWins) {
  const std::string yaml = "declination_deg: 0\ndeviation_table: [[10, 1.0], [350, -1.0]]";
  Compass hdm(yaml);
  hdm.feed(nmea::with_checksum("HCHDM,5.0,M"));
  ASSERT_EQ(hdm.attitudes().size(), 1u);
  EXPECT_NEAR(hdm.attitudes()[0].heading_true_deg, 5.5, kTolDeg);

  Compass hdg(yaml);
  hdg.feed(nmea::with_checksum("HCHDG,5.0,,,,"));      // no deviation field: the table
  hdg.feed(nmea::with_checksum("HCHDG,5.0,2.0,W,,"));  // its own deviation: not the table
  ASSERT_EQ(hdg.attitudes().size(), 2u);
  EXPECT_NEAR(hdg.attitudes()[0].heading_true_deg, 5.5, kTolDeg);
  EXPECT_NEAR(hdg.attitudes()[1].heading_true_deg, 3.0, kTolDeg);
}

TEST(NmeaCompass, AutoTakesTheFirstHeadingTypeAndIgnoresTheOthers) {
  Compass run;
  for (int epoch = 0; epoch < 3; ++epoch) {
    const double h = 10.0 * epoch;
    run.feed(nmea::with_checksum("HCHDT,,T"));  // HMR3000 without variation: carries nothing
    run.feed(nmea::with_checksum("HCHDG," + std::to_string(h) + ",,,1.0,E"));
    run.feed(nmea::with_checksum("HCHDT,200.0,T"));
    run.feed(nmea::with_checksum("HCHDM,300.0,M"));
  }
  EXPECT_EQ(run.parser.heading_source(), HeadingSource::hdg);
  const auto a = run.attitudes();
  ASSERT_EQ(a.size(), 3u);  // one per epoch, not three
  for (int epoch = 0; epoch < 3; ++epoch) EXPECT_NEAR(a[epoch].heading_true_deg, 10.0 * epoch + 1.0, 1e-6);
  EXPECT_EQ(run.log_lines_containing("heading from HDG"), 1);
  EXPECT_EQ(run.ctx.error_count(), 0);
}

TEST(NmeaCompass, ExplicitHeadingFromSelectsThatType) {
  Compass run("heading_from: HDM\ndeclination_deg: 0");
  run.feed(kHcHdg);
  run.feed(nmea::with_checksum("HCHDM,42.0,M"));
  run.feed(kHcHdt);
  ASSERT_EQ(run.attitudes().size(), 1u);
  EXPECT_NEAR(run.attitudes()[0].heading_true_deg, 42.0, kTolDeg);
  EXPECT_EQ(run.log_lines_containing("heading from"), 0);  // configured, not chosen
}

TEST(NmeaCompass, XdrPitchRollAttachToTheNextHeadingWithinHalfASecond) {
  Compass run("heading_from: HDT");
  run.feed(kHcXdr, 1000 * kMs);
  run.feed(kHcHdt, 1300 * kMs);
  run.feed(kHcHdt, 1400 * kMs);  // the XDR was used already
  run.feed(kHcXdr, 2000 * kMs);
  run.feed(kHcHdt, 2500 * kMs);  // exactly 0.5 s: still attached
  run.feed(kHcXdr, 3000 * kMs);
  run.feed(kHcHdt, 3501 * kMs);  // 0.501 s: too old
  const auto a = run.attitudes();
  ASSERT_EQ(a.size(), 4u);
  ASSERT_TRUE(a[0].pitch_deg && a[0].roll_deg);
  EXPECT_NEAR(*a[0].pitch_deg, 171.0, kTolDeg);
  EXPECT_NEAR(*a[0].roll_deg, -37.0, kTolDeg);
  EXPECT_EQ(a[0].sigma_roll_pitch_deg, 1.0);
  EXPECT_FALSE(a[1].pitch_deg);
  EXPECT_FALSE(a[1].roll_deg);
  EXPECT_TRUE(a[2].pitch_deg && a[2].roll_deg);
  EXPECT_FALSE(a[3].pitch_deg);
  EXPECT_FALSE(a[3].roll_deg);
  EXPECT_EQ(run.ctx.error_count(), 0);  // MAGX/MAGY/MAGZ (type G) are skipped quietly
}

TEST(NmeaCompass, XdrPitchThatIsNotAnAngleIsCounted) {
  Compass run("heading_from: HDT");
  run.feed(nmea::with_checksum("HCXDR,G,12.0,,PITCH,A,-1.0,D,ROLL"), 0);
  run.feed(nmea::with_checksum("HCXDR,A,12.0,D,PITCH,A,x1,D,ROLL"), 0);
  run.feed(nmea::with_checksum("HCXDR,A,12.0,D,PITCH,A"), 0);
  run.feed(kHcHdt, 100 * kMs);
  EXPECT_EQ(run.ctx.errors["XDR pitch or roll that is not an angle in degrees"], 1);
  EXPECT_EQ(run.ctx.errors["XDR with a malformed pitch or roll"], 1);
  EXPECT_EQ(run.ctx.errors["XDR with an incomplete quadruplet"], 1);
  ASSERT_EQ(run.attitudes().size(), 1u);
  EXPECT_FALSE(run.attitudes()[0].pitch_deg);  // nothing from the bad sentences
  EXPECT_FALSE(run.attitudes()[0].roll_deg);
}

TEST(NmeaCompass, PtnthprGivesHeadingPitchAndRoll) {
  Compass run("declination_deg: 1.0\nsigma_roll_pitch_deg: 0.3");
  run.feed(kHpr);
  const auto a = run.attitudes();
  ASSERT_EQ(a.size(), 1u);
  EXPECT_NEAR(a[0].heading_true_deg, 86.9, kTolDeg);
  ASSERT_TRUE(a[0].pitch_deg && a[0].roll_deg);
  EXPECT_NEAR(*a[0].pitch_deg, -0.9, kTolDeg);
  EXPECT_NEAR(*a[0].roll_deg, 0.8, kTolDeg);
  EXPECT_EQ(a[0].sigma_roll_pitch_deg, 0.3);
  EXPECT_EQ(run.parser.heading_source(), HeadingSource::ptnthpr);
}

TEST(NmeaCompass, PtnthprAlarmsAreCountedAndSkipped) {
  Compass run("declination_deg: 0");
  run.feed("$PTNTHPR,,N,-1.5,N,,P*03\r\n");                     // roll high alarm (HMR3000 manual §3.12)
  run.feed("$PTNTHPR,,P,0.3,N,0.1,N*06\r\n");                   // magnetometer high alarm
  run.feed(nmea::with_checksum("PTNTHPR,85.0,L,0.3,N,0.1,N"));  // low alarm, heading sent anyway
  run.feed(kHpr);
  EXPECT_EQ(run.ctx.errors["PTNTHPR alarm"], 3);
  EXPECT_EQ(run.ctx.error_count(), 3);
  ASSERT_EQ(run.attitudes().size(), 1u);
  EXPECT_NEAR(run.attitudes()[0].heading_true_deg, 85.9, kTolDeg);
}

TEST(NmeaCompass, PtnthprWarningsStillEmitAreNotErrorsAndLogOnce) {
  // Decision (see on_ptnthpr): a warning is a disturbed but working compass, so the
  // heading is used and no parse error is counted; one warning goes to the log.
  Compass run("declination_deg: 0");
  run.feed("$PTNTHPR,72.9,N,-1.6,N,-29.6,O*33\r\n");               // roll high warning (manual §3.12)
  run.feed(nmea::with_checksum("PTNTHPR,73.0,M,-1.6,N,-29.6,N"));  // magnetic low warning
  const auto a = run.attitudes();
  ASSERT_EQ(a.size(), 2u);
  EXPECT_NEAR(a[0].heading_true_deg, 72.9, kTolDeg);
  ASSERT_TRUE(a[0].roll_deg);
  EXPECT_NEAR(*a[0].roll_deg, -29.6, kTolDeg);
  EXPECT_EQ(run.ctx.error_count(), 0);
  EXPECT_EQ(run.log_lines_containing("PTNTHPR status warning"), 1);
}

TEST(NmeaCompass, Os5000LineIsReadByTag) {
  Compass run("declination_deg: 2.0");
  run.feed(kOs5000);
  // The manual's full-format example, and tags in another order with a depth tag.
  run.feed(nmea::with_checksum("C212.4P2.5R-14.0T28.4Mx107977.90My-79422.00Mz173.27Ax0.045Ay-0.245Az0.977"));
  run.feed(nmea::with_checksum("C10.0T21.1D21.01R-1.5P3.0"));
  const auto a = run.attitudes();
  ASSERT_EQ(a.size(), 3u);
  EXPECT_NEAR(a[0].heading_true_deg, 322.5, kTolDeg);
  ASSERT_TRUE(a[0].pitch_deg && a[0].roll_deg);
  EXPECT_NEAR(*a[0].pitch_deg, 0.2, kTolDeg);
  EXPECT_NEAR(*a[0].roll_deg, -18.3, kTolDeg);
  EXPECT_NEAR(a[1].heading_true_deg, 214.4, kTolDeg);
  EXPECT_NEAR(*a[1].pitch_deg, 2.5, kTolDeg);
  EXPECT_NEAR(*a[1].roll_deg, -14.0, kTolDeg);
  EXPECT_NEAR(a[2].heading_true_deg, 12.0, kTolDeg);
  EXPECT_NEAR(*a[2].pitch_deg, 3.0, kTolDeg);
  EXPECT_NEAR(*a[2].roll_deg, -1.5, kTolDeg);
  EXPECT_EQ(run.parser.heading_source(), HeadingSource::os5000);
  EXPECT_EQ(run.ctx.error_count(), 0);
}

TEST(NmeaCompass, BadInputIsCountedAndTheNextGoodSentenceSurvives) {
  Compass run("heading_from: HDG");
  std::string input;
  input += "$HCHDG,271.1,10.7,E,12.2,W*53\r\n";                 // bad checksum
  input += nmea::with_checksum("HCHDG,27x.1,10.7,E,12.2,W");    // malformed number
  input += nmea::with_checksum("HCHDG,271.1,10.7,X,12.2,W");    // bad E/W letter
  input += nmea::with_checksum("HCHDG,400.0,,,,");              // out of range
  input += nmea::with_checksum("HCHDG,271.1");                  // too few fields
  input += nmea::with_checksum("HCHDT,86.2,M");                 // wrong unit letter
  input += nmea::with_checksum("PTNTHPR,85.9,N,-0.9,Q,0.8,N");  // unknown status
  input += nmea::with_checksum("C32a.5P0.2R-18.3T19.0");        // malformed OS5000
  input += nmea::with_checksum("C320.5P0.2R-18.3C19.0");        // two headings
  input += "$HCHDG,271.1,10.7,E,";                              // cut off …
  input += kHcHdg;                                              // … by the next one
  run.feed(input);
  EXPECT_EQ(run.ctx.errors["bad checksum"], 1);
  EXPECT_EQ(run.ctx.errors["HDG with a malformed field"], 3);
  EXPECT_EQ(run.ctx.errors["HDG with too few fields"], 1);
  EXPECT_EQ(run.ctx.errors["HDT with a malformed field"], 1);
  EXPECT_EQ(run.ctx.errors["PTNTHPR with a malformed field"], 1);
  EXPECT_EQ(run.ctx.errors["OS5000 line with a malformed field"], 2);
  EXPECT_EQ(run.ctx.errors["truncated sentence"], 1);
  EXPECT_EQ(run.ctx.error_count(), 10);
  ASSERT_EQ(run.attitudes().size(), 1u);
  EXPECT_NEAR(run.attitudes()[0].heading_true_deg, 269.6, kTolDeg);
}

TEST(NmeaCompass, UnknownSentencesAreIgnoredSilently) {
  Compass run;
  run.feed(nmea::with_checksum("PTNTCCD,522,-472,109,1841,677,1964,86.3"));
  run.feed("$GPGGA,,,,,,0,,,,M,,M,,*66\r\n");
  run.feed(nmea::with_checksum("OHPR,1.0,2.0,3.0"));
  run.feed(nmea::with_checksum("HCROT,1.0,A"));
  EXPECT_TRUE(run.ctx.measurements.empty());
  EXPECT_EQ(run.ctx.error_count(), 0);
  EXPECT_FALSE(run.parser.heading_source());
}

TEST(NmeaCompass, AnyTalkerIsAccepted) {
  for (const std::string talker : {"HC", "HE", "TI", "SD", "GP", "II"}) {
    Compass run;
    run.feed(nmea::with_checksum(talker + "HDT,123.4,T"));
    ASSERT_EQ(run.attitudes().size(), 1u) << talker;
    EXPECT_NEAR(run.attitudes()[0].heading_true_deg, 123.4, kTolDeg) << talker;
  }
}

TEST(NmeaCompass, LatencyShiftsTheValidTimeOnly) {
  Compass run("latency_ms: 120");
  const TimeNs t_receive_ns = 1'750'000'000'000'000'000;
  run.feed(kHcHdt, t_receive_ns);
  ASSERT_EQ(run.ctx.measurements.size(), 1u);
  EXPECT_EQ(run.ctx.measurements[0].header.t_receive_ns, t_receive_ns);
  EXPECT_EQ(run.ctx.measurements[0].header.t_valid_ns, t_receive_ns - 120 * kMs);

  Compass none;
  none.feed(kHcHdt, t_receive_ns);
  ASSERT_EQ(none.ctx.measurements.size(), 1u);
  EXPECT_EQ(none.ctx.measurements[0].header.t_valid_ns, t_receive_ns);
}

TEST(NmeaCompass, ChecksumIsRequiredUnlessConfiguredOff) {
  Compass strict;
  strict.feed("$HCHDT,86.2,T\r\n");
  EXPECT_TRUE(strict.ctx.measurements.empty());
  EXPECT_EQ(strict.ctx.errors["missing checksum"], 1);

  Compass lax("require_checksum: false");
  lax.feed("$HCHDT,86.2,T\r\n");
  lax.feed("$HCHDT,86.3,T*00\r\n");  // a wrong checksum is still refused
  ASSERT_EQ(lax.attitudes().size(), 1u);
  EXPECT_NEAR(lax.attitudes()[0].heading_true_deg, 86.2, kTolDeg);
  EXPECT_EQ(lax.ctx.errors["bad checksum"], 1);
}

TEST(NmeaCompass, OneByteAtATimeEqualsAllAtOnce) {
  const std::string input = std::string(kHcXdr) + kHcHdg + kHcHdt + kHcXdr + kHcHdg;
  Compass whole, bytewise;
  whole.feed(input, 7);
  for (char c : input) bytewise.feed(std::string_view(&c, 1), 7);
  const auto a = whole.attitudes(), b = bytewise.attitudes();
  ASSERT_EQ(a.size(), 2u);
  ASSERT_EQ(b.size(), a.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].heading_true_deg, b[i].heading_true_deg);
    EXPECT_EQ(a[i].pitch_deg, b[i].pitch_deg);
  }
  EXPECT_TRUE(a[1].pitch_deg);
}

TEST(NmeaCompass, ReconnectDropsPartialInputAndPendingXdr) {
  Compass run("heading_from: HDT");
  run.feed(kHcXdr, 0);
  run.feed("$HCHDT,86", 0);
  run.parser.reset();
  run.feed(".2,T*15\r\n", 0);  // the rest of a lost line: no `$`, skipped as noise
  run.feed(kHcHdt, 100 * kMs);
  ASSERT_EQ(run.attitudes().size(), 1u);
  EXPECT_FALSE(run.attitudes()[0].pitch_deg);
  EXPECT_EQ(run.ctx.error_count(), 0);
}

TEST(NmeaCompassConfig, ReadsEveryKey) {
  const CompassConfig c = config_of(
      "heading_from: PTNTHPR\ndeclination_deg: -12.5\n"
      "deviation_table: [[0, 1.5], [90, -0.5]]\nsigma_heading_deg: 2.0\n"
      "sigma_roll_pitch_deg: 0.5\nlatency_ms: 35.5\nrequire_checksum: false\n");
  EXPECT_EQ(c.heading_from, HeadingSource::ptnthpr);
  EXPECT_EQ(c.declination_deg, -12.5);
  ASSERT_EQ(c.deviation_table.entries().size(), 2u);
  EXPECT_EQ(c.deviation_table.entries()[1].correction_deg, -0.5);
  EXPECT_EQ(c.sigma_heading_deg, 2.0);
  EXPECT_EQ(c.sigma_roll_pitch_deg, 0.5);
  EXPECT_EQ(c.latency_ns, 35'500'000);
  EXPECT_FALSE(c.require_checksum);

  const CompassConfig defaults = config_of("");
  EXPECT_FALSE(defaults.heading_from);
  EXPECT_FALSE(defaults.declination_deg);
  EXPECT_TRUE(defaults.deviation_table.empty());
  EXPECT_EQ(defaults.sigma_heading_deg, 1.0);
  EXPECT_EQ(defaults.latency_ns, 0);
  EXPECT_TRUE(defaults.require_checksum);
}

TEST(NmeaCompassConfig, BadValuesThrowConfigErrorNamingTheKey) {
  auto error = [](const std::string& yaml) { return config_error_of([&] { config_of(yaml); }); };
  EXPECT_NE(error("heading_from: GYRO").find("params.heading_from: must be one of"), std::string::npos);
  EXPECT_NE(error("heading_from: hdg").find("heading_from"), std::string::npos);
  EXPECT_NE(error("declination_deg: 200").find("params.declination_deg"), std::string::npos);
  EXPECT_NE(error("sigma_heading_deg: 0").find("params.sigma_heading_deg"), std::string::npos);
  EXPECT_NE(error("sigma_roll_pitch_deg: -1").find("params.sigma_roll_pitch_deg"), std::string::npos);
  EXPECT_NE(error("latency_ms: -5").find("params.latency_ms"), std::string::npos);
  EXPECT_NE(error("deviation_table: 3").find("params.deviation_table: expected a list"), std::string::npos);
  EXPECT_NE(error("deviation_table: [[0, 1], [90, 1, 2]]").find("params.deviation_table[1]: expected a pair"),
            std::string::npos);
  EXPECT_NE(error("deviation_table: [[0, 1], 5]").find("params.deviation_table[1]"), std::string::npos);
  EXPECT_NE(
      error("deviation_table: [[360, 1]]").find("params.deviation_table[0]: magnetic heading must be in [0, 360)"),
      std::string::npos);
  EXPECT_NE(error("deviation_table: [[-1, 1]]").find("params.deviation_table[0]"), std::string::npos);
  EXPECT_NE(error("deviation_table: [[10, 1], [10, 2]]").find("params.deviation_table[1]"), std::string::npos);
  EXPECT_NE(error("deviation_table: [[10, abc]]").find("params.deviation_table[0][1]"), std::string::npos);
  EXPECT_NE(error("declinaton_deg: 3").find("unknown key 'declinaton_deg' (did you mean"), std::string::npos);
  // The line and column of the offending node are named too.
  EXPECT_EQ(error("sigma_heading_deg: 1\ndeviation_table: [[0, 1], [400, 1]]").rfind("compass.yaml:2:", 0), 0u);
}

}  // namespace
}  // namespace sf
