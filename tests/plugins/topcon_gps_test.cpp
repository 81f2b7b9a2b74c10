// The GPS parser against hand-checked sentences (protocols.md §A examples).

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

TEST(TopconGps, GgaAfterRmcGivesAFullyDatedFix) {
  NmeaGpsParser parser{NmeaGpsConfig{}};
  RecordingContext ctx;
  parser.feed(bytes_of(std::string(kRmc) + kGga), 555, ctx);
  const auto fixes = ctx.all<GnssFix>();
  ASSERT_EQ(fixes.size(), 1u);
  const GnssFix& f = fixes[0];
  EXPECT_NEAR(f.lat_deg, 44.0 + 4.14036 / 60.0, 1e-12);
  EXPECT_NEAR(f.lon_deg, -(121.0 + 18.85961 / 60.0), 1e-12);
  EXPECT_DOUBLE_EQ(f.height_msl_m, 1113.0);
  EXPECT_DOUBLE_EQ(f.height_m, 1113.0 - 21.3);  // ellipsoidal = MSL + geoid separation
  EXPECT_EQ(f.fix, FixType::gps);
  EXPECT_EQ(f.satellites, 12);
  EXPECT_DOUBLE_EQ(f.hdop, 0.98);
  // 2017-01-10 00:10:43 UTC.
  const Measurement& m = ctx.measurements.back();
  EXPECT_EQ(m.header.t_valid_ns, *utc_to_ns(2017, 1, 10, 0, 10, 43.0));
  EXPECT_EQ(m.header.t_receive_ns, 555);
  EXPECT_EQ(ctx.error_count(), 0);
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
  NmeaGpsParser parser{NmeaGpsConfig{}};
  RecordingContext ctx;
  parser.feed(bytes_of(nmea::with_checksum("GPRMC,120000.00,A,4629.4,N,00637.2,E,10.0,90.0,150626,,,A")), 0, ctx);
  const auto v = ctx.all<GnssVelocity>();
  ASSERT_EQ(v.size(), 1u);
  EXPECT_NEAR(v[0].speed_mps, 10.0 * 1852.0 / 3600.0, 1e-12);
  EXPECT_NEAR(v[0].v_ned_mps.x(), 0.0, 1e-9);
  EXPECT_NEAR(v[0].v_ned_mps.y(), 10.0 * 1852.0 / 3600.0, 1e-12);
  EXPECT_FALSE(v[0].has_vertical);
  EXPECT_EQ(ctx.measurements[0].header.t_valid_ns, *utc_to_ns(2026, 6, 15, 12, 0, 0));
}

TEST(TopconGps, FixesWaitForTheDateThenComeOutInOrder) {
  NmeaGpsParser parser{NmeaGpsConfig{}};
  RecordingContext ctx;
  // Just before midnight, then RMC just after it: the first fix is the previous day.
  parser.feed(bytes_of(nmea::with_checksum("GPGGA,235959.80,4629.4,N,00637.2,E,1,9,1.0,372.0,M,49.5,M,,")), 0, ctx);
  EXPECT_TRUE(ctx.measurements.empty());
  parser.feed(bytes_of(nmea::with_checksum("GPRMC,000000.00,A,4629.4,N,00637.2,E,0.0,,160626,,,A")), 0, ctx);
  ASSERT_EQ(ctx.measurements.size(), 2u);
  EXPECT_EQ(ctx.measurements[0].header.t_valid_ns, *utc_to_ns(2026, 6, 15, 23, 59, 59.8));
  EXPECT_EQ(ctx.measurements[1].header.t_valid_ns, *utc_to_ns(2026, 6, 16, 0, 0, 0));
  // The date rolls over at the next midnight without another RMC.
  parser.feed(bytes_of(nmea::with_checksum("GPGGA,235959.00,4629.4,N,00637.2,E,1,9,1.0,372.0,M,49.5,M,,")), 0, ctx);
  parser.feed(bytes_of(nmea::with_checksum("GPGGA,000001.00,4629.4,N,00637.2,E,1,9,1.0,372.0,M,49.5,M,,")), 0, ctx);
  ASSERT_EQ(ctx.measurements.size(), 4u);
  EXPECT_EQ(ctx.measurements[3].header.t_valid_ns, *utc_to_ns(2026, 6, 17, 0, 0, 1));
}

TEST(TopconGps, WithoutAnyDateTheHostClockDatesFixes) {
  NmeaGpsConfig config;
  config.max_undated_fixes = 2;
  NmeaGpsParser parser{config};
  RecordingContext ctx;
  const TimeNs host = *utc_to_ns(2026, 6, 15, 12, 0, 1.5);
  for (int i = 0; i < 3; ++i)
    parser.feed(bytes_of(nmea::with_checksum("GPGGA,120000.00,4629.4,N,00637.2,E,1,9,1.0,372.0,M,49.5,M,,")), host, ctx);
  ASSERT_EQ(ctx.measurements.size(), 3u);
  EXPECT_EQ(ctx.measurements[0].header.t_valid_ns, *utc_to_ns(2026, 6, 15, 12, 0, 0));
  EXPECT_EQ(ctx.log_.lines.size(), 2u);  // the first fix type, and one warning about dating
}

