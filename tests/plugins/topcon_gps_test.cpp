// The GPS parser against hand-checked sentences (docs/nmea-gps.md examples and
// the cases a survey group's receivers send: RMC-, GLL- or GNS-only streams,
// one GGA per constellation, fields left empty when there is no fix).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "nmea_gps_parser.hpp"
#include "recording_context.hpp"
#include "sf/nmea.hpp"

namespace sf {
namespace {

using test::bytes_of;
using test::RecordingContext;

constexpr const char* kGga = "$GNGGA,001043.00,4404.14036,N,12118.85961,W,1,12,0.98,1113.0,M,-21.3,M,,*47\r\n";
constexpr const char* kRmc = "$GNRMC,001031.00,A,4404.13993,N,12118.86023,W,0.146,,100117,,,A*7B\r\n";

std::string sentence(const std::string& body) { return nmea::with_checksum(body); }
std::string gga(const std::string& tod, int quality = 1, const std::string& talker = "GP") {
  return sentence(talker + "GGA," + tod + ",4629.4,N,00637.2,E," + std::to_string(quality) + ",9,1.0,372.0,M,49.5,M,,");
}
std::string rmc(const std::string& tod, const std::string& talker = "GP") {
  return sentence(talker + "RMC," + tod + ",A,4629.4,N,00637.2,E,0.0,,150626,,,A");
}
const std::string kRmcDate = rmc("120000.00");

// Feeds everything, then ends the stream (the last epoch closes).
RecordingContext parse(const std::string& input, NmeaGpsConfig config = {}, TimeNs t_receive_ns = 0) {
  NmeaGpsParser parser{config};
  RecordingContext ctx;
  parser.feed(bytes_of(input), t_receive_ns, ctx);
  parser.flush(ctx);
  return ctx;
}

TEST(TopconGps, AnEpochOfRmcAndGgaIsOneFullyDatedFix) {
  const std::string rmc_same_epoch = sentence("GNRMC,001043.00,A,4404.14036,N,12118.85961,W,0.146,,100117,,,A");
  const RecordingContext ctx = parse(rmc_same_epoch + kGga);
  const auto fixes = ctx.all<GnssFix>();
  ASSERT_EQ(fixes.size(), 1u);
  const GnssFix& f = fixes[0];
  EXPECT_NEAR(f.lat_deg, 44.0 + 4.14036 / 60.0, 1e-12);
  EXPECT_NEAR(f.lon_deg, -(121.0 + 18.85961 / 60.0), 1e-12);
  EXPECT_DOUBLE_EQ(f.height_msl_m, 1113.0);
  EXPECT_DOUBLE_EQ(f.height_m, 1113.0 - 21.3);  // ellipsoidal = MSL + geoid separation
  EXPECT_TRUE(f.has_height);
  EXPECT_EQ(f.geoid, GeoidSource::receiver);
  EXPECT_EQ(f.fix, FixType::gps);
  EXPECT_EQ(f.satellites, 12);
  EXPECT_DOUBLE_EQ(f.hdop, 0.98);
  EXPECT_EQ(f.sources, "GNRMC GNGGA");
  // 2017-01-10 00:10:43 UTC, the date from the same epoch's RMC.
  const auto it = std::find_if(ctx.measurements.begin(), ctx.measurements.end(),
                               [](const Measurement& m) { return m.get_if<GnssFix>() != nullptr; });
  EXPECT_EQ(it->header.t_valid_ns, *utc_to_ns(2017, 1, 10, 0, 10, 43.0));
  EXPECT_EQ(ctx.error_count(), 0);
}

TEST(TopconGps, ANegativeHdopRejectsTheSentenceInsteadOfBreakingTheContract) {
  // (Found by fuzzing: the fix reached the runtime with an HDOP of −0.98.)
  const RecordingContext ctx =
      parse(kRmcDate + sentence("GPGGA,120000.00,4629.4,N,00637.2,E,1,9,-0.98,372.0,M,49.5,M,,") +
            sentence("GPGNS,120001.00,4629.4,N,00637.2,E,AA,9,-1.0,372.0,49.5,,"));
  EXPECT_EQ(ctx.errors.at("GGA with a negative HDOP"), 1);
  EXPECT_EQ(ctx.errors.at("GNS with a negative HDOP"), 1);
  for (const auto& f : ctx.all<GnssFix>()) EXPECT_GE(f.hdop, 0.0);
}

TEST(TopconGps, CovarianceFromHdopAndFixType) {
  NmeaGpsConfig config;
  NmeaGpsParser parser{config};
  // σ per horizontal axis = HDOP × UERE / √2; vertical σ = 1.5 HDOP × UERE.
  const Eigen::Matrix3d cov = parser.covariance_from_dop(FixType::gps, 0.98);
  const double sh = 0.98 * 3.5 / std::sqrt(2.0), sv = 1.5 * 0.98 * 3.5;
  EXPECT_NEAR(cov(0, 0), sh * sh, 1e-12);
  EXPECT_NEAR(cov(1, 1), sh * sh, 1e-12);
  EXPECT_NEAR(cov(2, 2), sv * sv, 1e-12);
  EXPECT_EQ(cov(0, 1), 0.0);
  EXPECT_LT(parser.covariance_from_dop(FixType::rtk_fixed, 0.98)(0, 0), 1e-3);
}

TEST(TopconGps, RmcGivesVelocityFromSpeedAndCourse) {
  const RecordingContext ctx = parse(sentence("GPRMC,120000.00,A,4629.4,N,00637.2,E,10.0,90.0,150626,,,A"));
  const auto v = ctx.all<GnssVelocity>();
  ASSERT_EQ(v.size(), 1u);
  EXPECT_NEAR(v[0].speed_mps, 10.0 * 1852.0 / 3600.0, 1e-12);
  EXPECT_NEAR(v[0].v_ned_mps.x(), 0.0, 1e-9);
  EXPECT_NEAR(v[0].v_ned_mps.y(), 10.0 * 1852.0 / 3600.0, 1e-12);
  EXPECT_FALSE(v[0].has_vertical);
  EXPECT_EQ(ctx.measurements[0].header.t_valid_ns, *utc_to_ns(2026, 6, 15, 12, 0, 0));
}

TEST(TopconGps, AVelocityLatencyDatesTheVelocityBeforeItsEpochAndNotTheFix) {
  NmeaGpsConfig config;
  config.velocity_latency_ns = 130 * kNsPerSecond / 1000;
  const RecordingContext ctx =
      parse(gga("120000.00") + sentence("GPRMC,120000.00,A,4629.4,N,00637.2,E,10.0,90.0,150626,,,A"), config);
  const TimeNs epoch = *utc_to_ns(2026, 6, 15, 12, 0, 0);
  ASSERT_EQ(ctx.all<GnssVelocity>().size(), 1u);
  ASSERT_EQ(ctx.all<GnssFix>().size(), 1u);
  for (const Measurement& m : ctx.measurements) {
    if (m.get_if<GnssVelocity>()) EXPECT_EQ(m.header.t_valid_ns, epoch - 130 * kNsPerSecond / 1000);
    if (m.get_if<GnssFix>()) EXPECT_EQ(m.header.t_valid_ns, epoch);
  }
}

TEST(TopconGps, FixesWaitForTheDateThenComeOutInOrder) {
  NmeaGpsParser parser{NmeaGpsConfig{}};
  RecordingContext ctx;
  // Just before midnight, then RMC just after it: the first fix is the previous day.
  parser.feed(bytes_of(gga("235959.80")), 0, ctx);
  EXPECT_TRUE(ctx.measurements.empty());
  parser.feed(bytes_of(sentence("GPRMC,000000.00,A,4629.4,N,00637.2,E,0.0,,160626,,,A")), 0, ctx);
  parser.flush(ctx);
  auto fixes = [&] {
    std::vector<TimeNs> t;
    for (const auto& m : ctx.measurements)
      if (m.get_if<GnssFix>()) t.push_back(m.header.t_valid_ns);
    return t;
  };
  ASSERT_EQ(fixes().size(), 2u);
  EXPECT_EQ(fixes()[0], *utc_to_ns(2026, 6, 15, 23, 59, 59.8));
  EXPECT_EQ(fixes()[1], *utc_to_ns(2026, 6, 16, 0, 0, 0));
  // The date rolls over at the next midnight without another RMC (each time of
  // day goes to the day nearest the last one dated: a day of fixes, in steps).
  parser.feed(bytes_of(gga("120000.00") + gga("235959.00") + gga("000001.00")), 0, ctx);
  parser.flush(ctx);
  ASSERT_EQ(fixes().size(), 5u);
  EXPECT_EQ(fixes()[3], *utc_to_ns(2026, 6, 16, 23, 59, 59));
  EXPECT_EQ(fixes()[4], *utc_to_ns(2026, 6, 17, 0, 0, 1));
}

TEST(TopconGps, AnEpochDatedAcrossMidnightByAGlitchDoesNotMoveTheNextOnesDate) {
  // Given 23:13 on the 17th, then one epoch an hour ahead (00:13 on the 18th, its
  // RMC dated so), then the receiver back on time,
  const RecordingContext ctx =
      parse(sentence("GPRMC,231304.00,A,4629.4,N,00637.2,E,0.0,,171226,,,A") + gga("231304.00") +
            sentence("GPRMC,001304.20,A,4629.4,N,00637.2,E,0.0,,181226,,,A") + gga("001304.20") + gga("231304.40"));
  // then the next epoch is the 17th's again, not a day ahead.
  const TimeNs last = ctx.measurements.back().header.t_valid_ns;
  EXPECT_EQ(last, *utc_to_ns(2026, 12, 17, 23, 13, 4.4));
}

TEST(TopconGps, WithoutAnyDateTheHostClockDatesFixes) {
  NmeaGpsConfig config;
  config.max_undated_fixes = 2;
  const TimeNs host = *utc_to_ns(2026, 6, 15, 12, 0, 1.5);
  const RecordingContext ctx = parse(gga("120000.00") + gga("120000.20") + gga("120000.40"), config, host);
  ASSERT_EQ(ctx.measurements.size(), 3u);
  EXPECT_EQ(ctx.measurements[0].header.t_valid_ns, *utc_to_ns(2026, 6, 15, 12, 0, 0));
  EXPECT_EQ(ctx.measurements[2].header.t_valid_ns, *utc_to_ns(2026, 6, 15, 12, 0, 0.4));
  EXPECT_EQ(std::count_if(ctx.log_.lines.begin(), ctx.log_.lines.end(),
                          [](const std::string& l) { return l.find("host clock") != std::string::npos; }),
            1);
}

TEST(TopconGps, AnyTalkerIsAccepted) {
  for (std::string talker : {"GP", "GN", "GL", "GA", "GB", "BD", "GQ"}) {
    const RecordingContext ctx = parse(rmc("120000.00", talker) + gga("120000.00", 2, talker));
    EXPECT_EQ(ctx.all<GnssFix>().size(), 1u) << talker;
  }
}

TEST(TopconGps, BadInputIsCountedAndTheNextGoodSentenceSurvives) {
  std::string input;
  input += "$GNGGA,001043.00,4404.14036,N,12118.85961,W,1,12,0.98,1113.0,M,-21.3,M,,*48\r\n";  // bad checksum
  input += sentence("GNGGA,001043.20,4404.1x036,N,12118.85961,W,1,12,0.98,1113.0,M,-21.3,M,,");
  input += sentence("GNGGA,001043.40,,N,12118.85961,W,1,12,0.98,1113.0,M,-21.3,M,,");  // a fix without latitude
  input += sentence("GNGGA,001043.60,4404.14036,N");                                   // short
  input += sentence("GNGGA,001043.80,4404.14036,N,12118.85961,W,9,12,0.98,1113.0,M,-21.3,M,,");
  input += sentence("GPRMC,001043.80,A,4404.14036,N,12118.85961,W,0.1,,1x0117,,,A");  // bad date
  input += "\x00\x13\xff\xfe garbage \x80";
  input += "$GNGGA,001044.00,4404.14036,N,121";  // cut off …
  input += kGga;                                 // … by the next sentence
  const RecordingContext ctx = parse(input);
  EXPECT_EQ(ctx.errors.at("bad checksum"), 1);
  EXPECT_EQ(ctx.errors.at("GGA with a missing or malformed time or position"), 2);
  EXPECT_EQ(ctx.errors.at("GGA with too few fields"), 1);
  EXPECT_EQ(ctx.errors.at("GGA with a bad fix quality"), 1);
  EXPECT_EQ(ctx.errors.at("RMC with a missing or malformed date"), 1);
  EXPECT_EQ(ctx.errors.at("truncated sentence"), 1);
  EXPECT_EQ(ctx.error_count(), 7);
  ASSERT_EQ(ctx.all<GnssFix>().size(), 1u);
  EXPECT_NEAR(ctx.all<GnssFix>()[0].lat_deg, 44.0 + 4.14036 / 60.0, 1e-12);
}

TEST(TopconGps, OneByteAtATimeEqualsAllAtOnce) {
  const std::string input = std::string(kRmc) + kGga + rmc("120000.00") + gga("120000.00") + gga("120000.20");
  NmeaGpsParser whole{NmeaGpsConfig{}}, bytewise{NmeaGpsConfig{}};
  RecordingContext a, b;
  whole.feed(bytes_of(input), 0, a);
  for (char c : input) bytewise.feed(bytes_of(std::string_view(&c, 1)), 0, b);
  whole.flush(a);
  bytewise.flush(b);
  ASSERT_EQ(a.measurements.size(), b.measurements.size());
  ASSERT_GE(a.measurements.size(), 5u);
  for (std::size_t i = 0; i < a.measurements.size(); ++i) {
    EXPECT_EQ(a.measurements[i].header.t_valid_ns, b.measurements[i].header.t_valid_ns);
    EXPECT_EQ(a.measurements[i].kind(), b.measurements[i].kind());
  }
}

TEST(TopconGps, GstOfTheEpochGivesTheCovarianceBeforeOrAfterItsGga) {
  // Given a receiver that sends GST after each GGA (σ lat 0.9, lon 0.5, alt 0.8 m),
  // skips it once, then sends it before the GGA (σ 0.3, 0.3, 0.6 m),
  const std::string gst = sentence("GPGST,120000.20,1.5,,,,0.9,0.5,0.8");
  NmeaGpsParser parser{NmeaGpsConfig{}};
  RecordingContext ctx;
  parser.feed(bytes_of(kRmcDate + gga("120000.00") + sentence("GPGST,120000.00,1.5,,,,0.9,0.5,0.8") + gga("120000.20")),
              0, ctx);
  // then once an epoch with its GST has been seen whole, each fix waits for its
  // GST and leaves with it;
  EXPECT_EQ(ctx.all<GnssFix>().size(), 1u);
  parser.feed(bytes_of(gst), 0, ctx);
  auto fixes = ctx.all<GnssFix>();
  ASSERT_EQ(fixes.size(), 2u);
  EXPECT_TRUE(fixes[1].cov_from_receiver);
  EXPECT_NEAR(fixes[1].cov_ned_m2(0, 0), 0.81, 1e-12);
  EXPECT_NEAR(fixes[1].cov_ned_m2(1, 1), 0.25, 1e-12);
  EXPECT_NEAR(fixes[1].cov_ned_m2(2, 2), 0.64, 1e-12);
  EXPECT_EQ(fixes[1].cov_ned_m2(0, 1), 0.0);
  EXPECT_EQ(fixes[1].sources, "GPGGA GPGST");
  // an epoch without one is released by the next epoch, with the HDOP covariance;
  parser.feed(bytes_of(gga("120000.40") + sentence("GPGST,120000.60,1.5,,,,0.3,0.3,0.6") + gga("120000.60")), 0, ctx);
  parser.flush(ctx);
  fixes = ctx.all<GnssFix>();
  ASSERT_EQ(fixes.size(), 4u);
  EXPECT_FALSE(fixes[2].cov_from_receiver);
  // and a GST before its GGA is its epoch's too.
  EXPECT_TRUE(fixes[3].cov_from_receiver);
  EXPECT_NEAR(fixes[3].cov_ned_m2(0, 0), 0.09, 1e-12);
  EXPECT_EQ(fixes[3].sources, "GPGST GPGGA");
}

TEST(TopconGps, GstEllipseGivesTheNorthEastCorrelation) {
  // Ellipse 2 m × 1 m with its major axis 45° from north: correlation (4−1)/(4+1) = 0.6.
  const RecordingContext ctx =
      parse(kRmcDate + sentence("GPGST,120000.20,1.5,2.0,1.0,45.0,1.0,1.0,2.0") + gga("120000.20"));
  const auto fixes = ctx.all<GnssFix>();
  ASSERT_EQ(fixes.size(), 2u);
  EXPECT_NEAR(fixes[1].cov_ned_m2(0, 1), 0.6, 1e-12);
  EXPECT_NEAR(fixes[1].cov_ned_m2(1, 0), 0.6, 1e-12);
  EXPECT_NEAR(fixes[1].cov_ned_m2(0, 0), 1.0, 1e-12);
}

TEST(TopconGps, GsaVdopSetsTheVerticalSigma) {
  const RecordingContext ctx =
      parse(kRmcDate + sentence("GNGSA,A,3,13,12,22,19,08,21,,,,,,,1.05,0.64,2.00,4") + gga("120000.20"));
  const auto fixes = ctx.all<GnssFix>();
  ASSERT_EQ(fixes.size(), 2u);
  EXPECT_NEAR(std::sqrt(fixes[1].cov_ned_m2(2, 2)), 2.00 * 3.5, 1e-9);  // VDOP × UERE
}

TEST(TopconGps, VtgInBothFormsAndOnlyOneVelocitySource) {
  {
    // VTG first: it becomes the velocity source and RMC's speed is not fused twice.
    const RecordingContext ctx = parse(gga("120000.00") + "$GPVTG,220.86,T,,M,2.550,N,4.724,K,A*34\r\n" + kRmcDate +
                                       sentence("GPVTG,90.0,T,,M,2.0,N,3.704,K,A") + kRmcDate);
    const auto v = ctx.all<GnssVelocity>();
    ASSERT_EQ(v.size(), 1u);  // the first VTG came before any date; the second one counts
    EXPECT_NEAR(v[0].course_deg, 90.0, 1e-12);
    EXPECT_NEAR(v[0].v_ned_mps.y(), 2.0 * 1852.0 / 3600.0, 1e-12);
  }
  {
    NmeaGpsConfig config;
    config.velocity_from = "VTG";
    const RecordingContext ctx = parse(kRmcDate + sentence("GPVTG,180.0,000.0,5.0,9.26"), config);  // pre-3.01
    const auto v = ctx.all<GnssVelocity>();
    ASSERT_EQ(v.size(), 1u);
    EXPECT_NEAR(v[0].v_ned_mps.x(), -5.0 * 1852.0 / 3600.0, 1e-12);
  }
}

TEST(TopconGps, FixTypeChangesAreReported) {
  const RecordingContext ctx = parse(gga("120000.20", 4) + gga("120000.40", 5) + gga("120000.60", 5) + kRmcDate);
  const auto fixes = ctx.all<GnssFix>();
  ASSERT_EQ(fixes.size(), 4u);
  EXPECT_EQ(fixes[0].fix, FixType::rtk_fixed);
  EXPECT_EQ(fixes[1].fix, FixType::rtk_float);
  EXPECT_LT(fixes[0].cov_ned_m2(0, 0), fixes[1].cov_ned_m2(0, 0));
  const auto& lines = ctx.log_.lines;
  EXPECT_EQ(std::count(lines.begin(), lines.end(), "first fix type: rtk_fixed"), 1);
  EXPECT_EQ(std::count(lines.begin(), lines.end(), "fix type rtk_fixed → rtk_float"), 1);
  EXPECT_EQ(std::count(lines.begin(), lines.end(), "fix type rtk_float → gps"), 1);  // the RMC's 2-D epoch
}

}  // namespace
}  // namespace sf

