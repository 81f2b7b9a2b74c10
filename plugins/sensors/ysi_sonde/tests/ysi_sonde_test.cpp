// The ysi_sonde plugin, 6-series format, against hand-checked lines (docs/ysi-sonde.md
// §2: the LAVC1010 header block and the 0610SB6W comma/quoted variant verbatim, the
// MBARI Report-setup order for a headerless stream).

#include <gtest/gtest.h>

#include <string>

#include "ysi_test_support.hpp"

namespace sf {
namespace {

using test::names_of;
using test::param;
using test::Sonde;

// Parsed values are the printed decimals: only double rounding remains, scaled by
// the unit conversion (×1000 for mS/cm → uS/cm).
constexpr double kTol = 1e-9;
constexpr double kTolMicro = 1e-6;
constexpr TimeNs kT0 = 1'700'000'000 * kNsPerSecond;
constexpr TimeNs kMs = 1'000'000;

// docs/ysi-sonde.md §2 (twdb/sonde LAVC1010.txt), with the file's `===` rule.
constexpr const char* kLavcHeader =
    "=========================================================================\r\n"
    "    Date     Time  Temp SpCond  Cond    Sal   Depth ODOsat    ODO Battery\r\n"
    "   y/m/d hh:mm:ss     C  mS/cm mS/cm    ppt  meters      %   mg/L   volts\r\n"
    "-------------------------------------------------------------------------\r\n";
constexpr const char* kLavcLine = "10/10/04 15:00:31 23.76  20.19 19.71  12.05   0.870  101.5   8.01     5.4\r\n";
constexpr const char* kLavcLine2 = "10/10/04 16:00:31 23.99  20.19 19.80  12.05   0.875  100.0   7.86     5.4\r\n";

// docs/ysi-sonde.md §2 (0610SB6W.txt), with the file's quoted rule lines.
constexpr const char* kCommaBlock =
    "\"==========\",\"========\",\"=====\",\"======\",\"=====\",\"======\",\"=======\","
    "\"=======\"\r\n"
    "\"      Date\",\"    Time\",\" Temp\",\"SpCond\",\" Cond\",\"   Sal\",\"  Depth\","
    "\"Battery\"\r\n"
    "\"     y/m/d\",\"hh:mm:ss\",\"    C\",\" mS/cm\",\"mS/cm\",\"   ppt\",\" meters\","
    "\"  volts\"\r\n"
    "\"----------\",\"--------\",\"-----\",\"------\",\"-----\",\"------\",\"-------\","
    "\"-------\"\r\n"
    "2010/06/24,16:05:08,33.39,44.65,51.80,28.60,0.042,6.4\r\n";

void expect_lavc_values(const WaterQualitySample& s) {
  EXPECT_EQ(names_of(s), (std::vector<std::string>{"temperature", "specific_conductance", "conductivity", "salinity",
                                                   "depth", "do_saturation", "do_concentration", "battery"}));
  EXPECT_NEAR(param(s, "temperature").value, 23.76, kTol);
  EXPECT_EQ(param(s, "temperature").unit, "degC");
  EXPECT_NEAR(param(s, "specific_conductance").value, 20190.0, kTolMicro);
  EXPECT_EQ(param(s, "specific_conductance").unit, "uS/cm");
  EXPECT_NEAR(param(s, "conductivity").value, 19710.0, kTolMicro);
  EXPECT_NEAR(param(s, "salinity").value, 12.05, kTol);
  EXPECT_EQ(param(s, "salinity").unit, "PSU");
  EXPECT_NEAR(param(s, "depth").value, 0.870, kTol);
  EXPECT_EQ(param(s, "depth").unit, "m");
  EXPECT_NEAR(param(s, "do_saturation").value, 101.5, kTol);
  EXPECT_EQ(param(s, "do_saturation").unit, "%");
  EXPECT_NEAR(param(s, "do_concentration").value, 8.01, kTol);
  EXPECT_EQ(param(s, "do_concentration").unit, "mg/L");
  EXPECT_NEAR(param(s, "battery").value, 5.4, kTol);
  EXPECT_EQ(param(s, "battery").unit, "V");
}

TEST(YsiSixSeries, HeaderBlockAndLineGiveTheDocumentedValues) {
  Sonde run("latency_ms: 250");
  run.feed(kLavcHeader, kT0 - kNsPerSecond);
  run.feed(kLavcLine, kT0);
  ASSERT_EQ(run.ctx.measurements.size(), 1u);
  const Measurement& m = run.ctx.measurements[0];
  EXPECT_EQ(m.header.t_receive_ns, kT0);
  EXPECT_EQ(m.header.t_valid_ns, kT0 - 250 * kMs);  // receive time − latency, not the sonde clock
  expect_lavc_values(*m.get_if<WaterQualitySample>());
  EXPECT_EQ(run.ctx.error_count(), 0);
  EXPECT_EQ(run.log_lines_containing("columns from the sonde's header"), 1);
  EXPECT_TRUE(run.ctx.written.empty());  // six_series sends no commands
}

TEST(YsiSixSeries, CommaQuotedVariantWithFourDigitYear) {
  Sonde run("time_source: sonde");
  run.feed(kCommaBlock, kT0);
  const auto s = run.samples();
  ASSERT_EQ(s.size(), 1u);
  EXPECT_EQ(names_of(s[0]), (std::vector<std::string>{"temperature", "specific_conductance", "conductivity", "salinity",
                                                      "depth", "battery"}));
  EXPECT_NEAR(param(s[0], "temperature").value, 33.39, kTol);
  EXPECT_NEAR(param(s[0], "specific_conductance").value, 44650.0, kTolMicro);
  EXPECT_NEAR(param(s[0], "conductivity").value, 51800.0, kTolMicro);
  EXPECT_NEAR(param(s[0], "salinity").value, 28.60, kTol);
  EXPECT_NEAR(param(s[0], "depth").value, 0.042, kTol);
  EXPECT_NEAR(param(s[0], "battery").value, 6.4, kTol);
  EXPECT_EQ(run.ctx.measurements[0].header.t_valid_ns, *utc_to_ns(2010, 6, 24, 16, 5, 8));
  EXPECT_EQ(run.ctx.error_count(), 0);
}

TEST(YsiSixSeries, SondeTimeUsesTheUnitsLineDateOrderAndTheUtcOffset) {
  // The sonde clock runs 5 h behind UTC (a US Central daylight-time clock).
  Sonde run("time_source: sonde\nutc_offset_h: -5");
  run.feed(kLavcHeader);
  run.feed(kLavcLine, kT0);
  ASSERT_EQ(run.ctx.measurements.size(), 1u);
  EXPECT_EQ(run.ctx.measurements[0].header.t_valid_ns, *utc_to_ns(2010, 10, 4, 20, 0, 31));
  EXPECT_EQ(run.ctx.measurements[0].header.t_receive_ns, kT0);
}

TEST(YsiSixSeries, DateOrderFromTheHeaderOrTheOverride) {
  const std::string header =
      "    Date     Time  Temp\r\n"
      "   d/m/y hh:mm:ss     C\r\n";
  Sonde dmy("time_source: sonde");
  dmy.feed(header + "10/11/04 15:00:31 23.76\r\n");
  ASSERT_EQ(dmy.ctx.measurements.size(), 1u);
  EXPECT_EQ(dmy.ctx.measurements[0].header.t_valid_ns, *utc_to_ns(2004, 11, 10, 15, 0, 31));

  Sonde mdy("time_source: sonde\ndate_order: m/d/y");
  mdy.feed(header + "10/11/04 15:00:31 23.76\r\n");
  ASSERT_EQ(mdy.ctx.measurements.size(), 1u);
  EXPECT_EQ(mdy.ctx.measurements[0].header.t_valid_ns, *utc_to_ns(2004, 10, 11, 15, 0, 31));

  // Day 31 in month 11 does not exist: a malformed date, counted.
  Sonde bad("time_source: sonde");
  bad.feed(header + "31/11/04 15:00:31 23.76\r\n");
  EXPECT_TRUE(bad.samples().empty());
  EXPECT_EQ(bad.ctx.errors["malformed date"], 1);
}

TEST(YsiSixSeries, ConvertsFahrenheitKelvinMicroSiemensAndFeet) {
  Sonde run;
  run.feed(
      "    Date     Time  Temp  Temp  SpCond    Cond   Depth\r\n"
      "   m/d/y hh:mm:ss     F     K   uS/cm   mS/cm    feet\r\n"
      "06/16/06 12:45:35 77.00 298.15  1234.5   1.234   10.00\r\n");
  const auto s = run.samples();
  ASSERT_EQ(s.size(), 1u);
  ASSERT_EQ(s[0].parameters.size(), 5u);
  EXPECT_NEAR(s[0].parameters[0].value, 25.0, kTol);  // (77 − 32)·5/9
  EXPECT_EQ(s[0].parameters[0].unit, "degC");
  EXPECT_NEAR(s[0].parameters[1].value, 25.0, kTol);  // 298.15 − 273.15
  EXPECT_NEAR(param(s[0], "specific_conductance").value, 1234.5, kTol);
  EXPECT_NEAR(param(s[0], "conductivity").value, 1234.0, kTolMicro);
  EXPECT_NEAR(param(s[0], "depth").value, 3.048, kTol);
  EXPECT_EQ(param(s[0], "depth").unit, "m");
}

TEST(YsiSixSeries, RealHeaderWithBlankPhUnit) {
  // A real EcoWatch header (CMA pier, 2020): pH has no unit, the second pH is mV.
  Sonde run;
  run.feed(
      "  Date     Time  Temp SpCond   Cond  Resist   TDS    Sal   Press   Depth    pH      pH"
      "   Chl   Chl Turbid+ ODOsat    ODO Battery\r\n"
      "y/m/d hh:mm:ss     C  uS/cm  uS/cm  Ohm*cm   g/L    ppt    psia  meters            mV"
      "  ug/L   RFU     NTU      %   mg/L   volts\r\n"
      "20/11/14 10:00:00 15.21  51234  47012   19.52  33.30  33.71  14.912   0.310  7.95  -60.3"
      "   2.4   0.6     1.8   98.2   7.91    12.1\r\n");
  const auto s = run.samples();
  ASSERT_EQ(s.size(), 1u);
  EXPECT_EQ(run.ctx.error_count(), 0);
  EXPECT_NEAR(param(s[0], "specific_conductance").value, 51234.0, kTol);
  EXPECT_EQ(param(s[0], "resistivity").unit, "ohm*cm");
  EXPECT_NEAR(param(s[0], "resistivity").value, 19.52, kTol);
  EXPECT_NEAR(param(s[0], "tds").value, 33.30, kTol);
  EXPECT_EQ(param(s[0], "tds").unit, "g/L");
  EXPECT_NEAR(param(s[0], "pressure").value, 14.912, kTol);
  EXPECT_NEAR(param(s[0], "ph").value, 7.95, kTol);
  EXPECT_EQ(param(s[0], "ph").unit, "pH");
  EXPECT_NEAR(param(s[0], "ph_mv").value, -60.3, kTol);
  EXPECT_EQ(param(s[0], "ph_mv").unit, "mV");
  EXPECT_NEAR(param(s[0], "chlorophyll").value, 2.4, kTol);
  EXPECT_NEAR(param(s[0], "chlorophyll_rfu").value, 0.6, kTol);
  EXPECT_NEAR(param(s[0], "turbidity").value, 1.8, kTol);
  EXPECT_EQ(param(s[0], "turbidity").unit, "NTU");
  EXPECT_NEAR(param(s[0], "battery").value, 12.1, kTol);
}

TEST(YsiSixSeries, ANewHeaderMidStreamReplacesTheColumnMap) {
  Sonde run;
  run.feed(kLavcHeader);
  run.feed(kLavcLine);
  run.feed(
      "    Date     Time  Temp    pH      pH    Orp Turbid+\r\n"
      "   y/m/d hh:mm:ss     C            mV     mV     FNU\r\n"
      "-----------------------------------------------------\r\n"
      "10/10/04 17:00:31 24.30  8.15   -42.0  187.3     1.2\r\n");
  const auto s = run.samples();
  ASSERT_EQ(s.size(), 2u);
  expect_lavc_values(s[0]);
  EXPECT_EQ(names_of(s[1]), (std::vector<std::string>{"temperature", "ph", "ph_mv", "orp", "turbidity_fnu"}));
  EXPECT_NEAR(param(s[1], "orp").value, 187.3, kTol);
  EXPECT_NEAR(param(s[1], "turbidity_fnu").value, 1.2, kTol);
  EXPECT_EQ(param(s[1], "turbidity_fnu").unit, "FNU");
  EXPECT_EQ(run.log_lines_containing("column map replaced"), 1);
  // The old map is gone: a line in the old layout has the wrong column count.
  run.feed(kLavcLine2);
  EXPECT_EQ(run.samples().size(), 2u);
  EXPECT_EQ(run.ctx.errors["wrong column count"], 1);
  // The same header once more (a run restarted) changes nothing and logs nothing.
  run.feed(
      "    Date     Time  Temp    pH      pH    Orp Turbid+\r\n"
      "   y/m/d hh:mm:ss     C            mV     mV     FNU\r\n");
  EXPECT_EQ(run.log_lines_containing("column map replaced"), 1);
}

TEST(YsiSixSeries, HeaderlessStreamUsesTheConfiguredColumns) {
  // The MBARI Report setup of docs/ysi-sonde.md §2, its header disabled.
  Sonde run(R"(
time_source: sonde
columns:
  - {name: Date, unit: m/d/y}
  - {name: Time, unit: "hh:mm:ss"}
  - {name: Temp, unit: C}
  - {name: SpCond, unit: mS/cm}
  - {name: Sal, unit: ppt}
  - {name: DOsat, unit: "%"}
  - {name: DO, unit: mg/L}
  - {name: Depth, unit: meters}
  - {name: Battery, unit: volts}
)");
  run.feed("06/16/06 12:45:35 28.39  53.23  35.03  98.6   6.31   0.220    10.6\r\n");
  const auto s = run.samples();
  ASSERT_EQ(s.size(), 1u);
  EXPECT_EQ(names_of(s[0]), (std::vector<std::string>{"temperature", "specific_conductance", "salinity",
                                                      "do_saturation", "do_concentration", "depth", "battery"}));
  EXPECT_NEAR(param(s[0], "specific_conductance").value, 53230.0, kTolMicro);
  EXPECT_NEAR(param(s[0], "do_saturation").value, 98.6, kTol);
  EXPECT_NEAR(param(s[0], "do_concentration").value, 6.31, kTol);
  EXPECT_NEAR(param(s[0], "depth").value, 0.220, kTol);
  EXPECT_EQ(run.ctx.measurements[0].header.t_valid_ns, *utc_to_ns(2006, 6, 16, 12, 45, 35));
  EXPECT_EQ(run.ctx.error_count(), 0);
}

TEST(YsiSixSeries, WithoutHeaderOrColumnsDataIsCountedAndExplained) {
  Sonde run;
  run.feed(kLavcLine);
  run.feed(kLavcLine2);
  EXPECT_TRUE(run.samples().empty());
  EXPECT_EQ(run.ctx.errors["data line before any header"], 2);
  EXPECT_EQ(run.log_lines_containing("set `columns`"), 1);  // warned once
}

TEST(YsiSixSeries, BadLinesAreCountedAndSkipped) {
  Sonde run;
  run.feed(kLavcHeader);
  // Ignored silently: the prompt, menu text, the run screen's menu line, and the
  // "Stabilizing" countdown rewriting its line with a bare \r. Its exact screen is not
  // documented (docs/ysi-sonde.md §2 only names it): a line mentioning it is ignored
  // whatever its shape, even when it starts with a number.
  run.feed("#\r\n1-Run          5-System setup\r\n");
  run.feed("*** 1-LOG last sample   2-LOG ON/OFF, 3-Clean optics ***\r\n");
  run.feed("Stabilizing  10\rStabilizing   9\r  8 s Stabilizing\r\n");
  EXPECT_EQ(run.ctx.error_count(), 0);
  // Counted: 9 and 11 fields for 10 columns, a non-numeric value, the sonde's error
  // markers in data positions, an impossible time, a sonde error message.
  run.feed(
      "10/10/04 15:00:31 23.76  20.19 19.71  12.05   0.870  101.5   8.01\r\n"
      "10/10/04 15:00:31 23.76  20.19 19.71  12.05   0.870  101.5   8.01   5.4  1.0\r\n"
      "10/10/04 15:00:31 23.7x  20.19 19.71  12.05   0.870  101.5   8.01     5.4\r\n"
      "10/10/04 15:00:31 23.76  error 19.71  12.05   0.870  101.5   8.01     5.4\r\n"
      "10/10/04 15:00:31 23.76  20.19 19.71  12.05   *****  101.5   8.01     5.4\r\n"
      "10/10/04 15:00:31 23.76  20.19 19.71  12.05   0.870  -----   8.01     5.4\r\n"
      "10/10/04 25:00:31 23.76  20.19 19.71  12.05   0.870  101.5   8.01     5.4\r\n"
      "Sensor Error\r\n");
  EXPECT_TRUE(run.samples().empty());
  EXPECT_EQ(run.ctx.errors["wrong column count"], 2);
  EXPECT_EQ(run.ctx.errors["non-numeric value"], 1);
  EXPECT_EQ(run.ctx.errors["sonde error value"], 3);
  EXPECT_EQ(run.ctx.errors["malformed time"], 1);
  EXPECT_EQ(run.ctx.errors["sonde error message"], 1);
  EXPECT_EQ(run.ctx.error_count(), 8);
  run.feed(kLavcLine);  // the next good line still parses
  ASSERT_EQ(run.samples().size(), 1u);
  expect_lavc_values(run.samples()[0]);
}

TEST(YsiSixSeries, LaggedParametersBecomeEarlierMeasurements) {
  Sonde run(R"(
latency_ms: 100
lag_s: {do_concentration: 8, do_saturation: 8, temperature: 2.5, battery: 0}
)");
  run.feed(kLavcHeader);
  run.feed(kLavcLine, kT0);
  const auto& ms = run.ctx.measurements;
  ASSERT_EQ(ms.size(), 3u);
  // In time order: the 8 s group, the 2.5 s group, then the rest at t_receive − latency.
  EXPECT_EQ(ms[0].header.t_valid_ns, kT0 - 100 * kMs - 8 * kNsPerSecond);
  EXPECT_EQ(ms[1].header.t_valid_ns, kT0 - 100 * kMs - 2500 * kMs);
  EXPECT_EQ(ms[2].header.t_valid_ns, kT0 - 100 * kMs);
  for (const auto& m : ms) EXPECT_EQ(m.header.t_receive_ns, kT0);
  EXPECT_EQ(names_of(*ms[0].get_if<WaterQualitySample>()),
            (std::vector<std::string>{"do_saturation", "do_concentration"}));
  EXPECT_EQ(names_of(*ms[1].get_if<WaterQualitySample>()), (std::vector<std::string>{"temperature"}));
  EXPECT_EQ(names_of(*ms[2].get_if<WaterQualitySample>()),
            (std::vector<std::string>{"specific_conductance", "conductivity", "salinity", "depth", "battery"}));
  EXPECT_NEAR(param(*ms[0].get_if<WaterQualitySample>(), "do_concentration").value, 8.01, kTol);
}

// Every parameter of every measurement, with both times, for exact comparison.
std::string dump(const Sonde& run) {
  std::string out;
  for (const auto& m : run.ctx.measurements) {
    out += std::to_string(m.header.t_valid_ns) + "/" + std::to_string(m.header.t_receive_ns);
    for (const auto& p : m.get_if<WaterQualitySample>()->parameters)
      out += " " + p.name + "=" + std::to_string(p.value) + p.unit;
    out += "\n";
  }
  for (const auto& [reason, n] : run.ctx.errors) out += reason + ":" + std::to_string(n) + "\n";
  return out;
}

std::string replace_all(std::string s, const std::string& from, const std::string& to) {
  for (std::size_t i = s.find(from); i != std::string::npos; i = s.find(from, i + to.size()))
    s.replace(i, from.size(), to);
  return s;
}

TEST(YsiSixSeries, ByteAtATimeAndEveryLineEndGiveTheSameResult) {
  const std::string stream = std::string(kLavcHeader) + kLavcLine + "garbage 1 2\r\n" +
                             "10/10/04 16:00:31 23.99 x\r\n" + kLavcLine2 + kCommaBlock;
  Sonde whole;
  whole.feed(stream, kT0);
  ASSERT_EQ(whole.samples().size(), 3u);
  EXPECT_EQ(whole.ctx.error_count(), 1);
  const std::string expected = dump(whole);

  Sonde bytewise;
  bytewise.feed_bytewise(stream, kT0);
  EXPECT_EQ(dump(bytewise), expected);

  for (const char* end : {"\n", "\r"}) {
    Sonde other;
    other.feed(replace_all(stream, "\r\n", end), kT0);
    EXPECT_EQ(dump(other), expected) << "line end " << (end[0] == '\n' ? "\\n" : "\\r");
  }
}

TEST(YsiSixSeries, AReconnectDropsThePartialLine) {
  Sonde run;
  run.feed(kLavcHeader);
  run.feed("10/10/04 15:00:31 23.76  20.19 19.71");
  run.plugin.on_reconnect(run.ctx);
  run.feed(kLavcLine);
  ASSERT_EQ(run.samples().size(), 1u);  // the map survives, the fragment does not
  expect_lavc_values(run.samples()[0]);
  EXPECT_EQ(run.ctx.error_count(), 0);
}

}  // namespace
}  // namespace sf
