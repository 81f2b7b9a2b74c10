// Diagnostics: how a sensor's health is judged, and the topic a running vessel
// publishes it on.

#include <gtest/gtest.h>

#include <map>
#include <mutex>
#include <thread>

#include "Diagnostics.h"
#include "DiagnosticsPubSubTypes.h"
#include "config/vessel_config.hpp"
#include "dds/participant.hpp"
#include "dds/topic.hpp"
#include "run/diagnostics.hpp"
#include "run/runtime.hpp"
#include "sim/survey_simulator.hpp"
#include "temp_dir.hpp"

namespace sf {
namespace {

constexpr TimeNs kNow = 1781514000'000000000LL;

SensorCounters counters(std::uint64_t messages, double last_s_ago) {
  SensorCounters c;
  c.messages = messages;
  c.last_message_host_ns = last_s_ago < 0 ? 0 : kNow - static_cast<TimeNs>(last_s_ago * 1e9);
  return c;
}

TEST(SensorHealth, IsJudgedFromItsCountersAndTheFilters) {
  // 10 messages in 2 s: 5 Hz; last one 0.1 s ago: ok.
  auto h = assess_sensor("gps", counters(30, 0.1), counters(20, 2.1), 2.0, kNow, 2.0, false);
  EXPECT_EQ(h.state, "ok");
  EXPECT_DOUBLE_EQ(h.rate_hz, 5.0);
  EXPECT_NEAR(h.age_s, 0.1, 1e-9);
  EXPECT_EQ(assess_sensor("gps", counters(0, -1), counters(0, -1), 1.0, kNow, 2.0, false).state, "waiting");
  EXPECT_EQ(assess_sensor("gps", counters(30, -1), counters(0, -1), 1.0, kNow, 2.0, false).age_s, -1);
  EXPECT_EQ(assess_sensor("gps", counters(30, 2.5), counters(30, 1.5), 1.0, kNow, 2.0, false).state, "stale");
  EXPECT_EQ(assess_sensor("gps", counters(30, 0.1), counters(20, 0.2), 1.0, kNow, 2.0, true).state, "faulty");
  // A device being reopened says so, before it turns stale.
  EXPECT_EQ(assess_sensor("gps", counters(30, 0.1), counters(20, 0.2), 1.0, kNow, 2.0, false, true).state,
            "disconnected");
  EXPECT_EQ(assess_sensor("gps", counters(30, 0.1), counters(20, 0.2), 1.0, kNow, 2.0, true, true).state, "faulty");
}

TEST(SensorHealth, BytesThatNeverParseAreGarbledNotSilentAndADeviceWithNothingToSayIsNot) {
  // A wrong baud rate: parse errors for 2.5 s and no measurement since, errors this period.
  SensorCounters wrong_baud = counters(30, 2.6), before = counters(30, 1.6);
  wrong_baud.parse_errors = 40;
  before.parse_errors = 25;
  wrong_baud.errors_since_message = 40;
  wrong_baud.first_error_since_message_host_ns = kNow - 2'500'000'000;
  EXPECT_EQ(assess_sensor("gps", wrong_baud, before, 1.0, kNow, 2.0, false).state, "garbled");
  // Never a measurement at all: garbled too, not waiting.
  SensorCounters never = wrong_baud, never_before = before;
  never.last_message_host_ns = never_before.last_message_host_ns = 0;
  EXPECT_EQ(assess_sensor("gps", never, never_before, 1.0, kNow, 2.0, false).state, "garbled");
  // Only 1.5 s of errors: not yet (under the stale time).
  SensorCounters recent = wrong_baud;
  recent.first_error_since_message_host_ns = kNow - 1'500'000'000;
  EXPECT_NE(assess_sensor("gps", recent, before, 1.0, kNow, 2.0, false).state, "garbled");
  // The errors stopped this period (the line went quiet): stale, not garbled.
  EXPECT_EQ(assess_sensor("gps", wrong_baud, wrong_baud, 1.0, kNow, 2.0, false).state, "stale");
  // A receiver without a fix sends valid sentences and no errors: stale, not garbled.
  EXPECT_EQ(assess_sensor("gps", counters(30, 2.6), counters(30, 1.6), 1.0, kNow, 2.0, false).state, "stale");
  // Fewer errors than SensorChannel::kNoValidDataErrors since the last measurement
  // (a rare corrupt sentence from a receiver without a fix): stale.
  SensorCounters rare = wrong_baud;
  rare.errors_since_message = SensorChannel::kNoValidDataErrors - 1;
  EXPECT_EQ(assess_sensor("gps", rare, before, 1.0, kNow, 2.0, false).state, "stale");
  // Unplugged wins: the device is being reopened.
  EXPECT_EQ(assess_sensor("gps", wrong_baud, before, 1.0, kNow, 2.0, false, true).state, "disconnected");
}

TEST(DiagnosticsTopic, ARunningVesselPublishesItsSensorsAndFiltersHealth) {
  test::TempDir dir;
  sim::SurveyConfig survey;
  survey.write_dataset = false;
  survey.scenario.start_ns = *utc_to_ns(2026, 6, 15, 9, 0, 0);
  survey.scenario.path.duration_s = 60;
  sim::write_survey(survey, dir / "sim");
  const int domain = test::test_domain(41);
  // Given a vessel replaying at real time, with diagnostics every 0.5 s,
  const auto file = dir.write("boat.yaml", R"(vessel: x-boat
sensors:
  - name: gps
    plugin: topcon_gps
    transport: {type: replay, file: sim/gps_main.nmea, speed: 1, chunk_bytes: 64}
filters:
  - {name: kf, plugin: linear_kf, inputs: [gps]}
outputs:
  dds:
    - {domain: )" + std::to_string(domain) + R"(, interfaces: [127.0.0.1], peers: [127.0.0.1],
       topics: [{type: diagnostics, period_s: 0.5}]}
)");
  auto participant = make_participant(DdsParticipantOptions::loopback(domain));
  const TopicQos qos{.reliable = true, .history_depth = 1, .transient_local = true};
  std::mutex mutex;
  std::vector<msg::SensorDiagnostics> sensors;
  std::vector<msg::FilterDiagnostics> filters;
  TopicReader<msg::SensorDiagnostics, msg::SensorDiagnosticsPubSubType> sensor_reader(
      *participant, "seafuse/x_boat/diagnostics/sensors", qos, [&](const msg::SensorDiagnostics& m) {
        std::lock_guard lock(mutex);
        sensors.push_back(m);
      });
  TopicReader<msg::FilterDiagnostics, msg::FilterDiagnosticsPubSubType> filter_reader(
      *participant, "seafuse/x_boat/diagnostics/filters", qos, [&](const msg::FilterDiagnostics& m) {
        std::lock_guard lock(mutex);
        filters.push_back(m);
      });
  Runtime runtime(load_vessel_config(file));
  std::thread stopper([&] {
    std::this_thread::sleep_for(std::chrono::seconds(4));
    runtime.stop();
  });
  // when it has run for 4 s,
  const RunSummary summary = runtime.run();
  stopper.join();
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  std::lock_guard lock(mutex);
  // then the subscriber saw the GPS healthy, at the rate it really delivered,
  ASSERT_GE(sensors.size(), 4u) << "about one sample per 0.5 s over 4 s";
  const auto& last = sensors.back();
  EXPECT_EQ(last.vessel(), "x-boat");
  EXPECT_EQ(last.sensor(), "gps");
  EXPECT_EQ(last.state(), "ok");
  EXPECT_GE(last.age_s(), 0.0);
  EXPECT_LT(last.age_s(), 1.0) << "a 5 Hz receiver replayed in real time";
  EXPECT_LE(last.messages(), summary.sensors[0].counters.messages);
  const double average_rate = static_cast<double>(summary.sensors[0].counters.messages) / summary.wall_s;
  // Over one 0.5 s period the count can differ from the average by a message or two.
  EXPECT_NEAR(last.rate_hz(), average_rate, 2 / 0.5 + 0.1 * average_rate);
  for (std::size_t i = 1; i < sensors.size(); ++i)
    EXPECT_GE(sensors[i].messages(), sensors[i - 1].messages()) << "counters only grow";
  // and the filter's state with its uncertainty.
  ASSERT_FALSE(filters.empty());
  const auto& f = filters.back();
  EXPECT_EQ(f.filter(), "kf");
  EXPECT_GT(f.states_out(), 0u);
  EXPECT_TRUE(f.status() & kPositionValid);
  EXPECT_GT(f.position_cov_trace_m2(), 0.0);
  EXPECT_GT(f.h95_m(), 0.0);
  EXPECT_LT(f.h95_m(), 10.0);
  EXPECT_FALSE(f.dead_reckoning());
  // Its innovation tests: every fix of a clean survey passes the gate, the last
  // test well inside it (NIS/gate of a consistent filter is ~3/21 on average).
  const auto* position = [&]() -> const msg::AidingDiagnostics* {
    for (const auto& a : f.aiding())
      if (a.type() == "gps_position") return &a;
    return nullptr;
  }();
  ASSERT_NE(position, nullptr) << "the linear KF reports its position tests";
  EXPECT_GT(position->accepted(), 0u);
  EXPECT_EQ(position->rejection_streak(), 0u);
  EXPECT_GT(position->last_test_ratio(), 0.0);
  EXPECT_LT(position->last_test_ratio(), 1.0);
  EXPECT_GE(position->since_accepted_s(), 0.0);
  EXPECT_LT(position->since_accepted_s(), 1.0) << "5 Hz fixes";
}

}  // namespace
}  // namespace sf