// ---- Receivers other than a GGA talker, and what a receiver without a fix sends ----

namespace sf {
namespace {

using test::bytes_of;
using test::RecordingContext;

RecordingContext parse_all(const std::string& input, NmeaGpsConfig config = {}) {
  NmeaGpsParser parser{std::move(config)};
  RecordingContext ctx;
  parser.feed(bytes_of(input), 0, ctx);
  parser.flush(ctx);
  return ctx;
}
std::string s(const std::string& body) { return nmea::with_checksum(body); }

TEST(TopconGpsReceivers, AnRmcOnlyReceiverGivesATwoDimensionalFixPerEpoch) {
  // Given an AIS transponder's GPS: RMC alone, 1 Hz,
  const RecordingContext ctx = parse_all(s("GPRMC,120000.00,A,4629.40000,N,00637.20000,E,3.2,45.0,150626,,,A") +
                                         s("GPRMC,120001.00,A,4629.40100,N,00637.20100,E,3.2,45.0,150626,,,D"));
  // then each epoch is a fix: position exact, no height, the vertical σ saying so.
  const auto fixes = ctx.all<GnssFix>();
  ASSERT_EQ(fixes.size(), 2u);
  EXPECT_NEAR(fixes[1].lat_deg, 46.0 + 29.401 / 60.0, 1e-12);
  EXPECT_NEAR(fixes[1].lon_deg, 6.0 + 37.201 / 60.0, 1e-12);
  EXPECT_FALSE(fixes[0].has_height);
  EXPECT_GE(std::sqrt(fixes[0].cov_ned_m2(2, 2)), 1e3);
  EXPECT_EQ(fixes[0].cov_ned_m2(0, 2), 0.0);
  EXPECT_EQ(fixes[0].fix, FixType::gps);
  EXPECT_EQ(fixes[1].fix, FixType::dgps);  // mode D
  EXPECT_EQ(ctx.all<GnssVelocity>().size(), 2u);
  EXPECT_EQ(ctx.error_count(), 0);
}

TEST(TopconGpsReceivers, GllWithATimeIsAFixWithoutOneItIsNoData) {
  const RecordingContext ctx =
      parse_all(s("GPZDA,120000.00,15,06,2026,00,00") + s("GPGLL,4629.40000,N,00637.20000,E,120000.00,A,A") +
                s("GPGLL,4629.40000,N,00637.20000,E,120001.00,V,N") +  // not valid
                s("GPGLL,4629.40000,N,00637.20000,E"));                // NMEA 1.x: no time
  const auto fixes = ctx.all<GnssFix>();
  ASSERT_EQ(fixes.size(), 1u);
  EXPECT_NEAR(fixes[0].lat_deg, 46.0 + 29.4 / 60.0, 1e-12);
  EXPECT_FALSE(fixes[0].has_height);
  EXPECT_EQ(ctx.measurements[0].header.t_valid_ns, *utc_to_ns(2026, 6, 15, 12, 0, 0));
  EXPECT_EQ(ctx.error_count(), 0);
}

TEST(TopconGpsReceivers, GnsGivesTheBestModeOfItsConstellations) {
  // GPS and GLONASS in RTK fixed and float: the position is as good as the best.
  const RecordingContext ctx = parse_all(
      s("GNZDA,120000.00,15,06,2026,00,00") + s("GNGNS,120000.00,4629.4,N,00637.2,E,RF,18,0.7,372.0,49.5,1.0,0031") +
      s("GNGNS,120000.20,4629.4,N,00637.2,E,NN,0,,,,,") +  // no fix in either: no data
      s("GNGNS,120000.40,4629.4,N,00637.2,E,AN,7,1.2,372.5,49.5,,"));
  const auto fixes = ctx.all<GnssFix>();
  ASSERT_EQ(fixes.size(), 2u);
  EXPECT_EQ(fixes[0].fix, FixType::rtk_fixed);
  EXPECT_EQ(fixes[0].satellites, 18);
  EXPECT_DOUBLE_EQ(fixes[0].height_m, 372.0 + 49.5);
  EXPECT_EQ(fixes[1].fix, FixType::gps);
  EXPECT_EQ(ctx.error_count(), 0);
}

TEST(TopconGpsReceivers, AGgaWithoutAltitudeIsATwoDimensionalFixNotAnError) {
  // The receiver's own sentences: a 15-field GGA without altitude, and a 14-field
  // one without satellites or altitude, each beside its RMC.
  const RecordingContext ctx = parse_all("$GPGGA,112257.00,3844.24011,N,00908.43828,W,1,03,10.5,,,,,,*72\r\n" +
                                         s("GPRMC,112257.00,A,3844.24011,N,00908.43828,W,0.0,,150626,,,A") +
                                         s("GPGGA,112258.00,3844.24011,N,00908.43828,W,2,,,,,,,") +
                                         s("GPRMC,112258.00,A,3844.24011,N,00908.43828,W,0.0,,150626,,,D"));
  const auto fixes = ctx.all<GnssFix>();
  ASSERT_EQ(fixes.size(), 2u);  // one per epoch, GGA and RMC together
  EXPECT_FALSE(fixes[0].has_height);
  EXPECT_EQ(fixes[0].satellites, 3);
  EXPECT_DOUBLE_EQ(fixes[0].hdop, 10.5);
  EXPECT_EQ(fixes[1].fix, FixType::dgps);  // the GGA's quality 2
  // The GGA is the best this stream sends: from the second epoch on a fix
  // leaves with it, before the RMC (whose date and velocity still count).
  EXPECT_EQ(fixes[1].sources, "GPGGA");
  EXPECT_EQ(ctx.error_count(), 0);
}

TEST(TopconGpsReceivers, OneGgaPerConstellationIsOneFixAndACombinedSolutionWins) {
  // Given GP and GL GGAs of one epoch (the receiver, one GGA per constellation),
  const auto epoch = [](const std::string& tod, const std::vector<std::string>& talkers) {
    std::string out;
    for (const auto& t : talkers)
      out += s(t + "GGA," + tod + ",4629.40" + (t == "GN" ? "03" : "00") + ",N,00637.2000,E,1,8,0.9,372.0,M,49.5,M,,");
    return out;
  };
  const RecordingContext ctx = parse_all(s("GPZDA,020935.00,15,06,2026,00,00") + epoch("020935.000", {"GP", "GL"}) +
                                         epoch("020935.200", {"GP", "GL"}) + epoch("020935.400", {"GP", "GA", "GN"}) +
                                         epoch("020935.600", {"GP", "GA", "GN"}));
  // then each epoch is one fix, its information counted once;
  const auto fixes = ctx.all<GnssFix>();
  ASSERT_EQ(fixes.size(), 4u);
  EXPECT_EQ(fixes[0].sources, "GPZDA GPGGA");  // a fix leaves with its epoch's first GGA
  EXPECT_EQ(fixes[1].sources, "GPGGA");
  // and once the receiver has shown a combined GN solution, each epoch waits for it.
  EXPECT_NEAR(fixes[3].lat_deg, 46.0 + 29.4003 / 60.0, 1e-12);
  EXPECT_EQ(fixes[3].sources, "GPGGA GAGGA GNGGA");
}

TEST(TopconGpsReceivers, AnInvalidRmcTeachesNoDate) {
  // Given a receiver without a fix yet, whose RMC says V and is dated 1980-01-05,
  NmeaGpsParser parser{NmeaGpsConfig{}};
  RecordingContext ctx;
  parser.feed(bytes_of(s("GPRMC,235959.00,V,,,,,,,050180,,,N") +
                       s("GPGGA,120000.00,4629.4,N,00637.2,E,1,9,1.0,372.0,M,49.5,M,,") +
                       s("GPGGA,120000.20,4629.4,N,00637.2,E,1,9,1.0,372.0,M,49.5,M,,")),
              *utc_to_ns(2026, 6, 15, 12, 0, 1), ctx);
  // then no fix is dated 1980 (nor the day after): they wait for a real date,
  EXPECT_TRUE(ctx.all<GnssFix>().empty());
  parser.feed(bytes_of(s("GPRMC,120000.40,A,4629.4,N,00637.2,E,0.0,,150626,,,A")), *utc_to_ns(2026, 6, 15, 12, 0, 1),
              ctx);
  parser.flush(ctx);
  ASSERT_EQ(ctx.all<GnssFix>().size(), 3u);
  EXPECT_EQ(ctx.measurements.front().header.t_valid_ns, *utc_to_ns(2026, 6, 15, 12, 0, 0));
  EXPECT_EQ(ctx.error_count(), 0);
}

TEST(TopconGpsReceivers, SentencesWithoutDataAreNotErrors) {
  // What receivers send before they have a fix, or a time.
  const RecordingContext ctx =
      parse_all("$GPVTG,,,,,,,,,N*30\r\n$GPZDA,,,,,00,00*48\r\n$GPGGA,,,,,,0,,,,M,,M,,*66\r\n" +
                s("GPGGA,,,,,,,,,,,,,,") + s("GPRMC,,V,,,,,,,,,,N") + s("GPGLL,,,,,,V,N") + s("GNGNS,,,,,,NN,,,,,,") +
                s("GPGST,,,,,,,,") + s("GPHDT,,T") + s("GPGSA,A,1,,,,,,,,,,,,,,,"));
  EXPECT_EQ(ctx.error_count(), 0) << (ctx.errors.empty() ? "" : ctx.errors.begin()->first);
  EXPECT_TRUE(ctx.measurements.empty());
}

TEST(TopconGpsReceivers, FewerThanThreeSatellitesOrASimulatorAreNoFix) {
  // A fix from two satellites is an extrapolation (gpsd reports none); quality 8,
  // "simulation", on a real boat a hazard: ignored, said once, unless accepted.
  const std::string input = s("GPZDA,120000.00,15,06,2026,00,00") +
                            s("GPGGA,120000.00,4629.4,N,00637.2,E,1,2,9.9,372.0,M,49.5,M,,") +
                            s("GPGGA,120000.20,4629.4,N,00637.2,E,8,9,1.0,372.0,M,49.5,M,,") +
                            s("GPGGA,120000.40,4629.4,N,00637.2,E,8,9,1.0,372.0,M,49.5,M,,");
  const RecordingContext ignored = parse_all(input);
  EXPECT_TRUE(ignored.all<GnssFix>().empty());
  EXPECT_EQ(std::count_if(ignored.log_.lines.begin(), ignored.log_.lines.end(),
                          [](const std::string& l) { return l.find("simulated") != std::string::npos; }),
            1);
  NmeaGpsConfig config;
  config.accept_simulation = true;
  EXPECT_EQ(parse_all(input, config).all<GnssFix>().size(), 2u);
  EXPECT_EQ(ignored.error_count(), 0);
}

TEST(TopconGpsReceivers, AnEmptyGeoidSeparationTakesTheModelOrTheConfiguredValue) {
  // A fix with its MSL altitude but no separation, at a point where the model's N is 20 m
  // (a one-cell grid of 20 m everywhere),
  const std::string input =
      s("GPZDA,120000.00,15,06,2026,00,00") + s("GPGGA,120000.00,4629.4,N,00637.2,E,1,9,1.0,372.0,M,,M,,");
  // no model: MSL taken as ellipsoidal, said once;
  const RecordingContext none = parse_all(input);
  ASSERT_EQ(none.all<GnssFix>().size(), 1u);
  EXPECT_DOUBLE_EQ(none.all<GnssFix>()[0].height_m, 372.0);
  // the vessel file's value;
  NmeaGpsConfig configured;
  configured.geoid_separation_m = 49.5;
  const GnssFix c = parse_all(input, configured).all<GnssFix>().at(0);
  EXPECT_DOUBLE_EQ(c.height_m, 372.0 + 49.5);
  EXPECT_EQ(c.geoid, GeoidSource::configured);
  // EGM96 from proj-data: N at Lake Geneva.
  NmeaGpsParser parser{NmeaGpsConfig{}};
  const auto egm96 = std::make_shared<const GeoidGrid>(GeoidGrid::load_gtx(GeoidGrid::kEgm96Path));
  parser.set_geoid(egm96);
  RecordingContext ctx;
  parser.feed(bytes_of(input), 0, ctx);
  parser.flush(ctx);
  const GnssFix m = ctx.all<GnssFix>().at(0);
  EXPECT_EQ(m.geoid, GeoidSource::model);
  EXPECT_NEAR(m.height_m, 372.0 + egm96->undulation_m(46.49, 6.62), 1e-9);
  EXPECT_GT(m.height_m - 372.0, 45.0);  // Lake Geneva's geoid is 47–53 m above the ellipsoid
  EXPECT_LT(m.height_m - 372.0, 55.0);
}

TEST(TopconGpsReceivers, AFixLeavesWithTheSentenceThatCompletesIt) {
  // Given a receiver whose cycle is GGA, GST, RMC (GST after the position),
  NmeaGpsParser parser{NmeaGpsConfig{}};
  RecordingContext ctx;
  const auto gga_of = [](const std::string& tod) {
    return s("GPGGA," + tod + ",4629.4,N,00637.2,E,1,9,1.0,372.0,M,49.5,M,,");
  };
  const auto rest_of = [](const std::string& tod) {
    return s("GPGST," + tod + ",1.5,,,,0.9,0.5,0.8") + s("GPRMC," + tod + ",A,4629.4,N,00637.2,E,2.0,90.0,150626,,,A");
  };
  // when the first epoch's GGA is in, its fix leaves at once (nothing says more
  // is coming), with the HDOP covariance (the date from an earlier ZDA);
  parser.feed(bytes_of(s("GPZDA,115959.80,15,06,2026,00,00") + gga_of("120000.00")), 0, ctx);
  ASSERT_EQ(ctx.all<GnssFix>().size(), 1u);
  EXPECT_FALSE(ctx.all<GnssFix>()[0].cov_from_receiver);
  // its GST, coming after, teaches that epochs carry one: the next waits for it
  parser.feed(bytes_of(rest_of("120000.00") + gga_of("120000.20")), 0, ctx);
  EXPECT_EQ(ctx.all<GnssFix>().size(), 1u);
  // and leaves with it, before the RMC.
  parser.feed(bytes_of(rest_of("120000.20")), 0, ctx);
  const auto fixes = ctx.all<GnssFix>();
  ASSERT_EQ(fixes.size(), 2u);
  EXPECT_TRUE(fixes[1].cov_from_receiver);
  EXPECT_EQ(fixes[1].sources, "GPGGA GPGST");
  // A repeated burst of an epoch already gone adds no second fix nor velocity.
  const auto velocities = ctx.all<GnssVelocity>().size();
  parser.feed(bytes_of(gga_of("120000.20") + rest_of("120000.20")), 0, ctx);
  parser.flush(ctx);
  EXPECT_EQ(ctx.all<GnssFix>().size(), 2u);
  EXPECT_EQ(ctx.all<GnssVelocity>().size(), velocities);
  EXPECT_EQ(ctx.error_count(), 0);
}

TEST(TopconGps, ADualAntennaHeadingIsAnAttitudeOfItsEpoch) {
  // Given a dual-antenna receiver's HDT after the epoch's GGA (the example of
  // docs/nmea-gps.md#field-layouts: $GPHDT,274.07,T*03),
  NmeaGpsConfig config;
  config.sigma_heading_deg = 0.15;
  const RecordingContext ctx =
      parse_all(s("GPRMC,120000.00,A,4629.4,N,00637.2,E,0.0,,150626,,,A") +
                    s("GPGGA,120000.20,4629.4,N,00637.2,E,1,12,0.9,372.0,M,49.5,M,,") + "$GPHDT,274.07,T*03\r\n",
                config);
  // when it is parsed, then it is a heading dated at the epoch, with the σ configured.
  const auto headings = ctx.all<Attitude>();
  ASSERT_EQ(headings.size(), 1u);
  EXPECT_DOUBLE_EQ(headings[0].heading_true_deg, 274.07);
  EXPECT_DOUBLE_EQ(headings[0].sigma_heading_deg, 0.15);
  const auto it = std::find_if(ctx.measurements.begin(), ctx.measurements.end(),
                               [](const Measurement& m) { return m.get_if<Attitude>() != nullptr; });
  EXPECT_EQ(it->header.t_valid_ns, *utc_to_ns(2026, 6, 15, 12, 0, 0.2));
  EXPECT_EQ(ctx.error_count(), 0);
}

TEST(TopconGps, ThsCountsOnlyWhenValidAndNeverBesideHdt) {
  // THS first (it becomes the heading source), then V (not valid), A, and an HDT
  // of the same epoch, which would fuse the heading twice.
  RecordingContext ctx = parse_all(s("GPRMC,120000.00,A,4629.4,N,00637.2,E,0.0,,150626,,,A") + s("GPTHS,10.5,V") +
                                   s("GPTHS,11.5,A") + s("GPHDT,11.4,T") + s("GPTHS,,V") + s("GPTHS,abc,A"));
  const auto headings = ctx.all<Attitude>();
  ASSERT_EQ(headings.size(), 1u);
  EXPECT_DOUBLE_EQ(headings[0].heading_true_deg, 11.5);
  EXPECT_EQ(ctx.errors.at("THS with a malformed heading"), 1);
}

}  // namespace
}  // namespace sf