TEST(TopconGps, NoFixSentenceIsNeitherAnErrorNorAMeasurement) {
  NmeaGpsParser parser{NmeaGpsConfig{}};
  RecordingContext ctx;
  parser.feed(bytes_of("$GPGGA,,,,,,0,,,,M,,M,,*66\r\n"), 0, ctx);
  EXPECT_TRUE(ctx.measurements.empty());
  EXPECT_EQ(ctx.error_count(), 0);
}

TEST(TopconGps, AnyTalkerIsAccepted) {
  for (std::string talker : {"GP", "GN", "GL", "GA", "GB", "BD"}) {
    NmeaGpsParser parser{NmeaGpsConfig{}};
    RecordingContext ctx;
    parser.feed(bytes_of(nmea::with_checksum(talker + "RMC,120000.00,A,4629.4,N,00637.2,E,0.0,,150626,,,A") +
                         nmea::with_checksum(talker + "GGA,120000.00,4629.4,N,00637.2,E,2,9,1.0,372.0,M,49.5,M,1.2,0031")),
                0, ctx);
    EXPECT_EQ(ctx.all<GnssFix>().size(), 1u) << talker;
  }
}

TEST(TopconGps, BadInputIsCountedAndTheNextGoodSentenceSurvives) {
  NmeaGpsParser parser{NmeaGpsConfig{}};
  RecordingContext ctx;
  std::string input = kRmc;
  input += "$GNGGA,001043.00,4404.14036,N,12118.85961,W,1,12,0.98,1113.0,M,-21.3,M,,*48\r\n";  // bad checksum
  input += nmea::with_checksum("GNGGA,001043.20,4404.1x036,N,12118.85961,W,1,12,0.98,1113.0,M,-21.3,M,,");
  input += nmea::with_checksum("GNGGA,001043.40,,N,12118.85961,W,1,12,0.98,1113.0,M,-21.3,M,,");  // empty lat
  input += nmea::with_checksum("GNGGA,001043.60,4404.14036,N");                                    // short
  input += nmea::with_checksum("GNGGA,001043.80,4404.14036,N,12118.85961,W,9,12,0.98,1113.0,M,-21.3,M,,");
  input += "\x00\x13\xff\xfe garbage \x80";
  input += "$GNGGA,001044.00,4404.14036,N,121";  // cut off …
  input += kGga;                                 // … by the next sentence
  parser.feed(bytes_of(input), 0, ctx);
  EXPECT_EQ(ctx.errors["bad checksum"], 1);
  EXPECT_EQ(ctx.errors["GGA with a missing or malformed time, position or altitude"], 2);
  EXPECT_EQ(ctx.errors["GGA with too few fields"], 1);
  EXPECT_EQ(ctx.errors["GGA with a bad fix quality"], 1);
  EXPECT_EQ(ctx.errors["truncated sentence"], 1);
  EXPECT_EQ(ctx.error_count(), 6);
  ASSERT_EQ(ctx.all<GnssFix>().size(), 1u);
  EXPECT_NEAR(ctx.all<GnssFix>()[0].lat_deg, 44.0 + 4.14036 / 60.0, 1e-12);
}

TEST(TopconGps, OneByteAtATimeEqualsAllAtOnce) {
  const std::string input = std::string(kRmc) + kGga + kRmc + kGga;
  NmeaGpsParser whole{NmeaGpsConfig{}}, bytewise{NmeaGpsConfig{}};
  RecordingContext a, b;
  whole.feed(bytes_of(input), 0, a);
  for (char c : input) bytewise.feed(bytes_of(std::string_view(&c, 1)), 0, b);
  ASSERT_EQ(a.measurements.size(), b.measurements.size());
  for (std::size_t i = 0; i < a.measurements.size(); ++i)
    EXPECT_EQ(a.measurements[i].header.t_valid_ns, b.measurements[i].header.t_valid_ns);
}

std::string gga(const std::string& tod, int quality = 1) {
  return nmea::with_checksum("GPGGA," + tod + ",4629.4,N,00637.2,E," + std::to_string(quality) +
                             ",9,1.0,372.0,M,49.5,M,,");
}
const std::string kRmcDate = nmea::with_checksum("GPRMC,120000.00,A,4629.4,N,00637.2,E,0.0,,150626,,,A");

