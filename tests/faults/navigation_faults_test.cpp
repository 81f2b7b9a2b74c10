// Bad navigation data reaching a live vessel: a long GPS outage, a GPS jump,
// impossible IMU values behind valid checksums, and wrong GPS timestamps.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "live_vessel.hpp"
#include "sf/fused_state.hpp"
#include "sim/gx2_writer.hpp"

namespace sf::test {
namespace {

bool has_status(const nlohmann::json& state, const std::string& flag) {
  for (const auto& f : state["status"])
    if (f == flag) return true;
  return false;
}

/// The state nearest (at or after) a time.
const nlohmann::json& state_at(const std::vector<nlohmann::json>& states, TimeNs t) {
  for (const auto& s : states)
    if (s["t_ns"].get<TimeNs>() >= t) return s;
  return states.back();
}

TEST(NavigationFaults, ASixtySecondGpsOutageIsDeadReckonedWithGrowingUncertaintyAndRecovered) {
  // Given a live vessel whose GPS loses its fix for 60 s (it keeps sending
  // no-fix sentences, as receivers do),
  auto options = live_options(90);
  options.scenario = [](sim::SurveyConfig& s) {
    s.scenario.gps_outage_start_s = 15;
    s.scenario.gps_outage_s = 60;
  };
  LiveVessel v(options);
  // when the survey runs through it,
  const RunSummary s = v.run();
  const auto states = v.states();
  // then states keep flowing at the IMU's rate throughout,
  int during = 0, flagged = 0, flagged_after = 0;
  for (const auto& st : states) {
    const double t = v.since_start(st["t_ns"].get<TimeNs>());
    // The EKF flags dead reckoning 2 s (dead_reckoning_after_s) after its last
    // position update; the last fix before the outage is valid just before 15 s.
    if (t > 17.5 && t < 75) {
      ++during;
      flagged += has_status(st, "dead_reckoning");
    }
    if (t > 77.5) flagged_after += has_status(st, "dead_reckoning");
  }
  EXPECT_GT(during, 0.95 * 57.5 * 100) << "100 Hz for 57.5 s";
  // each flagged dead reckoning, and none once fixes are back,
  EXPECT_EQ(flagged, during);
  EXPECT_EQ(flagged_after, 0);
  // the reported uncertainty grows through the outage and shrinks after it,
  const double h95_before = state_at(states, v.at(14.5))["h95_m"];
  const double h95_mid = state_at(states, v.at(45))["h95_m"];
  const double h95_end = state_at(states, v.at(74.9))["h95_m"];
  const double h95_after = state_at(states, v.at(88))["h95_m"];
  EXPECT_GT(h95_mid, 2 * h95_before);
  EXPECT_GT(h95_end, h95_mid);
  EXPECT_LT(h95_after, 2 * h95_before);
  // Compass updates may trim it slightly (heading error and position error are
  // correlated), but over each 10 s the IMU's drift dominates.
  double previous = h95_before;
  for (double t = 25; t < 75; t += 10) {
    const double h95 = state_at(states, v.at(t))["h95_m"];
    EXPECT_GT(h95, previous) << "at " << t << " s";
    previous = h95;
  }
  RecordProperty("h95_before_m", std::to_string(h95_before));
  RecordProperty("h95_mid_m", std::to_string(h95_mid));
  RecordProperty("h95_end_m", std::to_string(h95_end));
  RecordProperty("h95_after_m", std::to_string(h95_after));
  RecordProperty("max_outage_drift_m", std::to_string(s.filter_errors.at("ekf").max_outage_drift_m));
  // honestly: the drift it really made stays inside the 95 % radius it reported,
  const ErrorStats& ekf = s.filter_errors.at("ekf");
  EXPECT_GT(ekf.max_outage_drift_m, 0.0);
  EXPECT_LT(ekf.max_outage_drift_m, h95_end);
  // and the first fixes after it are accepted (not rejected as a jump).
  const AidingHealth* gps = aiding(v.filter(s), "gps_position");
  ASSERT_NE(gps, nullptr);
  EXPECT_EQ(gps->rejection_streak, 0u);
  EXPECT_GT(v.since_start(gps->last_accepted_ns), 89.0);
}

TEST(NavigationFaults, AHundredMetreGpsJumpIsRejectedCountedAndRecovered) {
  // Given a live vessel whose GPS reports positions 100 m east for 5 s (a
  // multipath or bad-RTK episode),
  auto options = live_options(35);
  options.scenario = [](sim::SurveyConfig& s) {
    s.scenario.gps_jump_start_s = 15;
    s.scenario.gps_jump_s = 5;
    s.scenario.gps_jump_east_m = 100;
  };
  LiveVessel v(options);
  const RunSummary s = v.run();
  // then those 25 fixes (5 Hz) are rejected by the filter and counted,
  const AidingHealth* gps = aiding(v.filter(s), "gps_position");
  ASSERT_NE(gps, nullptr);
  EXPECT_GE(gps->rejected, 24u) << "one epoch either end may straddle the window";
  EXPECT_LE(gps->rejected, 27u);
  // the fused position never follows them,
  EXPECT_GT(s.sensor_errors.at("gps").max_horizontal_m, 95.0);
  for (const auto& st : v.states()) {
    const double t = v.since_start(st["t_ns"].get<TimeNs>());
    if (t > 15 && t < 21) {
      EXPECT_LT(st["h95_m"].get<double>(), 50.0) << "at " << t << " s";
    }
  }
  EXPECT_LT(s.filter_errors.at("ekf").max_horizontal_m, 10.0);
  // and it takes the good fixes again once they are back.
  EXPECT_EQ(gps->rejection_streak, 0u);
  EXPECT_GT(v.since_start(gps->last_accepted_ns), 34.0);
}

std::uint32_t timer_of(const std::vector<std::uint8_t>& frame) {
  const std::size_t p = frame.size() - 6;  // timer, then the 2-byte checksum
  return (std::uint32_t{frame[p]} << 24) | (std::uint32_t{frame[p + 1]} << 16) | (std::uint32_t{frame[p + 2]} << 8) |
         frame[p + 3];
}

TEST(NavigationFaults, ImpossibleImuValuesWithValidChecksumsAreRejectedAndCounted) {
  // Given a live vessel,
  LiveVessel v(live_options(20));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  int replaced = 0;
  // when 30 IMU frames carry NaN, infinite or 1e9 g values (the checksum right),
  const RunSummary s = v.run([&](WireEvent& e) {
    if (e.stream != "imu" || e.bytes.size() != 43 || e.bytes[0] != 0xCB) return true;
    const double t = v.since_start(e.t_ns);
    if (t < 10 || replaced >= 30 || static_cast<int>(t * 100) % 10 != 0) return true;
    sim::Gx2Values bad;
    bad.accel_g = {0, 0, -1};
    bad.mag_gauss = {0.2, 0, 0.4};
    bad.timer_ticks = timer_of(e.bytes);
    if (replaced % 3 == 0) bad.accel_g.x() = nan;
    if (replaced % 3 == 1) bad.rate_rps.z() = inf;
    if (replaced % 3 == 2) bad.accel_g.z() = 1e9;
    e.bytes = sim::gx2_reply(0xCB, bad);
    ++replaced;
    return true;
  });
  ASSERT_EQ(replaced, 30);
  // then each is counted with its reason,
  const auto& imu = v.sensor(s, "imu").counters;
  EXPECT_EQ(imu.errors_by_reason.count("non-finite value") ? imu.errors_by_reason.at("non-finite value") : 0, 20u);
  EXPECT_EQ(imu.errors_by_reason.count("value out of range") ? imu.errors_by_reason.at("value out of range") : 0, 10u);
  EXPECT_EQ(imu.parse_errors, 30u);
  // none reaches the filter,
  for (const auto& m : v.measurements("imu")) {
    ASSERT_FALSE(m["f_b_mps2"][0].is_null()) << "a NaN (JSON null) was fused";
    for (int i = 0; i < 3; ++i) {
      EXPECT_LT(std::abs(m["f_b_mps2"][i].get<double>()), 50 * 9.81);
      EXPECT_LT(std::abs(m["omega_b_rps"][i].get<double>()), 50.0);
    }
  }
  // and the fused states stay finite and accurate.
  for (const auto& st : v.states()) ASSERT_FALSE(st["lat_deg"].is_null());
  EXPECT_LT(s.filter_errors.at("ekf").horizontal_rms_m(), s.sensor_errors.at("gps").horizontal_rms_m());
}

/// Applies `f` to each NMEA line of an epoch's bytes.
std::vector<std::uint8_t> each_line(const std::vector<std::uint8_t>& bytes,
                                    const std::function<std::string(const std::string&)>& f) {
  std::string text(bytes.begin(), bytes.end()), out;
  for (std::size_t from = 0; from < text.size();) {
    const auto end = text.find('\n', from);
    out += f(text.substr(from, end == std::string::npos ? std::string::npos : end + 1 - from));
    if (end == std::string::npos) break;
    from = end + 1;
  }
  return {out.begin(), out.end()};
}

TEST(NavigationFaults, GpsTimestampsThatRepeatGoBackOrJumpAnHourAreRejectedAndCounted) {
  // Given a live vessel,
  LiveVessel v(live_options(30));
  const TimeNs kHour = 3600 * kNsPerSecond;
  int repeated = 0, backwards = 0, ahead = 0;
  // when the GPS sends one epoch twice (at 10 s), one dated 30 s in the past
  // (at 14 s) and one an hour ahead (at 18 s), each once, as a glitching receiver does,
  const RunSummary s = v.run([&](WireEvent& e) {
    if (e.stream != "gps") return true;
    const double t = v.since_start(e.t_ns);
    const TimeNs t_epoch = e.t_ns - 50'000'000;  // the player sends 50 ms after the epoch
    if (t > 10 && repeated == 0) {
      const auto copy = e.bytes;
      e.bytes.insert(e.bytes.end(), copy.begin(), copy.end());
      ++repeated;
    } else if (t > 14 && backwards == 0) {
      e.bytes = each_line(e.bytes, [&](const std::string& l) { return retime_nmea(l, t_epoch - 30 * kNsPerSecond); });
      ++backwards;
    } else if (t > 18 && ahead == 0) {
      e.bytes = each_line(e.bytes, [&](const std::string& l) { return retime_nmea(l, t_epoch + kHour); });
      ++ahead;
    }
    return true;
  });
  // then each is rejected with its reason,
  const auto& gps = v.sensor(s, "gps").counters;
  auto count = [&](const std::string& why) {
    const auto it = gps.errors_by_reason.find(why);
    return it == gps.errors_by_reason.end() ? 0u : it->second;
  };
  // (The repeated epoch never reaches the queue: the GPS plugin emits one fix and
  // one velocity per epoch and drops a repeated burst itself.)
  EXPECT_EQ(count("time of validity repeats the previous one"), 0u);
  EXPECT_EQ(count("time of validity goes back"), 2u);
  EXPECT_EQ(count("time of validity ahead of its receive time (a bad timestamp, or a host "
                  "clock not synchronised to UTC)"),
            2u);
  // what reaches the filter is in strict time order and inside the survey,
  for (const std::string kind : {"gnss_fix", "gnss_velocity"}) {
    TimeNs previous = 0;
    for (const auto& m : v.measurements("gps")) {
      if (m["kind"] != kind) continue;
      const TimeNs t = m["t_valid_ns"];
      EXPECT_GT(t, previous) << kind;
      EXPECT_GE(t, v.at(0));
      EXPECT_LT(t, v.at(31));
      previous = t;
    }
  }
  // the fixes after each glitch are all taken (nothing else is late or dropped),
  EXPECT_EQ(v.sensor(s, "imu").counters.dropped_late, 0u);
  EXPECT_EQ(gps.dropped_late, 0u);
  const AidingHealth* position = aiding(v.filter(s), "gps_position");
  ASSERT_NE(position, nullptr);
  EXPECT_EQ(position->rejection_streak, 0u);
  EXPECT_GT(v.since_start(position->last_accepted_ns), 29.0);
  // and the fused states stay in time order.
  TimeNs previous = 0;
  for (const auto& st : v.states()) {
    EXPECT_GT(st["t_ns"].get<TimeNs>(), previous);
    previous = st["t_ns"];
  }
}

}  // namespace
}  // namespace sf::test
