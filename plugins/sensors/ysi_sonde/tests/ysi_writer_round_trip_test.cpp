// The simulator's YSI writer (core/tools/sim/ysi_writer) read back by the plugin: the
// values written come out, within the printed precision.

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "sim/ysi_writer.hpp"
#include "ysi_test_support.hpp"

namespace sf {
namespace {

using test::names_of;
using test::param;
using test::Sonde;

// Half a unit of the last printed digit, plus double rounding.
double printed_tol(int decimals) { return 0.5 * std::pow(10.0, -decimals) + 1e-9; }

TEST(YsiWriter, WritesTheDocumentedSdi12Replies) {
  // docs/ysi-sonde.md §3: `1M!`→`10617`, `1D1!`→`1-325+10`; the EXO: `0M!`→`00629`.
  EXPECT_EQ(sim::sdi12_measurement_response('1', 61, 7), "10617\r\n");
  EXPECT_EQ(sim::sdi12_measurement_response('0', 62, 9), "00629\r\n");
  EXPECT_EQ(sim::sdi12_service_request('1'), "1\r\n");
  EXPECT_EQ(sim::sdi12_data_response('1', {-325, 10}, 0), "1-325+10\r\n");
  EXPECT_EQ(sim::sdi12_data_response('1', {17.5, 98.7}, 1), "1+17.5+98.7\r\n");
  EXPECT_EQ(sim::sdi12_data_response('1', {-0.001}, 2), "1+0.00\r\n");  // no "-0.00"
}

TEST(YsiWriter, HeaderAlignsEachNameWithItsUnit) {
  const std::string header = sim::ysi_header_lines({{"Temp", "C"}, {"Battery", "volts"}});
  EXPECT_EQ(header,
            "    Date     Time   Temp Battery\r\n"
            "   y/m/d hh:mm:ss      C   volts\r\n"
            "--------------------------------\r\n");
  EXPECT_EQ(sim::ysi_data_line(*utc_to_ns(2010, 10, 4, 15, 0, 31), {23.76, 5.4}, {2, 1}),
            "10/10/04 15:00:31  23.76    5.4\r\n");
}

TEST(YsiWriter, SixSeriesLinesParseBackToTheValuesWritten) {
  const std::vector<std::pair<std::string, std::string>> columns = {
      {"Temp", "C"},       {"SpCond", "mS/cm"}, {"Sal", "ppt"}, {"ODOsat", "%"},    {"ODO", "mg/L"},
      {"Depth", "meters"}, {"pH", ""},          {"pH", "mV"},   {"Turbid+", "NTU"}, {"Battery", "volts"}};
  const std::vector<int> decimals = {2, 3, 2, 1, 2, 3, 2, 1, 1, 1};
  const std::vector<double> values = {23.456, 20.1937, 12.049, 101.46, 8.014, 0.8704, 7.951, -42.06, 1.25, 5.43};
  const TimeNs t_local_ns = *utc_to_ns(2024, 3, 9, 7, 5, 59) + 700'000'000;  // .7 s: truncated

  Sonde run("time_source: sonde\nutc_offset_h: 1");
  run.feed(sim::ysi_header_lines(columns));
  run.feed(sim::ysi_data_line(t_local_ns, values, decimals));
  ASSERT_EQ(run.ctx.error_count(), 0) << run.ctx.error_details.front();
  const auto s = run.samples();
  ASSERT_EQ(s.size(), 1u);
  EXPECT_EQ(run.ctx.measurements[0].header.t_valid_ns, *utc_to_ns(2024, 3, 9, 6, 5, 59));
  EXPECT_EQ(names_of(s[0]),
            (std::vector<std::string>{"temperature", "specific_conductance", "salinity", "do_saturation",
                                      "do_concentration", "depth", "ph", "ph_mv", "turbidity", "battery"}));
  for (std::size_t i = 0; i < values.size(); ++i) {
    const double scale = i == 1 ? 1000.0 : 1.0;  // mS/cm → uS/cm
    EXPECT_NEAR(s[0].parameters[i].value, values[i] * scale, printed_tol(decimals[i]) * scale)
        << s[0].parameters[i].name;
  }
}

TEST(YsiWriter, Sdi12RepliesParseBackToTheValuesWritten) {
  Sonde run(R"(
format: sdi12
address: 5
columns: [{name: Temp, unit: C}, {name: SpCond, unit: uS/cm}, {name: pH},
          {name: Orp, unit: mV}, {name: Depth, unit: m}]
)");
  const std::vector<double> d0 = {-1.234, 45678.9, 8.0449}, d1 = {-251.96, 12.3456};
  run.feed(sim::sdi12_measurement_response('5', 3, 5));
  run.feed(sim::sdi12_service_request('5'));
  run.feed(sim::sdi12_data_response('5', d0, 3));
  run.feed(sim::sdi12_data_response('5', d1, 3));
  EXPECT_EQ(run.written(), (std::vector<std::string>{"5M!", "5D0!", "5D1!", "5M!"}));
  const auto s = run.samples();
  ASSERT_EQ(s.size(), 1u);
  const std::vector<double> all = {d0[0], d0[1], d0[2], d1[0], d1[1]};
  ASSERT_EQ(s[0].parameters.size(), all.size());
  for (std::size_t i = 0; i < all.size(); ++i)
    EXPECT_NEAR(s[0].parameters[i].value, all[i], printed_tol(3)) << s[0].parameters[i].name;
}

}  // namespace
}  // namespace sf
