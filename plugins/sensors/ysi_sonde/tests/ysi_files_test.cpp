// The files survey groups bring from YSI software (docs/ysi-sonde.md §4):
// EcoWatch CSV exports, KorEXO CSV exports in UTF-16, spreadsheet re-saves, and what
// becomes of every line. The sample files in tests/files/ were written for these
// tests from the layouts the docs describe; their values are checked here one by one.

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <string>

#include "ysi_test_support.hpp"

namespace sf {
namespace {

using test::names_of;
using test::param;
using test::Sonde;

// Parsed values are the printed decimals: only double rounding remains, scaled by
// the unit conversion (×1000 for mS → uS/cm).
constexpr double kTol = 1e-9;
constexpr double kTolMicro = 1e-6;

std::string file_bytes(const std::string& name) {
  std::ifstream in(std::string(YSI_TEST_FILES_DIR) + "/" + name, std::ios::binary);
  EXPECT_TRUE(in) << name;
  return {std::istreambuf_iterator<char>(in), {}};
}

std::string utf16(std::string_view ascii, bool little_endian, bool bom) {
  std::string out;
  if (bom) out += little_endian ? "\xFF\xFE" : "\xFE\xFF";
  for (char c : ascii) {
    out += little_endian ? std::string{c, '\0'} : std::string{'\0', c};
  }
  return out;
}

TEST(YsiFiles, EcoWatchCsvExportGivesEveryValueInCanonicalUnits) {
  Sonde run("time_source: sonde\nutc_offset_h: -4");
  run.feed(file_bytes("ecowatch_survey.csv"));
  run.plugin.stop(run.ctx);
  const auto s = run.samples();
  ASSERT_EQ(s.size(), 4u);
  EXPECT_EQ(run.ctx.error_count(), 0);
  // 09:15:00 on the sonde's clock, 4 h behind UTC.
  EXPECT_EQ(run.ctx.measurements[0].header.t_valid_ns, *utc_to_ns(2021, 6, 14, 13, 15, 0));
  EXPECT_EQ(run.ctx.measurements[3].header.t_valid_ns, *utc_to_ns(2021, 6, 14, 13, 15, 30));
  EXPECT_EQ(names_of(s[0]),
            (std::vector<std::string>{"temperature", "specific_conductance", "conductivity", "resistivity", "tds",
                                      "salinity", "pressure_relative", "depth", "ph", "ph_mv", "chlorophyll",
                                      "chlorophyll_rfu", "turbidity", "do_saturation", "do_concentration", "battery"}));
  EXPECT_NEAR(param(s[0], "specific_conductance").value, 412.0, kTol);  // "uS"
  EXPECT_EQ(param(s[0], "specific_conductance").unit, "uS/cm");
  EXPECT_NEAR(param(s[0], "conductivity").value, 372.0, kTolMicro);  // 0.372 "mS"
  EXPECT_EQ(param(s[0], "conductivity").unit, "uS/cm");
  EXPECT_NEAR(param(s[0], "resistivity").value, 2688.2, kTol);
  EXPECT_EQ(param(s[0], "resistivity").unit, "ohm*cm");
  EXPECT_NEAR(param(s[0], "pressure_relative").value, 0.412, kTol);
  EXPECT_EQ(param(s[0], "pressure_relative").unit, "psi");
  EXPECT_NEAR(param(s[2], "depth").value, 1.057, kTol);
  EXPECT_NEAR(param(s[2], "ph_mv").value, -51.6, kTol);
  // The last row has no SpCond reading: that parameter is missing, the rest are there.
  EXPECT_EQ(s[3].parameters.size(), 15u);
  EXPECT_NEAR(param(s[3], "battery").value, 12.1, kTol);
  EXPECT_EQ(run.log_lines_containing("6 lines: 4 samples, 2 header"), 1);
}

void expect_korexo_values(const Sonde& run) {
  const auto s = run.samples();
  ASSERT_EQ(s.size(), 6u);
  EXPECT_EQ(run.ctx.error_count(), 0);
  // The Time (Fract. Sec) column adds the half second the Time column truncates.
  EXPECT_EQ(run.ctx.measurements[0].header.t_valid_ns, *utc_to_ns(2021, 6, 14, 9, 15, 0.0));
  EXPECT_EQ(run.ctx.measurements[1].header.t_valid_ns, *utc_to_ns(2021, 6, 14, 9, 15, 0.5));
  EXPECT_EQ(run.ctx.measurements[5].header.t_valid_ns, *utc_to_ns(2021, 6, 14, 9, 15, 2.5));
  EXPECT_EQ(names_of(s[0]), (std::vector<std::string>{"chlorophyll_rfu",
                                                      "chlorophyll",
                                                      "conductivity",
                                                      "depth",
                                                      "fdom_qsu",
                                                      "fdom_rfu",
                                                      "nlf_conductivity",
                                                      "do_saturation",
                                                      "do_local",
                                                      "do_concentration",
                                                      "pressure",
                                                      "salinity",
                                                      "specific_conductance",
                                                      "phycocyanin_rfu",
                                                      "phycocyanin",
                                                      "tds",
                                                      "turbidity_fnu",
                                                      "tss",
                                                      "wiper",
                                                      "ph",
                                                      "ph_mv",
                                                      "temperature",
                                                      "vertical_position",
                                                      "battery",
                                                      "cable_power"}));
  const auto& first = s[0];
  EXPECT_NEAR(param(first, "chlorophyll").value, 4.25, kTol);
  EXPECT_EQ(param(first, "chlorophyll").unit, "ug/L");  // from "µg/L" in UTF-16
  EXPECT_NEAR(param(first, "conductivity").value, 401.1, kTol);
  EXPECT_EQ(param(first, "conductivity").unit, "uS/cm");
  EXPECT_NEAR(param(first, "nlf_conductivity").value, 394.5, kTol);
  EXPECT_NEAR(param(first, "do_local").value, 97.8, kTol);
  EXPECT_NEAR(param(first, "pressure").value, 0.412, kTol);
  EXPECT_EQ(param(first, "pressure").unit, "psia");
  EXPECT_NEAR(param(first, "tds").value, 0.271, kTol);  // 271 mg/L
  EXPECT_EQ(param(first, "tds").unit, "g/L");
  EXPECT_NEAR(param(first, "tss").value, 2.9, kTol);
  EXPECT_NEAR(param(first, "phycocyanin").value, 0.46, kTol);
  EXPECT_NEAR(param(first, "fdom_qsu").value, 11.5, kTol);
  EXPECT_NEAR(param(first, "temperature").value, 18.42, kTol);  // "Temp °C"
  EXPECT_EQ(param(first, "temperature").unit, "degC");
  EXPECT_NEAR(param(first, "cable_power").value, 11.9, kTol);
  EXPECT_NEAR(param(s[5], "depth").value, 1.414, kTol);
}

TEST(YsiFiles, KorExoUtf16ExportWithItsPreambleGivesEveryValueAndTime) {
  Sonde run("time_source: sonde");
  run.feed(file_bytes("korexo_export_utf16le.csv"));
  run.plugin.stop(run.ctx);
  expect_korexo_values(run);
  EXPECT_EQ(run.log_lines_containing("text read as UTF-16LE (byte-order mark)"), 1);
  // sep=, the title, FILE CREATED, MEAN VALUE, STANDARD DEVIATION, SENSOR SERIAL NUMBER.
  EXPECT_EQ(run.log_lines_containing("13 lines: 6 samples, 1 header, 6 file preamble"), 1);
}

TEST(YsiFiles, KorExoExportSplitAtEveryByteReadsTheSame) {
  Sonde run("time_source: sonde");
  run.feed_bytewise(file_bytes("korexo_export_utf16le.csv"));
  run.plugin.stop(run.ctx);
  expect_korexo_values(run);
}

TEST(YsiFiles, TheSameExportInUtf8WithOrWithoutBomAndUtf16BigEndian) {
  // The UTF-16 file's text, re-encoded three ways, decodes to the same samples.
  const std::string bytes = file_bytes("korexo_export_utf16le.csv");
  std::u16string units;
  for (std::size_t i = 2; i + 1 < bytes.size(); i += 2)
    units +=
        static_cast<char16_t>(static_cast<unsigned char>(bytes[i]) | static_cast<unsigned char>(bytes[i + 1]) << 8);
  std::string utf8, be = "\xFE\xFF";
  for (const char16_t u : units) {
    be += static_cast<char>(u >> 8);
    be += static_cast<char>(u & 0xFF);
    if (u < 0x80) {
      utf8 += static_cast<char>(u);
    } else {  // the file holds only µ and ° beyond ASCII
      utf8 += static_cast<char>(0xC0 | u >> 6);
      utf8 += static_cast<char>(0x80 | (u & 0x3F));
    }
  }
  for (const std::string& text : {utf8, "\xEF\xBB\xBF" + utf8, be}) {
    Sonde run("time_source: sonde");
    run.feed(text);
    expect_korexo_values(run);
  }
}

TEST(YsiFiles, KorExoDateInTheOtherLocaleNamesTheOrderThatReadsIt) {
  Sonde run("time_source: sonde");
  run.feed("Date (MM/DD/YYYY),Time (HH:mm:ss),Temp °C\r\n13/11/2019,08:40:30,14.354\r\n");
  EXPECT_TRUE(run.samples().empty());
  EXPECT_EQ(run.ctx.errors["date not in the header's order"], 1);
  ASSERT_EQ(run.ctx.error_details.size(), 1u);
  EXPECT_NE(run.ctx.error_details[0].find("reads as d/m/y, not as m/d/y: set date_order: d/m/y"), std::string::npos);
  // With date_order set as the message says, the same line reads.
  Sonde fixed("time_source: sonde\ndate_order: d/m/y");
  fixed.feed("Date (MM/DD/YYYY),Time (HH:mm:ss),Temp °C\r\n13/11/2019,08:40:30,14.354\r\n");
  ASSERT_EQ(fixed.ctx.measurements.size(), 1u);
  EXPECT_EQ(fixed.ctx.measurements[0].header.t_valid_ns, *utc_to_ns(2019, 11, 13, 8, 40, 30));
}

TEST(YsiFiles, SpreadsheetResaveWithOneDateTimeColumnAndABom) {
  Sonde run("time_source: sonde");
  run.feed(
      "\xEF\xBB\xBF"
      "DateTime,Temp (\xC2\xB0"
      "C),SpCond (\xC2\xB5S/cm),ODO (mg/L),Notes\r\n"
      "2021-06-14 09:15:00,18.42,417.2,9.17,\r\n"
      "2021-06-14T09:15:10Z,18.44,417.5,9.16,start of transect\r\n");
  const auto s = run.samples();
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(run.ctx.error_count(), 0);
  EXPECT_EQ(run.ctx.measurements[1].header.t_valid_ns, *utc_to_ns(2021, 6, 14, 9, 15, 10));
  EXPECT_EQ(names_of(s[1]), (std::vector<std::string>{"temperature", "specific_conductance", "do_concentration"}));
  EXPECT_NEAR(param(s[1], "specific_conductance").value, 417.5, kTol);
}

TEST(YsiFiles, DateTimeWithTwelveHourClockAndANamesOnlyHeader) {
  Sonde run("time_source: sonde\ndate_order: m/d/y");
  run.feed(
      "Date Time,Temp,ODO\r\n"
      "6/14/2021 9:15:00 AM,18.42,9.17\r\n"
      "6/14/2021 12:00:05 AM,18.44,9.16\r\n"
      "6/14/2021 12:00:05 PM,18.44,9.16\r\n"
      "6/14/2021 1:30:00 PM,18.44,9.16\r\n");
  ASSERT_EQ(run.ctx.measurements.size(), 4u);
  EXPECT_EQ(run.ctx.measurements[0].header.t_valid_ns, *utc_to_ns(2021, 6, 14, 9, 15, 0));
  EXPECT_EQ(run.ctx.measurements[1].header.t_valid_ns, *utc_to_ns(2021, 6, 14, 0, 0, 5));
  EXPECT_EQ(run.ctx.measurements[2].header.t_valid_ns, *utc_to_ns(2021, 6, 14, 12, 0, 5));
  EXPECT_EQ(run.ctx.measurements[3].header.t_valid_ns, *utc_to_ns(2021, 6, 14, 13, 30, 0));
  // No units in the header: kept under their own names, as sent.
  EXPECT_EQ(names_of(run.samples()[0]), (std::vector<std::string>{"temp", "odo"}));
}

TEST(YsiFiles, DateTimeWithoutAnyDateOrderIsCountedWithTheFix) {
  Sonde run("time_source: sonde");
  run.feed("DateTime,Temp (C)\r\n06/14/2021 09:15:00,18.42\r\n");
  EXPECT_TRUE(run.samples().empty());
  EXPECT_EQ(run.ctx.errors["sonde date order unknown: set date_order"], 1);
}

TEST(YsiFiles, SemicolonSeparatorWithDecimalCommas) {
  Sonde run("time_source: sonde");
  run.feed(
      "sep=;\r\n"
      "Date (DD.MM.YYYY);Time (HH:mm:ss);Temp \xC2\xB0"
      "C;Cond \xC2\xB5S/cm;ODO % sat\r\n"
      "14.06.2021;09:15:00;18,42;401,1;97,3\r\n");
  const auto s = run.samples();
  ASSERT_EQ(s.size(), 1u);
  EXPECT_EQ(run.ctx.measurements[0].header.t_valid_ns, *utc_to_ns(2021, 6, 14, 9, 15, 0));
  EXPECT_NEAR(param(s[0], "temperature").value, 18.42, kTol);
  EXPECT_NEAR(param(s[0], "conductivity").value, 401.1, kTol);
  EXPECT_NEAR(param(s[0], "do_saturation").value, 97.3, kTol);
}

TEST(YsiFiles, NaAndEmptyFieldsAreMissingReadingsAndTextColumnsAreSkipped) {
  Sonde run;
  run.feed(
      "Date (MM/DD/YYYY),Time (HH:mm:ss),Site Name,Temp \xC2\xB0"
      "C,ODO mg/L,Probe ID\r\n"
      "06/14/2021,09:15:00,Lake Pier,18.42,NA,A1\r\n"
      "06/14/2021,09:15:01,,,9.17,A1\r\n"
      "06/14/2021,09:15:02,Lake Pier,NA,NA,A1\r\n");
  const auto s = run.samples();
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(names_of(s[0]), (std::vector<std::string>{"temperature"}));
  EXPECT_EQ(names_of(s[1]), (std::vector<std::string>{"do_concentration"}));
  EXPECT_EQ(run.ctx.errors["line without any value"], 1);
  // "Probe ID" is no parameter the table knows and holds text: said once, skipped.
  EXPECT_EQ(run.log_lines_containing("column 'Probe ID' holds text"), 1);
}

TEST(YsiFiles, TrailingEmptyFieldsOfASpreadsheetAreNotColumns) {
  Sonde run;
  run.feed("Date,Time,Temp,ODO\r\nm/d/y,hh:mm:ss,C,mg/L\r\n06/14/21,09:15:00,18.42,9.17,,\r\n");
  EXPECT_EQ(run.samples().size(), 1u);
  EXPECT_EQ(run.ctx.error_count(), 0);
}

// What a user sees when a whole file gives nothing: the summary line, then a hint.
std::string hint_for(std::string_view text, const std::string& yaml = "") {
  Sonde run(yaml);
  run.feed(text);
  run.plugin.stop(run.ctx);
  EXPECT_TRUE(run.samples().empty());
  return run.ctx.log_.lines.empty() ? "" : run.ctx.log_.lines.back();
}

TEST(YsiFiles, AFileThatGivesNothingSaysWhy) {
  EXPECT_NE(hint_for("06/14/21 09:15:00 18.42 9.17\r\n06/14/21 09:15:01 18.42 9.17\r\n")
                .find("2 data lines came before any header"),
            std::string::npos);
  EXPECT_NE(hint_for("Date,Time,Temp\r\nm/d/y,hh:mm:ss,C\r\n").find("a header but no data"), std::string::npos);
  EXPECT_NE(hint_for("Date,Time,Temp\r\nm/d/y,hh:mm:ss,C\r\n06/14/21,09:15:00,hot\r\n")
                .find("every data line was rejected, most often for \"non-numeric value\""),
            std::string::npos);
  const std::string other = hint_for("station,lat,lon\r\nPier,44.1,-68.2\r\n");
  EXPECT_NE(other.find("no line looked like a YSI header or sample"), std::string::npos);
  EXPECT_NE(other.find("the first line: \"station,lat,lon\""), std::string::npos);
  // UTF-32 is not read: its NUL bytes are named, not taken for text.
  std::string utf32;
  for (char c : std::string_view("Date,Time\r\n")) utf32 += std::string{c, '\0', '\0', '\0'};
  EXPECT_NE(hint_for(utf32).find("NUL bytes"), std::string::npos);
  // A file that gave samples needs no hint.
  Sonde good;
  good.feed(file_bytes("ecowatch_survey.csv"));
  good.plugin.stop(good.ctx);
  EXPECT_EQ(good.log_lines_containing("no line looked like"), 0);
}

TEST(YsiFiles, AnOverlongLineIsCountedInTheTally) {
  Sonde run;
  run.feed(file_bytes("ecowatch_survey.csv") + std::string(3000, '7') + "\r\n");
  run.plugin.stop(run.ctx);
  EXPECT_EQ(run.ctx.errors["line too long"], 1);
  EXPECT_EQ(run.log_lines_containing("7 lines: 4 samples, 2 header; rejected: 1 line too long"), 1);
}

TEST(YsiFiles, BomLessUtf16IsRecognisedAndALastLineWithoutLineEndIsRead) {
  Sonde run;
  run.feed(utf16("Date,Time,Temp\r\nm/d/y,hh:mm:ss,C\r\n06/14/21,09:15:00,18.42", true, false));
  EXPECT_TRUE(run.samples().empty());  // the last line has no end yet
  run.plugin.stop(run.ctx);
  ASSERT_EQ(run.samples().size(), 1u);
  EXPECT_NEAR(param(run.samples()[0], "temperature").value, 18.42, kTol);
  EXPECT_EQ(run.log_lines_containing("text read as UTF-16LE"), 1);
}

TEST(YsiFiles, AReconnectDecidesTheEncodingAfresh) {
  Sonde run;
  run.feed(utf16("Date,Time,Temp\r\nm/d/y,hh:mm:ss,C\r\n", false, true));
  run.plugin.on_reconnect(run.ctx);
  run.feed("06/14/21,09:15:00,18.42\r\n");  // ASCII from the sonde itself
  EXPECT_EQ(run.samples().size(), 1u);
}

}  // namespace
}  // namespace sf