TEST(TopconGps, GstGivesTheFixCovarianceInPreferenceToHdop) {
  NmeaGpsParser parser{NmeaGpsConfig{}};
  RecordingContext ctx;
  parser.feed(bytes_of(kRmcDate), 0, ctx);
  // Given a receiver that sends GST after GGA: the very first fix cannot know a
  // GST will follow, so it goes out at once with the HDOP covariance;
  parser.feed(bytes_of(gga("120000.00") + nmea::with_checksum("GPGST,120000.00,1.5,,,,5,5,5")), 0, ctx);
  ASSERT_EQ(ctx.all<GnssFix>().size(), 1u);
  EXPECT_FALSE(ctx.all<GnssFix>()[0].cov_from_receiver);
  // from then on each fix waits for its GST (sigma lat 0.9, lon 0.5, alt 0.8 m).
  ctx.measurements.clear();
  parser.feed(bytes_of(gga("120000.20") + nmea::with_checksum("GPGST,120000.20,1.5,,,,0.9,0.5,0.8")), 0, ctx);
  auto fixes = ctx.all<GnssFix>();
  ASSERT_EQ(fixes.size(), 1u);
  EXPECT_TRUE(fixes[0].cov_from_receiver);
  EXPECT_NEAR(fixes[0].cov_ned_m2(0, 0), 0.81, 1e-12);
  EXPECT_NEAR(fixes[0].cov_ned_m2(1, 1), 0.25, 1e-12);
  EXPECT_NEAR(fixes[0].cov_ned_m2(2, 2), 0.64, 1e-12);
  EXPECT_EQ(fixes[0].cov_ned_m2(0, 1), 0.0);
  // when the next fix waits for its GST, it is held; a GST-less epoch is released by the next one,
  parser.feed(bytes_of(gga("120000.40")), 0, ctx);
  EXPECT_EQ(ctx.all<GnssFix>().size(), 1u);
  parser.feed(bytes_of(gga("120000.60") + nmea::with_checksum("GPGST,120000.60,1.5,,,,0.3,0.3,0.6")), 0, ctx);
  fixes = ctx.all<GnssFix>();
  ASSERT_EQ(fixes.size(), 3u);
  EXPECT_FALSE(fixes[1].cov_from_receiver);  // 12:00:00.40 fell back to HDOP
  EXPECT_TRUE(fixes[2].cov_from_receiver);
  EXPECT_NEAR(fixes[2].cov_ned_m2(0, 0), 0.09, 1e-12);
  EXPECT_EQ(ctx.measurements.back().header.t_valid_ns, *utc_to_ns(2026, 6, 15, 12, 0, 0.6));
}

TEST(TopconGps, GstEllipseGivesTheNorthEastCorrelation) {
  NmeaGpsParser parser{NmeaGpsConfig{}};
  RecordingContext ctx;
  // Ellipse 2 m × 1 m with its major axis 45° from north: correlation (4−1)/(4+1) = 0.6.
  parser.feed(bytes_of(kRmcDate + nmea::with_checksum("GPGST,120000.20,1.5,2.0,1.0,45.0,1.0,1.0,2.0") +
                       gga("120000.20")),
              0, ctx);
  const auto fixes = ctx.all<GnssFix>();
  ASSERT_EQ(fixes.size(), 1u);
  EXPECT_NEAR(fixes[0].cov_ned_m2(0, 1), 0.6, 1e-12);
  EXPECT_NEAR(fixes[0].cov_ned_m2(1, 0), 0.6, 1e-12);
  EXPECT_NEAR(fixes[0].cov_ned_m2(0, 0), 1.0, 1e-12);
}

TEST(TopconGps, GsaVdopSetsTheVerticalSigma) {
  NmeaGpsParser parser{NmeaGpsConfig{}};
  RecordingContext ctx;
  parser.feed(bytes_of(kRmcDate + nmea::with_checksum("GNGSA,A,3,13,12,22,19,08,21,,,,,,,1.05,0.64,2.00,4") +
                       gga("120000.20")),
              0, ctx);
  const auto fixes = ctx.all<GnssFix>();
  ASSERT_EQ(fixes.size(), 1u);
  EXPECT_NEAR(std::sqrt(fixes[0].cov_ned_m2(2, 2)), 2.00 * 3.5, 1e-9);  // VDOP × UERE
}

