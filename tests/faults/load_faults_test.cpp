// Load on a live vessel: an IMU sending ten times its rate for a minute, and a
// DDS subscriber that is killed and comes back.

#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>

#include <algorithm>
#include <fstream>
#include <iterator>
#include <mutex>

#include "FusedState.h"
#include "FusedStatePubSubTypes.h"
#include "dds/participant.hpp"
#include "dds/topic.hpp"
#include "live_vessel.hpp"

extern char** environ;

namespace sf::test {
namespace {

/// Arrival of each fused state at a DDS subscriber in this process: host time
/// of arrival and the state's time of validity.
class StateArrivals {
 public:
  StateArrivals(int domain, const std::string& topic)
      : participant_(make_participant(DdsParticipantOptions::loopback(domain))),
        reader_(*participant_, topic, TopicQos{.reliable = true, .history_depth = 1000},
                [this](const msg::FusedState& s) {
                  std::lock_guard lock(mutex_);
                  arrivals_.push_back({host_now_ns(), s.t_ns()});
                }) {
    // Reserved up front, so this list does not count as the runtime's memory growth.
    arrivals_.reserve(200000);
  }
  struct Arrival {
    TimeNs host_ns, t_valid_ns;
  };
  std::vector<Arrival> arrivals() const {
    std::lock_guard lock(mutex_);
    return arrivals_;
  }
  /// The latency quantile (s) of states valid in [from, to].
  double latency_s(TimeNs from, TimeNs to, double quantile) const {
    std::vector<double> l;
    for (const auto& a : arrivals())
      if (a.t_valid_ns >= from && a.t_valid_ns <= to) l.push_back(static_cast<double>(a.host_ns - a.t_valid_ns) * 1e-9);
    if (l.empty()) return -1;
    std::sort(l.begin(), l.end());
    return l[static_cast<std::size_t>(quantile * static_cast<double>(l.size() - 1))];
  }

