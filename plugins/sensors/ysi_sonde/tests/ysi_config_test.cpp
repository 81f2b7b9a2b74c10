// The ysi_sonde column table (docs/ysi-sonde.md §5) and its strict parameters.

#include <gtest/gtest.h>

#include <string>

#include "ysi_columns.hpp"
#include "ysi_test_support.hpp"

namespace sf {
namespace {

using test::config_error_of;
using test::ysi_config_of;

TEST(YsiColumns, MapByNameAndUnitCaseInsensitively) {
  EXPECT_EQ(map_column({"ODOsat", "%Lokal"}).name, "do_local");
  EXPECT_EQ(map_column({"odo", "MG/L"}).name, "do_concentration");
  EXPECT_EQ(map_column({"Turbidity", "FNU"}).name, "turbidity_fnu");
  EXPECT_EQ(map_column({"pH mV", ""}).name, "ph_mv");
  EXPECT_EQ(map_column({"SpCond", "\xC2\xB5S/cm"}).unit, "uS/cm");  // UTF-8 micro sign
  EXPECT_EQ(map_column({"specific_conductance", "uS/cm"}).scale, 1.0);
  EXPECT_EQ(map_column({"Wiper Position", "V"}).name, "wiper");
  EXPECT_EQ(map_column({"Rhodamine", "ug/L"}).name, "rhodamine");
  const ColumnMapping unknown = map_column({"DO Charge", "counts"});
  EXPECT_FALSE(unknown.known);
  EXPECT_EQ(unknown.name, "do_charge");
  EXPECT_EQ(unknown.unit, "counts");
  EXPECT_EQ(map_column({"Datum", "t/m/j"}).role, ColumnRole::date);  // German EcoWatch
  EXPECT_EQ(map_column({"Datum", "t/m/j"}).date_order, DateOrder::dmy);
  EXPECT_EQ(map_column({"Zeit", "hh:mm:ss"}).role, ColumnRole::time);
}

TEST(YsiConfig, DefaultsWithNoParams) {
  const YsiConfig c = ysi_config_of("");
  EXPECT_EQ(c.format, YsiFormat::six_series);
  EXPECT_EQ(c.address, '0');
  EXPECT_TRUE(c.columns.empty());
  EXPECT_FALSE(c.date_order);
  EXPECT_EQ(c.time_source, TimeSource::receive);
  EXPECT_EQ(c.utc_offset_ns, 0);
  EXPECT_EQ(c.latency_ns, 0);
  EXPECT_TRUE(c.lag_ns.empty());
}

TEST(YsiConfig, UnknownKeysAndBadValuesNameFileLineAndColumn) {
  auto error = [](const std::string& yaml) { return config_error_of([&] { ysi_config_of(yaml); }); };
  EXPECT_NE(error("latency_ms: 5\nlagg_s: {}").find("sonde.yaml:2:1"), std::string::npos);
  EXPECT_NE(error("latency_ms: 5\nlagg_s: {}").find("did you mean 'lag_s'"), std::string::npos);
  EXPECT_NE(error("format: nmea").find("six_series or sdi12"), std::string::npos);
  EXPECT_NE(error("latency_ms: -1").find("must not be negative"), std::string::npos);
  EXPECT_NE(error("lag_s: {do_concentation: 8}").find("did you mean 'do_concentration'"), std::string::npos);
  EXPECT_NE(error("lag_s: {do_concentration: -8}").find("must not be negative"), std::string::npos);
  EXPECT_NE(error("date_order: ymd").find("y/m/d"), std::string::npos);
  EXPECT_NE(error("date_order: y/y/d").find("y/m/d"), std::string::npos);
  EXPECT_EQ(error("date_order: yyyy-mm-dd"), "");  // as KorEXO's header spells it
  EXPECT_NE(error("time_source: gps").find("receive or sonde"), std::string::npos);
  EXPECT_NE(error("utc_offset_h: 2").find("time_source: sonde only"), std::string::npos);
  EXPECT_NE(error("time_source: sonde\nutc_offset_h: 15").find("[-14, 14]"), std::string::npos);
  EXPECT_NE(error("time_source: sonde\nlatency_ms: 5").find("time_source: receive only"), std::string::npos);
  EXPECT_NE(error("address: 1").find("format: sdi12 only"), std::string::npos);
  EXPECT_NE(error("columns:\n  - {name: Temp, unti: C}").find("sonde.yaml:2:"), std::string::npos);
  EXPECT_NE(error("columns: [{name: Temp, unit: C}, {name: Temp, unit: F}]")
                .find("a second column for parameter 'temperature'"),
            std::string::npos);
  EXPECT_NE(error("time_source: sonde\ncolumns: [{name: Temp, unit: C}]").find("a Date and a Time"), std::string::npos);
  // A configured unknown column can be lagged under its normalised name.
  EXPECT_EQ(error("columns: [{name: DO Charge, unit: counts}]\nlag_s: {do_charge: 3}"), "");
}

TEST(YsiConfig, Sdi12NeedsItsColumnsAndAValidAddress) {
  auto error = [](const std::string& yaml) { return config_error_of([&] { ysi_config_of(yaml); }); };
  EXPECT_NE(error("format: sdi12").find("missing required key 'columns'"), std::string::npos);
  EXPECT_NE(error("format: sdi12\ncolums: [{name: Temp, unit: C}]").find("did you mean"), std::string::npos);
  const std::string ten =
      "format: sdi12\ncolumns: [{name: a}, {name: b}, {name: c}, {name: d}, {name: e}, "
      "{name: f}, {name: g}, {name: h}, {name: i}, {name: j}]";
  EXPECT_NE(error(ten).find("at most 9"), std::string::npos);
  EXPECT_NE(error("format: sdi12\naddress: '#'\ncolumns: [{name: Temp, unit: C}]").find("one character"),
            std::string::npos);
  EXPECT_NE(error("format: sdi12\ncolumns: [{name: Date, unit: y/m/d}]").find("no Date"), std::string::npos);
  EXPECT_NE(error("format: sdi12\ntime_source: sonde\ncolumns: [{name: Temp, unit: C}]").find("six_series only"),
            std::string::npos);
  const YsiConfig c = ysi_config_of("format: sdi12\naddress: 3\ncolumns: [{name: Temp, unit: C}]");
  EXPECT_EQ(c.format, YsiFormat::sdi12);
  EXPECT_EQ(c.address, '3');
}

}  // namespace
}  // namespace sf
