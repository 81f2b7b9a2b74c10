// The ysi_sonde plugin, SDI-12 format: the exchange it drives (docs/ysi-sonde.md §2
// SDI-12 example `1M!`→`10617`, `1D0!`→`1+17.5+12.05+98.7+8.25+6.45`, `1D1!`→
// `1-325+10`; the EXO shape of docs/ysi-sonde.md §3), the replay of a recorded conversation without
// its commands, and the responses it refuses.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "ysi_test_support.hpp"

namespace sf {
namespace {

using test::names_of;
using test::param;
using test::Sonde;

constexpr double kTol = 1e-9;
constexpr double kTolMicro = 1e-6;  // ×1000 for mS/cm → uS/cm
constexpr TimeNs kT0 = 1'700'000'000 * kNsPerSecond;
constexpr TimeNs kMs = 1'000'000;

// Temp, SpCond, DO%, DO mg/L, pH, ORP, Depth: the docs/ysi-sonde.md §3 example's Report-setup order.
constexpr const char* kSixSeries = R"(
format: sdi12
address: 1
latency_ms: 500
columns:
  - {name: Temp, unit: C}
  - {name: SpCond, unit: mS/cm}
  - {name: DOsat, unit: "%"}
  - {name: DO, unit: mg/L}
  - {name: pH}
  - {name: Orp, unit: mV}
  - {name: Depth, unit: meters}
)";

// The docs/ysi-sonde.md §3 conversation as the sonde sends it (no commands).
constexpr const char* kMeasurement = "10617\r\n";
constexpr const char* kServiceRequest = "1\r\n";
constexpr const char* kD0 = "1+17.5+12.05+98.7+8.25+6.45\r\n";
constexpr const char* kD1 = "1-325+10\r\n";

void expect_example_values(const WaterQualitySample& s) {
  EXPECT_EQ(names_of(s), (std::vector<std::string>{"temperature", "specific_conductance", "do_saturation",
                                                   "do_concentration", "ph", "orp", "depth"}));
  EXPECT_NEAR(param(s, "temperature").value, 17.5, kTol);
  EXPECT_NEAR(param(s, "specific_conductance").value, 12050.0, kTolMicro);
  EXPECT_EQ(param(s, "specific_conductance").unit, "uS/cm");
  EXPECT_NEAR(param(s, "do_saturation").value, 98.7, kTol);
  EXPECT_NEAR(param(s, "do_concentration").value, 8.25, kTol);
  EXPECT_NEAR(param(s, "ph").value, 6.45, kTol);
  EXPECT_NEAR(param(s, "orp").value, -325.0, kTol);
  EXPECT_NEAR(param(s, "depth").value, 10.0, kTol);
}

TEST(YsiSdi12, DrivesTheExchangeAndEmitsAfterTheAnnouncedValues) {
  Sonde run(kSixSeries);
  EXPECT_EQ(run.written(), (std::vector<std::string>{"1M!"}));  // from start()

  run.feed(kMeasurement, kT0);
  EXPECT_EQ(run.written().size(), 1u);  // ttt = 61 s: waits for the service request
  run.feed(kServiceRequest, kT0 + 61 * kNsPerSecond);
  EXPECT_EQ(run.written().back(), "1D0!");
  run.feed(kD0, kT0 + 62 * kNsPerSecond);
  EXPECT_EQ(run.written().back(), "1D1!");  // 5 of 7 values
  EXPECT_TRUE(run.samples().empty());
  const TimeNs t_last = kT0 + 63 * kNsPerSecond;
  run.feed(kD1, t_last);

  EXPECT_EQ(run.written(), (std::vector<std::string>{"1M!", "1D0!", "1D1!", "1M!"}));
  ASSERT_EQ(run.ctx.measurements.size(), 1u);
  EXPECT_EQ(run.ctx.measurements[0].header.t_receive_ns, t_last);
  EXPECT_EQ(run.ctx.measurements[0].header.t_valid_ns, t_last - 500 * kMs);
  expect_example_values(run.samples()[0]);
  EXPECT_EQ(run.ctx.error_count(), 0);
}

TEST(YsiSdi12, ReadyAtOnceMeansNoServiceRequest) {
  Sonde run(kSixSeries);
  run.feed("10007\r\n");  // ttt = 0
  EXPECT_EQ(run.written(), (std::vector<std::string>{"1M!", "1D0!"}));
  run.feed(kD0);
  run.feed(kD1);
  ASSERT_EQ(run.samples().size(), 1u);
  expect_example_values(run.samples()[0]);
}

TEST(YsiSdi12, ReplayOfARecordedConversationWithoutCommands) {
  const std::string conversation = std::string(kMeasurement) + kServiceRequest + kD0 + kD1 + kMeasurement +
                                   kServiceRequest + "1+18.0+12.10+97.9+8.11+6.50\r\n" + "1-300+11\r\n";
  Sonde run(kSixSeries);
  run.feed(conversation, kT0);
  const auto s = run.samples();
  ASSERT_EQ(s.size(), 2u);
  expect_example_values(s[0]);
  EXPECT_NEAR(param(s[1], "temperature").value, 18.0, kTol);
  EXPECT_NEAR(param(s[1], "orp").value, -300.0, kTol);
  EXPECT_EQ(run.ctx.error_count(), 0);

  // The same with the host's commands echoed on the line, alone or before a reply.
  Sonde echoed(kSixSeries);
  echoed.feed(std::string("1M!") + kMeasurement + kServiceRequest + "1D0!\r\n" + kD0 + "1D1!" + kD1);
  ASSERT_EQ(echoed.samples().size(), 1u);
  expect_example_values(echoed.samples()[0]);
  EXPECT_EQ(echoed.ctx.error_count(), 0);
}

TEST(YsiSdi12, AReplayStartingMidExchangeWaitsForTheNextMeasurement) {
  Sonde run(kSixSeries);
  run.feed(std::string(kD1) + kServiceRequest + kMeasurement + kServiceRequest + kD0 + kD1);
  ASSERT_EQ(run.samples().size(), 1u);
  expect_example_values(run.samples()[0]);
  EXPECT_EQ(run.ctx.error_count(), 0);
}

TEST(YsiSdi12, ResponsesFromAnotherAddressAreCountedAndSkipped) {
  Sonde run(kSixSeries);
  run.feed(std::string(kMeasurement) + "20617\r\n" + kServiceRequest + "2+1.0+2.0\r\n" + kD0 + "2\r\n" + kD1);
  EXPECT_EQ(run.ctx.errors["SDI-12 response from another address"], 3);
  ASSERT_EQ(run.samples().size(), 1u);  // the exchange went on
  expect_example_values(run.samples()[0]);
}

TEST(YsiSdi12, MoreValuesThanAnnouncedDropTheSet) {
  Sonde run(kSixSeries);
  run.feed(std::string(kMeasurement) + kServiceRequest + kD0 + "1-325+10+4.2\r\n");
  EXPECT_TRUE(run.samples().empty());
  EXPECT_EQ(run.ctx.errors["SDI-12 more values than announced"], 1);
  EXPECT_EQ(run.written().back(), "1M!");                             // a new measurement
  run.feed(std::string(kMeasurement) + kServiceRequest + kD0 + kD1);  // the next set is good
  ASSERT_EQ(run.samples().size(), 1u);
  expect_example_values(run.samples()[0]);
}

TEST(YsiSdi12, BadValuesAndShortSetsAreCountedAndTheNextSetParses) {
  Sonde run(kSixSeries);
  run.feed(std::string(kMeasurement) + kServiceRequest + "1+17.5+1x.05+98.7\r\n" + kD1);
  run.feed(std::string(kMeasurement) + kServiceRequest + kD0 + "1\r\n");  // D1 has no data
  run.feed("1061\r\n");                                                   // corrupt reply
  EXPECT_TRUE(run.samples().empty());
  EXPECT_EQ(run.ctx.errors["SDI-12 value not a number"], 1);
  EXPECT_EQ(run.ctx.errors["SDI-12 data set incomplete"], 1);
  EXPECT_EQ(run.ctx.errors["unrecognised SDI-12 response"], 1);
  run.feed(std::string(kMeasurement) + kServiceRequest + kD0 + kD1);
  ASSERT_EQ(run.samples().size(), 1u);
  expect_example_values(run.samples()[0]);
}

TEST(YsiSdi12, ACountThatDiffersFromTheColumnsIsRefused) {
  Sonde run(kSixSeries);
  run.feed("10615\r\n1\r\n1+17.5+12.05+98.7+8.25+6.45\r\n");  // 5 values, 7 columns
  EXPECT_TRUE(run.samples().empty());
  EXPECT_EQ(run.ctx.errors["SDI-12 value count differs from columns"], 1);
  EXPECT_EQ(run.log_lines_containing("SDI-12 output order"), 1);
}

TEST(YsiSdi12, ExoShapeOverThreeDataCommands) {
  // docs/ysi-sonde.md §3's EXO order (Temp, SpCond µS/cm, pH, pH mV / DO %sat, DO mg/L,
  // turbidity FNU, wiper V / depth), with 9 values as its `00629` announces.
  Sonde run(R"(
format: sdi12
columns:
  - {name: Temp, unit: C}
  - {name: SpCond, unit: uS/cm}
  - {name: pH}
  - {name: pH mV, unit: mV}
  - {name: ODO, unit: "%"}
  - {name: ODO, unit: mg/L}
  - {name: Turbidity, unit: FNU}
  - {name: Wiper Position, unit: V}
  - {name: Depth, unit: m}
)");
  run.feed("00629\r\n0\r\n0+21.456+48123+8.02-55.1\r\n0+101.2+7.95+3.41+1.22\r\n");
  EXPECT_EQ(run.written(), (std::vector<std::string>{"0M!", "0D0!", "0D1!", "0D2!"}));
  run.feed("0+1.503\r\n");
  ASSERT_EQ(run.samples().size(), 1u);
  const auto s = run.samples()[0];
  EXPECT_NEAR(param(s, "specific_conductance").value, 48123.0, kTol);
  EXPECT_NEAR(param(s, "ph_mv").value, -55.1, kTol);
  EXPECT_NEAR(param(s, "do_saturation").value, 101.2, kTol);
  EXPECT_NEAR(param(s, "turbidity_fnu").value, 3.41, kTol);
  EXPECT_EQ(param(s, "turbidity_fnu").unit, "FNU");
  EXPECT_NEAR(param(s, "wiper").value, 1.22, kTol);
  EXPECT_NEAR(param(s, "depth").value, 1.503, kTol);
  EXPECT_EQ(run.written().back(), "0M!");
}

TEST(YsiSdi12, LagsSplitAnSdi12Reading) {
  Sonde run(std::string(kSixSeries) + "lag_s: {do_saturation: 8, do_concentration: 8}\n");
  run.feed(std::string(kMeasurement) + kServiceRequest + kD0 + kD1, kT0);
  const auto& ms = run.ctx.measurements;
  ASSERT_EQ(ms.size(), 2u);
  EXPECT_EQ(ms[0].header.t_valid_ns, kT0 - 500 * kMs - 8 * kNsPerSecond);
  EXPECT_EQ(names_of(*ms[0].get_if<WaterQualitySample>()),
            (std::vector<std::string>{"do_saturation", "do_concentration"}));
  EXPECT_EQ(ms[1].header.t_valid_ns, kT0 - 500 * kMs);
  EXPECT_EQ(ms[1].get_if<WaterQualitySample>()->parameters.size(), 5u);
}

TEST(YsiSdi12, ByteAtATimeGivesTheSameSamplesAndCommands) {
  const std::string conversation =
      std::string(kMeasurement) + "20617\r\n" + kServiceRequest + kD0 + kD1 + "10007\r" + kD0 + kD1;
  Sonde whole(kSixSeries), bytewise(kSixSeries);
  whole.feed(conversation, kT0);
  bytewise.feed_bytewise(conversation, kT0);
  const auto whole_samples = whole.samples(), bytewise_samples = bytewise.samples();
  ASSERT_EQ(whole_samples.size(), 2u);
  ASSERT_EQ(bytewise_samples.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    const auto& a = whole_samples[i].parameters;
    const auto& b = bytewise_samples[i].parameters;
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t k = 0; k < a.size(); ++k) {
      EXPECT_EQ(a[k].name, b[k].name);
      EXPECT_EQ(a[k].value, b[k].value);
    }
    EXPECT_EQ(whole.ctx.measurements[i].header.t_valid_ns, bytewise.ctx.measurements[i].header.t_valid_ns);
  }
  EXPECT_EQ(whole.written(), bytewise.written());
  EXPECT_EQ(whole.ctx.errors, bytewise.ctx.errors);
}

TEST(YsiSdi12, AReconnectDropsTheSetInProgressAndStartsANewMeasurement) {
  Sonde run(kSixSeries);
  run.feed(std::string(kMeasurement) + kServiceRequest + kD0);
  run.plugin.on_reconnect(run.ctx);
  EXPECT_EQ(run.written().back(), "1M!");
  run.feed(kD1);  // the rest of the old set: cannot be placed, skipped
  EXPECT_TRUE(run.samples().empty());
  run.feed(std::string(kMeasurement) + kServiceRequest + kD0 + kD1);
  ASSERT_EQ(run.samples().size(), 1u);
  expect_example_values(run.samples()[0]);
  EXPECT_EQ(run.ctx.error_count(), 0);
}

}  // namespace
}  // namespace sf
