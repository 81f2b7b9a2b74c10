// The simulator's compass writer (core/tools/sim/compass_writer) read back by the
// plugin's parser: the values written come out, within the printed precision.

#include <gtest/gtest.h>

#include <string>

#include "compass_config.hpp"
#include "nmea_compass_parser.hpp"
#include "recording_context.hpp"
#include "sim/compass_writer.hpp"

namespace sf {
namespace {

using test::bytes_of;
using test::RecordingContext;

// One decimal printed: a value is off by at most half a unit of the last digit.
constexpr double kPrintedTolDeg = 0.05 + 1e-9;

std::vector<Attitude> parse(const std::string& yaml, const std::vector<std::string>& lines, RecordingContext& ctx) {
  NmeaCompassParser parser(compass_config_from_yaml(YamlNode{YAML::Load(yaml), "compass.yaml", "params"}));
  for (const auto& line : lines) {
    EXPECT_TRUE(line.ends_with("\r\n")) << line;
    parser.feed(bytes_of(line), 0, ctx);
  }
  return ctx.all<Attitude>();
}

TEST(CompassWriter, WritesTheDocumentedExampleLines) {
  // docs/compass.md §3, §4, §5.
  EXPECT_EQ(sim::hdg_sentence(271.1, 10.7, -12.2), "$HCHDG,271.1,10.7,E,12.2,W*52\r\n");
  EXPECT_EQ(sim::hdg_sentence(234.6, std::nullopt, 1.3, "SD"), "$SDHDG,234.6,,,1.3,E*34\r\n");
  EXPECT_EQ(sim::hdt_sentence(86.2), "$HCHDT,86.2,T*15\r\n");
  EXPECT_EQ(sim::ptnthpr_sentence(85.9, -0.9, 0.8), "$PTNTHPR,85.9,N,-0.9,N,0.8,N*2C\r\n");
  EXPECT_EQ(sim::ptnthpr_sentence(0.0, -1.5, 0.0, 'N', 'N', 'P'), "$PTNTHPR,,N,-1.5,N,,P*03\r\n");
  EXPECT_EQ(sim::os5000_line(320.5, 0.2, -18.3, 19.0), "$C320.5P0.2R-18.3T19.0*3C\r\n");
}

TEST(CompassWriter, EveryLineParsesBackToTheValuesWritten) {
  const double heading_deg = 123.456, pitch_deg = -4.321, roll_deg = 7.654;

  RecordingContext hdg_ctx;
  const auto hdg = parse("heading_from: HDG", {sim::hdg_sentence(heading_deg, 2.34, -5.67, "HE")}, hdg_ctx);
  ASSERT_EQ(hdg.size(), 1u);
  // Three printed values, each within half a unit of the last digit.
  EXPECT_NEAR(hdg[0].heading_true_deg, heading_deg + 2.34 - 5.67, 3 * kPrintedTolDeg);

  RecordingContext hdt_ctx;
  const auto hdt = parse("heading_from: HDT",
                         {sim::xdr_pitch_roll_sentence(pitch_deg, roll_deg), sim::hdt_sentence(heading_deg)}, hdt_ctx);
  ASSERT_EQ(hdt.size(), 1u);
  EXPECT_NEAR(hdt[0].heading_true_deg, heading_deg, kPrintedTolDeg);
  ASSERT_TRUE(hdt[0].pitch_deg && hdt[0].roll_deg);
  EXPECT_NEAR(*hdt[0].pitch_deg, pitch_deg, kPrintedTolDeg);
  EXPECT_NEAR(*hdt[0].roll_deg, roll_deg, kPrintedTolDeg);

  RecordingContext hdm_ctx;
  const auto hdm = parse("declination_deg: 0", {sim::hdm_sentence(heading_deg)}, hdm_ctx);
  ASSERT_EQ(hdm.size(), 1u);
  EXPECT_NEAR(hdm[0].heading_true_deg, heading_deg, kPrintedTolDeg);

  RecordingContext hpr_ctx;
  const auto hpr =
      parse("declination_deg: 0", {sim::ptnthpr_sentence(heading_deg, pitch_deg, roll_deg, 'N', 'O', 'N')}, hpr_ctx);
  ASSERT_EQ(hpr.size(), 1u);
  EXPECT_NEAR(hpr[0].heading_true_deg, heading_deg, kPrintedTolDeg);
  EXPECT_NEAR(*hpr[0].pitch_deg, pitch_deg, kPrintedTolDeg);
  EXPECT_NEAR(*hpr[0].roll_deg, roll_deg, kPrintedTolDeg);

  RecordingContext os_ctx;
  const auto os = parse("declination_deg: 0", {sim::os5000_line(heading_deg, pitch_deg, roll_deg, 21.5)}, os_ctx);
  ASSERT_EQ(os.size(), 1u);
  EXPECT_NEAR(os[0].heading_true_deg, heading_deg, kPrintedTolDeg);
  EXPECT_NEAR(*os[0].pitch_deg, pitch_deg, kPrintedTolDeg);
  EXPECT_NEAR(*os[0].roll_deg, roll_deg, kPrintedTolDeg);

  for (const auto* ctx : {&hdg_ctx, &hdt_ctx, &hdm_ctx, &hpr_ctx, &os_ctx}) EXPECT_EQ(ctx->error_count(), 0);
}

TEST(CompassWriter, HeadingsNearNorthStayInRange) {
  // 359.97 rounds to 360.0, which a compass never prints: the writer sends 0.0.
  EXPECT_EQ(sim::hdt_sentence(359.97).substr(0, 13), "$HCHDT,0.0,T*");
  EXPECT_EQ(sim::hdm_sentence(-0.01).substr(0, 13), "$HCHDM,0.0,M*");
  RecordingContext ctx;
  const auto a = parse("", {sim::hdt_sentence(359.94)}, ctx);
  ASSERT_EQ(a.size(), 1u);
  EXPECT_NEAR(a[0].heading_true_deg, 359.9, 1e-9);
}

TEST(CompassWriter, PtnthprAlarmNullsTheHeadingAndIsRefused) {
  RecordingContext ctx;
  const auto a = parse("", {sim::ptnthpr_sentence(90.0, 1.0, 2.0, 'P', 'N', 'N')}, ctx);
  EXPECT_TRUE(a.empty());
  EXPECT_EQ(ctx.errors["PTNTHPR alarm"], 1);
}

}  // namespace
}  // namespace sf
