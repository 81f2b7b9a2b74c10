// The host's clock stepped by an hour under a running vessel (set by hand, a
// first NTP sync): libfaketime on the runtime's process only, its monotonic
// clock left alone, as a real step leaves it.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>

#include "live_vessel.hpp"

namespace sf::test {
namespace {

constexpr const char* kLibFaketime = "/usr/lib/x86_64-linux-gnu/faketime/libfaketimeMT.so.1";

void the_clock_steps_and_nothing_fused_notices(const std::string& step, double step_s) {
  ASSERT_TRUE(std::filesystem::exists(kLibFaketime)) << "Debian's faketime package (scripts/setup-deps installs it)";
  // Given a live vessel in its own process, whose clock libfaketime reads from a file,
  TempDir clock_dir;
  const auto offset_file = clock_dir.write("offset", "+0\n");
  auto options = live_options(16);
  options.in_child_process = true;
  // Under AddressSanitizer (scripts/test) the preloaded library would come
  // before ASan's runtime, which ASan refuses unless told that is fine.
  const char* asan = std::getenv("ASAN_OPTIONS");
  options.child_environment = {
      std::string("LD_PRELOAD=") + kLibFaketime, "FAKETIME_TIMESTAMP_FILE=" + offset_file.string(),
      "FAKETIME_NO_CACHE=1", "FAKETIME_DONT_FAKE_MONOTONIC=1",
      "ASAN_OPTIONS=" + std::string(asan ? asan + std::string(":") : "") + "verify_asan_link_order=0"};
  LiveVessel v(options);
  // when 8 s into the survey (the filter starts at 5 s) the host's clock steps by an hour,
  const TimeNs step_at = v.at(8);
  bool stepped = false;
  v.run([&](WireEvent& e) {
    if (!stepped && e.t_ns >= step_at) {
      std::ofstream(offset_file) << step << "\n";
      stepped = true;
    }
    return true;
  });
  ASSERT_TRUE(stepped);
  const std::string log = v.child_log();
  EXPECT_TRUE(WIFEXITED(v.child_status) && WEXITSTATUS(v.child_status) == 0) << log;

  // then the log says so once, with the step's size,
  const auto warned = log.find("the host's clock was stepped by");
  EXPECT_NE(warned, std::string::npos) << log;
  if (warned != std::string::npos) {
    EXPECT_EQ(log.find("the host's clock was stepped by", warned + 1), std::string::npos) << log;
    const double reported = std::stod(log.substr(warned + std::string("the host's clock was stepped by ").size()));
    EXPECT_NEAR(reported, step_s, 1.0) << "libfaketime's step, give or take the file's rewrite";
  }
  // no measurement was refused for its time (ahead of its receive time, or going back),
  EXPECT_EQ(log.find("time of validity"), std::string::npos) << log.substr(0, 2000);
  // the states kept the IMU's 100 Hz on one time base, without a jump or a gap,
  const auto states = v.states();
  ASSERT_GT(states.size(), 100u);
  const TimeNs first = states.front()["t_ns"].get<TimeNs>(), last = states.back()["t_ns"].get<TimeNs>();
  ASSERT_LT(first, step_at - kNsPerSecond) << "the filter runs before the step";
  EXPECT_GT(v.since_start(last), 15.0) << "states to the end";
  EXPECT_GE(static_cast<double>(states.size()), 0.95 * ns_to_seconds(last - first) * 100) << "100 Hz";
  double largest_step_s = 0;
  for (std::size_t i = 1; i < states.size(); ++i) {
    const double dt = static_cast<double>(states[i]["t_ns"].get<TimeNs>() - states[i - 1]["t_ns"].get<TimeNs>()) * 1e-9;
    EXPECT_GT(dt, 0) << "state " << i;
    largest_step_s = std::max(largest_step_s, dt);
  }
  EXPECT_LT(largest_step_s, 0.05) << "an IMU sample every 10 ms";
  // and the GPS fixes were fused to the end: the last state is not dead reckoning.
  int fixes_after_step = 0;
  for (const auto& m : v.measurements("gps"))
    fixes_after_step += m["t_receive_ns"].get<TimeNs>() > step_at + kNsPerSecond;
  EXPECT_GE(fixes_after_step, 0.9 * 7 * 5) << "5 Hz for the last 7 s";
  const auto& status = states.back()["status"];
  EXPECT_EQ(std::find(status.begin(), status.end(), "dead_reckoning"), status.end()) << states.back().dump();
}

TEST(ClockStep, TheHostClockSteppingAnHourAheadMidRunChangesNothingFused) {
  the_clock_steps_and_nothing_fused_notices("+1h", 3600);
}

TEST(ClockStep, TheHostClockSteppingAnHourBackMidRunChangesNothingFused) {
  the_clock_steps_and_nothing_fused_notices("-1h", -3600);
}

}  // namespace
}  // namespace sf::test
