// Devices that misbehave under a running vessel: a serial adapter pulled out and
// plugged back in, a TCP server that restarts, a UDP sender flooding garbage.

#include <gtest/gtest.h>

#include <algorithm>
#include <mutex>
#include <random>
#include <sstream>

#include <spdlog/sinks/ostream_sink.h>
#include <spdlog/spdlog.h>

#include "Diagnostics.h"
#include "DiagnosticsPubSubTypes.h"
#include "dds/participant.hpp"
#include "dds/topic.hpp"

#include "live_vessel.hpp"

namespace sf::test {
namespace {

// At 100 Hz an IMU frame arrives every 10 ms. A runtime that waited on the lost
// device (a blocking reopen, a stalled Asio thread) would hold the others for at
// least the 500 ms reopen period; 0.3 s leaves room for a loaded 2-core machine's
// scheduling delays and still catches that.
constexpr double kLongestPauseOfTheOthersS = 0.3;

// The serial transport retries every 0.5 s and TCP backs off from 0.25 s
// (doubling), so the first try after a device returns comes within 0.5 s; the
// issue's limit is 2 s.
constexpr double kReconnectLimitS = 2.0;

TEST(DeviceFaults, ASerialDeviceThatVanishesAndComesBackIsReconnectedAndNothingElsePauses) {
  // Given a live vessel with GPS, IMU and compass on serial ports, publishing
  // its diagnostics every 0.5 s,
  const int domain = test_domain(5);
  auto options = live_options(14);
  options.outputs = "  dds:\n    - {domain: " + std::to_string(domain) +
                    ", interfaces: [127.0.0.1], peers: [127.0.0.1], topics: [{type: diagnostics, period_s: 0.5}]}\n";
  LiveVessel v(options);
  auto participant = make_participant(DdsParticipantOptions::loopback(domain));
  std::mutex mutex;
  std::vector<std::pair<TimeNs, std::string>> gps_states;  // (host time, state)
  TopicReader<msg::SensorDiagnostics, msg::SensorDiagnosticsPubSubType> diagnostics(
      *participant, "seafuse/fault_boat/diagnostics/sensors",
      TopicQos{.reliable = true, .history_depth = 1, .transient_local = true}, [&](const msg::SensorDiagnostics& m) {
        if (m.sensor() != "gps") return;
        std::lock_guard lock(mutex);
        gps_states.emplace_back(host_now_ns(), m.state());
      });
  const TimeNs unplug = v.at(5), plug = v.at(8);
  bool unplugged = false, plugged = false;
  // when the GPS's adapter is pulled out for 3 s and plugged back in,
  const RunSummary s = v.run([&](WireEvent& e) {
    if (!unplugged && e.t_ns >= unplug) {
      v.wire<PtyWire>("gps").unplug();
      unplugged = true;
    }
    if (!plugged && e.t_ns >= plug) {
      v.wire<PtyWire>("gps").plug();
      plugged = true;
    }
    return true;
  });
  // then the GPS is reopened and its fixes come again within 2 s,
  EXPECT_EQ(v.sensor(s, "gps").counters.reconnects, 1u);
  const auto gps = v.measurements("gps");
  std::optional<TimeNs> first_after;
  for (const auto& m : gps)
    if (m["t_receive_ns"].get<TimeNs>() > plug) {
      first_after = m["t_receive_ns"].get<TimeNs>();
      break;
    }
  ASSERT_TRUE(first_after) << "no GPS fix after the device came back";
  EXPECT_LT(static_cast<double>(*first_after - plug) * 1e-9, kReconnectLimitS);
  // none arrived while it was away,
  for (const auto& m : gps) {
    const TimeNs t = m["t_receive_ns"].get<TimeNs>();
    EXPECT_FALSE(t > unplug + 100'000'000 && t < plug) << "a fix at " << v.since_start(t) << " s";
  }
  // the IMU and the compass never paused,
  EXPECT_LT(largest_receive_gap_s(v.measurements("imu"), v.at(2), v.at(13)), kLongestPauseOfTheOthersS);
  EXPECT_LT(largest_receive_gap_s(v.measurements("compass"), v.at(2), v.at(13)), kLongestPauseOfTheOthersS);
  EXPECT_EQ(v.sensor(s, "imu").counters.reconnects, 0u);
  // the diagnostics said "disconnected" while it was away, and "ok" once back,
  {
    std::lock_guard lock(mutex);
    int disconnected = 0;
    for (const auto& [t, state] : gps_states) {
      if (t > unplug + 600'000'000 && t < plug) {
        EXPECT_EQ(state, "disconnected") << v.since_start(t) << " s";
      }
      disconnected += state == "disconnected";
    }
    EXPECT_GE(disconnected, 4) << "3 s away, reported every 0.5 s";
    ASSERT_FALSE(gps_states.empty());
    EXPECT_EQ(gps_states.back().second, "ok");
  }
  // and the fused states kept coming at the IMU's rate through the gap.
  int states_in_gap = 0;
  for (const auto& st : v.states()) {
    const TimeNs t = st["t_ns"].get<TimeNs>();
    states_in_gap += t > unplug && t < plug;
  }
  EXPECT_GT(states_in_gap, 0.9 * 3 * 100) << "3 s at 100 Hz";
}

TEST(DeviceFaults, AGpsAtTheWrongBaudRateIsReportedGarbledWithinSecondsAndOkOnceRight) {
  // Given a live vessel publishing its diagnostics every 0.5 s (stale after 2 s),
  const int domain = test_domain(6);
  auto options = live_options(14);
  options.outputs = "  dds:\n    - {domain: " + std::to_string(domain) +
                    ", interfaces: [127.0.0.1], peers: [127.0.0.1], topics: [{type: diagnostics, period_s: 0.5}]}\n";
  LiveVessel v(options);
  auto participant = make_participant(DdsParticipantOptions::loopback(domain));
  std::mutex mutex;
  std::vector<std::pair<TimeNs, std::string>> gps_states;  // (host time, state)
  TopicReader<msg::SensorDiagnostics, msg::SensorDiagnosticsPubSubType> diagnostics(
      *participant, "seafuse/fault_boat/diagnostics/sensors",
      TopicQos{.reliable = true, .history_depth = 1, .transient_local = true}, [&](const msg::SensorDiagnostics& m) {
        if (m.sensor() != "gps") return;
        std::lock_guard lock(mutex);
        gps_states.emplace_back(host_now_ns(), m.state());
      });
  // when from 4 s to 9 s the GPS's bytes arrive as a UART at the wrong baud rate
  // delivers them (as many bytes, none of them the ones sent),
  const TimeNs wrong_from = v.at(4), wrong_to = v.at(9);
  std::ostringstream log;  // what the operator reads
  auto log_sink = std::make_shared<spdlog::sinks::ostream_sink_mt>(log);
  spdlog::default_logger()->sinks().push_back(log_sink);
  std::mt19937 random(11);
  std::uniform_int_distribution<int> byte(0, 255);
  const RunSummary s = v.run([&](WireEvent& e) {
    if (e.stream == "gps" && e.t_ns >= wrong_from && e.t_ns < wrong_to)
      for (auto& b : e.bytes) b = static_cast<std::uint8_t>(byte(random));
    return true;
  });
  auto& sinks = spdlog::default_logger()->sinks();
  sinks.erase(std::remove(sinks.begin(), sinks.end(), log_sink), sinks.end());
  // then the log says once that nothing valid comes, with the hint,
  const std::string text = log.str();
  const auto hint = text.find("gps: no valid data for");
  ASSERT_NE(hint, std::string::npos) << text;
  EXPECT_NE(text.find("baud rate", hint), std::string::npos);
  EXPECT_EQ(text.find("gps: no valid data for", hint + 1), std::string::npos) << "once, not per error";
  // the garbage is counted as parse errors and no fix comes from it,
  const auto& gps = v.sensor(s, "gps").counters;
  EXPECT_GT(gps.parse_errors, 10u);
  for (const auto& m : v.measurements("gps")) {
    const TimeNs t = m["t_receive_ns"].get<TimeNs>();
    EXPECT_FALSE(t > wrong_from + 200'000'000 && t < wrong_to) << "a fix at " << v.since_start(t) << " s";
  }
  // the diagnostics say "garbled" from the stale time (2 s) plus a period after
  // it began until it ends (before that the last fix is recent: "ok"), and "ok"
  // again at the end.
  std::lock_guard lock(mutex);
  int garbled = 0;
  for (const auto& [t, state] : gps_states) {
    if (t > wrong_from + 2'600'000'000 && t < wrong_to) {
      EXPECT_EQ(state, "garbled") << v.since_start(t) << " s";
    }
    garbled += state == "garbled";
  }
  EXPECT_GE(garbled, 4) << "about 2.4 s of it, every 0.5 s";
  ASSERT_FALSE(gps_states.empty());
  EXPECT_EQ(gps_states.back().second, "ok");
}

TEST(DeviceFaults, ATcpSensorWhoseServerRestartsIsReconnected) {
  // Given a GPS behind a serial-to-Ethernet converter (a TCP server),
  LiveVessel v(live_options(12, "tcp"));
  const TimeNs down = v.at(4), up = v.at(6);
  bool stopped = false, restarted = false;
  // when the converter reboots (its server gone for 2 s, then back on the same port),
  const RunSummary s = v.run([&](WireEvent& e) {
    if (!stopped && e.t_ns >= down) {
      v.wire<TcpServerWire>("gps").shut_down();
      stopped = true;
    }
    if (!restarted && e.t_ns >= up) {
      v.wire<TcpServerWire>("gps").restart();
      restarted = true;
    }
    return true;
  });
  // then the vessel connects again and fixes flow within 2 s,
  EXPECT_EQ(v.wire<TcpServerWire>("gps").connections(), 2u);
  EXPECT_EQ(v.sensor(s, "gps").counters.reconnects, 1u);
  std::optional<TimeNs> first_after;
  for (const auto& m : v.measurements("gps"))
    if (m["t_receive_ns"].get<TimeNs>() > up) {
      first_after = m["t_receive_ns"].get<TimeNs>();
      break;
    }
  ASSERT_TRUE(first_after);
  // Back-off: 0.25 s doubling while the server is away (2 s): the try due next
  // comes at most 2 s after the server returns.
  EXPECT_LT(static_cast<double>(*first_after - up) * 1e-9, kReconnectLimitS + 0.2);
  // and the serial sensors never paused.
  EXPECT_LT(largest_receive_gap_s(v.measurements("imu"), v.at(2), v.at(11)), kLongestPauseOfTheOthersS);
}

TEST(DeviceFaults, AUdpFloodOfGarbageIsCountedAndTheFixesStillCount) {
  // Given a GPS sending NMEA datagrams to the vessel,
  LiveVessel v(live_options(14, "udp"));
  UdpWire flood(v.udp_port);
  std::mt19937 random(7);
  std::uniform_int_distribution<int> byte(0, 255), length(1, 1400);
  std::uint64_t garbage = 0;
  bool flooded = false;
  // when another program floods that port with 20 000 random datagrams in 2 s,
  const RunSummary s = v.run([&](WireEvent& e) {
    if (!flooded && e.t_ns >= v.at(5)) {
      flooded = true;
      for (int i = 0; i < 20000; ++i) {
        std::vector<std::uint8_t> junk(static_cast<std::size_t>(length(random)));
        for (auto& b : junk) b = static_cast<std::uint8_t>(byte(random));
        flood.write(junk);
        garbage += junk.size();
        if (i % 100 == 99) std::this_thread::sleep_for(std::chrono::milliseconds(10));
      }
    }
    return true;
  });
  const auto& gps = v.sensor(s, "gps").counters;
  // then the garbage is counted as parse errors, not fused,
  EXPECT_GT(gps.bytes, garbage / 2) << "the runtime read the flood (the kernel may drop some)";
  EXPECT_GT(gps.parse_errors, 0u);
  for (const auto& m : v.measurements("gps")) {
    if (m["kind"] != "gnss_fix") continue;
    EXPECT_NEAR(m["lat_deg"].get<double>(), 46.49, 0.05) << "only the real fixes reach the queue";
  }
  // every fix sent after the flood is fused,
  const TimeNs after = v.at(9);
  int fixes_after = 0;
  for (const auto& m : v.measurements("gps"))
    fixes_after += m["kind"] == "gnss_fix" && m["t_valid_ns"].get<TimeNs>() > after;
  const double expected = 5 * (v.since_start(v.at(14)) - 9);  // 5 Hz to the end
  EXPECT_GE(fixes_after, expected - 2) << "an epoch either end of the window";
  // and the filter still knows where it is.
  EXPECT_LT(s.filter_errors.at("ekf").horizontal_rms_m(), s.sensor_errors.at("gps").horizontal_rms_m());
  ASSERT_NE(aiding(v.filter(s), "gps_position"), nullptr);
  EXPECT_EQ(aiding(v.filter(s), "gps_position")->rejection_streak, 0u);
}

}  // namespace
}  // namespace sf::test