 private:
  ParticipantPtr participant_;
  mutable std::mutex mutex_;
  std::vector<Arrival> arrivals_;
  TopicReader<msg::FusedState, msg::FusedStatePubSubType> reader_;
};

std::string dds_outputs(int domain) {
  return "  dds:\n    - {domain: " + std::to_string(domain) +
         ", interfaces: [127.0.0.1], peers: [127.0.0.1],\n"
         "       topics: [{type: state, reliability: reliable, history_depth: 1000}]}\n";
}

TEST(LoadFaults, AnImuAtTenTimesItsRateForAMinuteIsAbsorbedAndTheLatencyRecovers) {
  // Given a live vessel publishing its states on DDS, whose IMU can run at 1 kHz,
  const int domain = test_domain(3);
  auto options = live_options(85);
  options.scenario = [](sim::SurveyConfig& s) { s.scenario.imu_rate_hz = 1000; };
  options.outputs = dds_outputs(domain);
  LiveVessel v(options);
  StateArrivals arrivals(domain, "seafuse/fault_boat/state");
  // when it sends 100 frames/s, then 1000 frames/s (ten times) from 15 s to 75 s,
  // then 100 again,
  std::uint64_t frame = 0, frames_sent = 0;
  std::vector<std::pair<double, std::uint64_t>> heap;  // (s, bytes in use), once a second
  double next_sample_s = 0;
  const RunSummary s = v.run([&](WireEvent& e) {
    const double t = v.since_start(e.t_ns);
    if (t >= next_sample_s) {
      heap.emplace_back(t, heap_in_use_bytes());
      next_sample_s += 1;
    }
    if (e.stream != "imu" || e.bytes.size() != 43) return true;  // 0xCB replies only
    const bool overload = t >= 15 && t < 75;
    if (!overload && frame++ % 10 != 0) return false;
    ++frames_sent;
    return true;
  });
  const auto& imu = v.sensor(s, "imu").counters;
  // then every frame is accounted for: fused, or counted where it was lost,
  // (A frame cut short by a full pseudo-terminal is lost bytes and a parse error.)
  const std::uint64_t lost_on_the_wire = (v.wire("imu").lost_bytes() + 42) / 43;
  EXPECT_GT(imu.messages, 0.99 * static_cast<double>(frames_sent));
  EXPECT_LE(imu.messages, frames_sent);
  EXPECT_LE(frames_sent - imu.messages, imu.parse_errors + lost_on_the_wire)
      << "messages " << imu.messages << ", parse errors " << imu.parse_errors << ", lost " << lost_on_the_wire;
  EXPECT_EQ(v.measurements("imu").size() + imu.dropped_late + imu.dropped_overflow, imu.messages);
  EXPECT_EQ(s.queue.late + s.queue.overflow, imu.dropped_late + imu.dropped_overflow +
                                                 v.sensor(s, "gps").counters.dropped_late +
                                                 v.sensor(s, "compass").counters.dropped_late);
  // memory stops growing once the overload is established (no backlog, no leak),
  auto heap_at = [&](double t) {
    for (const auto& [when, bytes] : heap)
      if (when >= t) return static_cast<double>(bytes);
    return static_cast<double>(heap.back().second);
  };
  const double growth_first_half_mb = (heap_at(45) - heap_at(15)) / 1e6;
  const double growth_second_half_mb = (heap_at(74) - heap_at(45)) / 1e6;
  RecordProperty("heap_before_mb", std::to_string(heap_at(14) / 1e6));
  RecordProperty("heap_growth_first_half_mb", std::to_string(growth_first_half_mb));
  RecordProperty("heap_growth_second_half_mb", std::to_string(growth_second_half_mb));
  // A backlog or a leak of even 100 bytes per measurement would add 3 MB over
  // these 30 s at 1 kHz (30 000 IMU frames and as many states).
  EXPECT_LT(growth_second_half_mb, 1.0) << "first half grew " << growth_first_half_mb << " MB";
  EXPECT_LT(s.queue.max_size, 2000u) << "the queue never held a backlog";
  // and the latency from time of validity to a subscriber is back to what it
  // was before, within the reorder window's scale.
  const double before = arrivals.latency_s(v.at(5), v.at(14), 0.5);
  const double during = arrivals.latency_s(v.at(20), v.at(74), 0.5);
  const double after = arrivals.latency_s(v.at(77), v.at(84), 0.5);
  RecordProperty("latency_p50_before_ms", std::to_string(before * 1e3));
  RecordProperty("latency_p50_during_ms", std::to_string(during * 1e3));
  RecordProperty("latency_p50_after_ms", std::to_string(after * 1e3));
  ASSERT_GT(before, 0);
  ASSERT_GT(after, 0);
  EXPECT_LT(after, before + 0.05) << "before " << before << " s, during " << during << " s";
  EXPECT_LT(arrivals.latency_s(v.at(77), v.at(84), 0.99), 0.1 + 0.25) << "reorder window + scheduling";
}

/// A child program with its standard output in a file.
class Process {
 public:
  Process(const std::vector<std::string>& argv, const std::filesystem::path& out) {
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 1, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    // Its log beside its output: what a failure shows (see log_of).
    posix_spawn_file_actions_addopen(&actions, 2, (out.string() + ".log").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    std::vector<char*> args;
    for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    EXPECT_EQ(posix_spawn(&pid_, args[0], &actions, nullptr, args.data(), environ), 0);
    posix_spawn_file_actions_destroy(&actions);
  }
  ~Process() { kill(SIGKILL); }
  void kill(int signal) {
    if (pid_ <= 0) return;
    ::kill(pid_, signal);
    waitpid(pid_, nullptr, 0);
    pid_ = -1;
  }

 private:
  pid_t pid_ = -1;
};

/// The last lines a Process wrote on its standard error.
std::string log_of(const std::filesystem::path& out) {
  std::ifstream in(out.string() + ".log");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return text.size() > 3000 ? text.substr(text.size() - 3000) : text;
}

std::size_t lines_in(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::size_t n = 0;
  for (std::string line; std::getline(in, line);) n += !line.empty();
  return n;
}

TEST(LoadFaults, ADdsSubscriberKilledAndRestartedLeavesTheVesselUnaffected) {
  // Given a live vessel publishing reliable states, a subscriber in this
  // process and `seafuse echo` in another,
  const int domain = test_domain(4);
  // 22 s: the restarted subscriber has 13 s, its discovery slow under the
  // sanitizers on a loaded machine while the writer still holds the killed reader.
  auto options = live_options(22);
  options.outputs = dds_outputs(domain);
  LiveVessel v(options);
  StateArrivals here(domain, "seafuse/fault_boat/state");
  const std::string seafuse = std::string(SF_TEST_BINARY_DIR) + "/bin/seafuse";
  // `--topic`: a fused-state reader from the start (reliable, as the writer), not
  // the generic `echo <topic>`, which first looks the topic's type up from its
  // writer and gives up after 10 s: twice in CI the restarted subscriber got
  // nothing at all, with 13 s and with 31 s to run.
  const std::vector<std::string> echo = {seafuse,       "echo",       "--topic",  "seafuse/fault_boat/state",
                                         "--json",      "--reliable", "--domain", std::to_string(domain),
                                         "--interface", "127.0.0.1",  "--peer",   "127.0.0.1",
                                         "--timeout",   "60"};
  std::unique_ptr<Process> subscriber;
  bool started = false, killed = false, restarted = false;
  // when the other subscriber is killed (SIGKILL: no goodbye) at 6 s and started
  // again at 9 s,
  const RunSummary s = v.run([&](WireEvent& e) {
    const double t = v.since_start(e.t_ns);
    if (!started) {
      subscriber = std::make_unique<Process>(echo, v.dir / "first.jsonl");
      started = true;
    }
    if (!killed && t >= 6) {
      subscriber->kill(SIGKILL);
      killed = true;
    }
    if (!restarted && t >= 9) {
      subscriber = std::make_unique<Process>(echo, v.dir / "second.jsonl");
      restarted = true;
    }
    return true;
  });
  subscriber.reset();
  // then both subscriber processes received states,
  // (The first one's discovery takes part of its 6 s, and SIGKILL loses what
  // its standard output still buffered.)
  EXPECT_GT(lines_in(v.dir / "first.jsonl"), 10u);
  EXPECT_GT(lines_in(v.dir / "second.jsonl"), 100u) << "up to 13 s at 100 Hz; its log:\n"
                                                    << log_of(v.dir / "second.jsonl");
  // the vessel's sensors never paused,
  EXPECT_LT(largest_receive_gap_s(v.measurements("imu"), v.at(2), v.at(15)), 0.3);
  // and the subscriber that stayed got states steadily throughout: the writer
  // never waited for the dead reader's acknowledgements.
  const auto arrivals = here.arrivals();
  ASSERT_GT(arrivals.size(), 1000u);
  double longest = 0;
  for (std::size_t i = 1; i < arrivals.size(); ++i)
    if (arrivals[i].t_valid_ns > v.at(5) && arrivals[i].t_valid_ns < v.at(15))
      longest = std::max(longest, static_cast<double>(arrivals[i].host_ns - arrivals[i - 1].host_ns) * 1e-9);
  EXPECT_LT(longest, 0.3);
  std::size_t in_window = 0;
  for (const auto& a : arrivals) in_window += a.t_valid_ns > v.at(5) && a.t_valid_ns < v.at(15);
  EXPECT_GT(in_window, 0.95 * 10 * 100) << "10 s at 100 Hz";
  EXPECT_EQ(s.filters.at(0).failures, 0u);
}

}  // namespace
}  // namespace sf::test