TEST(TopconGps, VtgInBothFormsAndOnlyOneVelocitySource) {
  {
    NmeaGpsParser parser{NmeaGpsConfig{}};
    RecordingContext ctx;
    // VTG first: it becomes the velocity source and RMC's speed is not fused twice.
    parser.feed(bytes_of(gga("120000.00") + "$GPVTG,220.86,T,,M,2.550,N,4.724,K,A*34\r\n" + kRmcDate), 0, ctx);
    parser.feed(bytes_of(nmea::with_checksum("GPVTG,90.0,T,,M,2.0,N,3.704,K,A") + kRmcDate), 0, ctx);
    const auto v = ctx.all<GnssVelocity>();
    ASSERT_EQ(v.size(), 1u);  // the first VTG came before any date; the second one counts
    EXPECT_NEAR(v[0].course_deg, 90.0, 1e-12);
    EXPECT_NEAR(v[0].v_ned_mps.y(), 2.0 * 1852.0 / 3600.0, 1e-12);
  }
  {
    NmeaGpsConfig config;
    config.velocity_from = "VTG";
    NmeaGpsParser parser{config};
    RecordingContext ctx;
    parser.feed(bytes_of(kRmcDate + nmea::with_checksum("GPVTG,180.0,000.0,5.0,9.26")), 0, ctx);  // pre-3.01
    const auto v = ctx.all<GnssVelocity>();
    ASSERT_EQ(v.size(), 1u);
    EXPECT_NEAR(v[0].v_ned_mps.x(), -5.0 * 1852.0 / 3600.0, 1e-12);
  }
}

TEST(TopconGps, FixTypeChangesAreReported) {
  NmeaGpsParser parser{NmeaGpsConfig{}};
  RecordingContext ctx;
  parser.feed(bytes_of(kRmcDate + gga("120000.20", 4) + gga("120000.40", 5) + gga("120000.60", 5)), 0, ctx);
  const auto fixes = ctx.all<GnssFix>();
  ASSERT_EQ(fixes.size(), 3u);
  EXPECT_EQ(fixes[0].fix, FixType::rtk_fixed);
  EXPECT_EQ(fixes[1].fix, FixType::rtk_float);
  EXPECT_LT(fixes[0].cov_ned_m2(0, 0), fixes[1].cov_ned_m2(0, 0));
  const auto& lines = ctx.log_.lines;
  EXPECT_EQ(std::count(lines.begin(), lines.end(), "first fix type: rtk_fixed"), 1);
  EXPECT_EQ(std::count(lines.begin(), lines.end(), "fix type rtk_fixed → rtk_float"), 1);
  EXPECT_EQ(std::count_if(lines.begin(), lines.end(), [](const std::string& l) { return l.find("fix type") != std::string::npos; }), 2);
}

}  // namespace
}  // namespace sf

namespace sf {
namespace {

TEST(TopconGps, ADualAntennaHeadingIsAnAttitudeOfItsEpoch) {
  // Given a dual-antenna receiver's HDT after the epoch's GGA (the example of
  // protocols.md: $GPHDT,274.07,T*03),
  NmeaGpsConfig config;
  config.sigma_heading_deg = 0.15;
  NmeaGpsParser parser{config};
  test::RecordingContext ctx;
  parser.feed(test::bytes_of(nmea::with_checksum("GPRMC,120000.00,A,4629.4,N,00637.2,E,0.0,,150626,,,A") +
                             nmea::with_checksum("GPGGA,120000.20,4629.4,N,00637.2,E,1,12,0.9,372.0,M,49.5,M,,") +
                             "$GPHDT,274.07,T*03\r\n"),
              0, ctx);
  // when it is parsed, then it is a heading dated at the epoch, with the σ configured.
  const auto headings = ctx.all<Attitude>();
  ASSERT_EQ(headings.size(), 1u);
  EXPECT_DOUBLE_EQ(headings[0].heading_true_deg, 274.07);
  EXPECT_DOUBLE_EQ(headings[0].sigma_heading_deg, 0.15);
  EXPECT_EQ(ctx.measurements.back().header.t_valid_ns, *utc_to_ns(2026, 6, 15, 12, 0, 0.2));
  EXPECT_EQ(ctx.error_count(), 0);
}

TEST(TopconGps, ThsCountsOnlyWhenValidAndNeverBesideHdt) {
  NmeaGpsParser parser{NmeaGpsConfig{}};
  test::RecordingContext ctx;
  const std::string epoch = nmea::with_checksum("GPRMC,120000.00,A,4629.4,N,00637.2,E,0.0,,150626,,,A");
  // THS first (it becomes the heading source), then V (not valid), A, and an HDT
  // of the same epoch, which would fuse the heading twice.
  parser.feed(test::bytes_of(epoch + nmea::with_checksum("GPTHS,10.5,V") + nmea::with_checksum("GPTHS,11.5,A") +
                             nmea::with_checksum("GPHDT,11.4,T") + nmea::with_checksum("GPTHS,,V")),
              0, ctx);
  const auto headings = ctx.all<Attitude>();
  ASSERT_EQ(headings.size(), 1u);
  EXPECT_DOUBLE_EQ(headings[0].heading_true_deg, 11.5);
  // A malformed heading is a counted error.
  parser.feed(test::bytes_of(nmea::with_checksum("GPTHS,abc,A")), 0, ctx);
  EXPECT_EQ(ctx.error_count(), 1);
}

}  // namespace
}  // namespace sf
