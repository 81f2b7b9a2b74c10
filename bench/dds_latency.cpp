// DDS figures for the fused state on one host, loopback only: one-way latency at
// 100 Hz (p50/p99/max) Fast DDS → Fast DDS and Fast DDS → Cyclone DDS, and the
// highest sustained rate. `scripts/bench` builds it in Release and runs it.
//
// Method. The receiver is always a second process: this program run as
// `dds_latency receive …`, or bench/cyclone_pong (Cyclone's C API, types from our
// IDL by idlc). The sender stamps each sample with CLOCK_MONOTONIC (in t_ns, which
// here is not a time of validity) just before write(); the receiver stamps it with
// CLOCK_MONOTONIC after taking it. One host, one monotonic clock shared by all
// processes, so receive − send is the one-way latency itself: no round trip halved,
// no clock offset. The receiver keeps the stamps in memory and prints them when
// done, so no output is on the measured path.
//
//   dds_latency [--samples N] [--seconds S] [--domain D]
//   dds_latency receive <domain> <topic> <reliable 0|1> <shm 0|1> stamps|count <expect> <timeout_s>

#include <fmt/format.h>
#include <spawn.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "dds/fused_state_topic.hpp"
#include "dds/participant.hpp"

extern char** environ;

namespace sf {
namespace {

using namespace std::chrono_literals;

long long monotonic_ns() {
  timespec t{};
  clock_gettime(CLOCK_MONOTONIC, &t);
  return t.tv_sec * 1'000'000'000LL + t.tv_nsec;
}

msg::FusedState bench_state() {
  FusedState s;
  s.filter = "ekf";
  s.lat_deg = 46.49;
  s.lon_deg = 6.62;
  s.height_m = 421.5;
  s.v_ned_mps = {2.0, -0.1, 0.001};
  s.rpy_deg = {0.3, -0.2, 71.0};
  for (int r = 0; r < 9; ++r)
    for (int c = 0; c < 9; ++c) s.cov(r, c) = r == c ? 0.1 * (r + 1) : 1e-3 * (r + c);
  s.status = kPositionValid | kVelocityValid | kAttitudeValid | kHeadingValid;
  return to_message(s, "bench-boat");
}

DdsParticipantOptions participant_options(int domain, bool shm) {
  DdsParticipantOptions o = DdsParticipantOptions::loopback(domain);
  o.shared_memory = shm;
  return o;
}

// ---- the receiving process -------------------------------------------------

int receive_main(int argc, char** argv) {
  if (argc != 9) {
    std::fprintf(stderr, "usage: %s receive <domain> <topic> <reliable> <shm> stamps|count <expect> <timeout_s>\n",
                 argv[0]);
    return 2;
  }
  const int domain = std::atoi(argv[2]);
  const std::string topic = argv[3];
  const bool reliable = std::atoi(argv[4]) != 0;
  const bool shm = std::atoi(argv[5]) != 0;
  const bool stamps = std::string(argv[6]) == "stamps";
  const long long expect = std::atoll(argv[7]);
  const auto timeout = std::chrono::duration<double>(std::atof(argv[8]));

  std::mutex mutex;
  std::vector<std::pair<long long, long long>> received;  // send, receive stamps
  received.reserve(stamps ? static_cast<std::size_t>(expect) : 0);
  long long count = 0, first_ns = 0, last_ns = 0;
  auto participant = make_participant(participant_options(domain, shm));
  FusedStateReader reader(*participant, topic, TopicQos{reliable, 100}, [&](const msg::FusedState& m) {
    const long long now = monotonic_ns();
    std::lock_guard lock(mutex);
    if (count++ == 0) first_ns = now;
    last_ns = now;
    if (stamps && received.size() < received.capacity()) received.emplace_back(m.t_ns(), now);
  });
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (reader.matched() == 0 && std::chrono::steady_clock::now() < deadline) std::this_thread::sleep_for(5ms);
  std::printf("%s\n", reader.matched() > 0 ? "matched" : "unmatched");
  std::fflush(stdout);
  // Until all expected samples are in, or 1 s without any once some came.
  while (std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(20ms);
    std::lock_guard lock(mutex);
    if (count >= expect || (count > 0 && monotonic_ns() - last_ns > 1'000'000'000LL)) break;
  }
  std::lock_guard lock(mutex);
  if (stamps)
    for (const auto& [sent, got] : received) std::printf("%lld %lld\n", sent, got);
  else
    std::printf("%lld %lld %lld\n", count, first_ns, last_ns);
  return 0;
}

// ---- the sending side ------------------------------------------------------

// A receiver process: its stdout is read line by line.
class Receiver {
 public:
  explicit Receiver(const std::vector<std::string>& args) {
    int fds[2];
    if (::pipe(fds) != 0) return;
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, fds[1], STDOUT_FILENO);
    posix_spawn_file_actions_addclose(&actions, fds[0]);
    std::vector<char*> argv;
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    if (posix_spawn(&pid_, args[0].c_str(), &actions, nullptr, argv.data(), environ) != 0) pid_ = -1;
    posix_spawn_file_actions_destroy(&actions);
    ::close(fds[1]);
    out_ = ::fdopen(fds[0], "r");
  }
  ~Receiver() {
    if (out_ != nullptr) std::fclose(out_);
    if (pid_ > 0) ::waitpid(pid_, nullptr, 0);
  }
  Receiver(const Receiver&) = delete;
  Receiver& operator=(const Receiver&) = delete;

  /// One line without its newline; empty at the end of the output.
  std::string line() {
    char buffer[256];
    if (out_ == nullptr || std::fgets(buffer, sizeof buffer, out_) == nullptr) return {};
    std::string s(buffer);
    if (!s.empty() && s.back() == '\n') s.pop_back();
    return s;
  }

 private:
  pid_t pid_ = -1;
  FILE* out_ = nullptr;
};

struct Latency {
  std::string error;
  int sent = 0, received = 0;
  double p50_us = 0, p99_us = 0, max_us = 0;
};

struct Rate {
  std::string error;
  double written_per_s = 0, received_per_s = 0;
  long long written = 0, received = 0;
};

// Nearest rank: the smallest value with at least q of the samples at or below it.
double percentile(const std::vector<double>& sorted, double q) {
  const auto rank = static_cast<std::size_t>(std::ceil(q * static_cast<double>(sorted.size())));
  return sorted[std::max<std::size_t>(rank, 1) - 1];
}

bool wait_matched(Receiver& receiver, const FusedStateWriter& writer, std::string& error) {
  if (receiver.line() != "matched") {
    error = "receiver did not match";
    return false;
  }
  // The writer must know the reader too, or the first samples go nowhere.
  for (int i = 0; i < 200 && writer.matched() == 0; ++i) std::this_thread::sleep_for(10ms);
  if (writer.matched() == 0) error = "writer did not match";
  return writer.matched() > 0;
}

// One way from a Fast DDS writer to a receiver in another process.
struct Path {
  std::string name;
  std::string transport;
  bool shm = false;
  std::string cyclone_pong;  // empty: the receiver is this program (Fast DDS)

  std::vector<std::string> receiver(int domain, const std::string& topic, bool reliable, const std::string& mode,
                                    long long expect, double timeout_s) const {
    std::vector<std::string> c;
    if (cyclone_pong.empty())
      c = {"/proc/self/exe", "receive", std::to_string(domain), topic, reliable ? "1" : "0", shm ? "1" : "0"};
    else
      c = {cyclone_pong, std::to_string(domain), topic, reliable ? "1" : "0"};
    c.insert(c.end(), {mode, std::to_string(expect), fmt::format("{:.0f}", timeout_s)});
    return c;
  }
};

// Samples at 100 Hz, the first `warmup` not counted (discovery, first allocations).
Latency measure_latency(const Path& path, int domain, const std::string& topic, int samples, int warmup) {
  Latency out;
  auto participant = make_participant(participant_options(domain, path.shm));
  // The fused state's default QoS (best effort, depth 1: only fresh data matters).
  FusedStateWriter writer(*participant, topic, TopicQos{false, 1});
  Receiver receiver(path.receiver(domain, topic, false, "stamps", warmup + samples, 30 + (warmup + samples) / 100.0));
  if (!wait_matched(receiver, writer, out.error)) return out;
  std::this_thread::sleep_for(200ms);

  msg::FusedState m = bench_state();
  std::map<long long, int> index_of_stamp;
  auto next = std::chrono::steady_clock::now();
  for (int i = 0; i < warmup + samples; ++i) {
    std::this_thread::sleep_until(next += 10ms);
    m.t_ns(monotonic_ns());
    writer.write(m);
    index_of_stamp[m.t_ns()] = i;
  }
  out.sent = samples;
  std::vector<double> one_way_us;
  for (std::string line = receiver.line(); !line.empty(); line = receiver.line()) {
    long long sent = 0, got = 0;
    if (std::sscanf(line.c_str(), "%lld %lld", &sent, &got) != 2) continue;
    const auto it = index_of_stamp.find(sent);
    if (it != index_of_stamp.end() && it->second >= warmup) one_way_us.push_back((got - sent) * 1e-3);
  }
  out.received = static_cast<int>(one_way_us.size());
  if (one_way_us.empty()) {
    out.error = "nothing received";
    return out;
  }
  std::sort(one_way_us.begin(), one_way_us.end());
  out.p50_us = percentile(one_way_us, 0.50);
  out.p99_us = percentile(one_way_us, 0.99);
  out.max_us = one_way_us.back();
  return out;
}

// Writes as fast as it can for `seconds`; the receiver counts what arrives from
// its first to its last sample.
Rate measure_rate(const Path& path, int domain, bool reliable, const std::string& topic, double seconds) {
  Rate out;
  auto participant = make_participant(participant_options(domain, path.shm));
  FusedStateWriter writer(*participant, topic, TopicQos{reliable, 100});
  Receiver receiver(path.receiver(domain, topic, reliable, "count", 1'000'000'000LL, 30 + seconds));
  if (!wait_matched(receiver, writer, out.error)) return out;
  std::this_thread::sleep_for(200ms);

  msg::FusedState m = bench_state();
  const auto start = std::chrono::steady_clock::now();
  const auto end = start + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < end) {
    m.t_ns(++out.written);
    writer.write(m);
  }
  out.written_per_s = static_cast<double>(out.written) /
                      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  long long first_ns = 0, last_ns = 0;
  if (std::sscanf(receiver.line().c_str(), "%lld %lld %lld", &out.received, &first_ns, &last_ns) != 3 ||
      out.received < 2) {
    out.error = "nothing received";
    return out;
  }
  out.received_per_s = static_cast<double>(out.received - 1) / ((last_ns - first_ns) * 1e-9);
  return out;
}

std::uint32_t serialized_size(const msg::FusedState& m) {
  msg::FusedStatePubSubType type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.m_typeSize);
  type.serialize(const_cast<msg::FusedState*>(&m), &payload);
  return payload.length;
}

int bench_main(int argc, char** argv) {
  int samples = 1000, domain = 231;
  double seconds = 3;
  for (int i = 1; i < argc; i += 2) {
    const std::string flag = argv[i];
    const char* value = i + 1 < argc ? argv[i + 1] : "";
    if (flag == "--samples")
      samples = std::atoi(value);
    else if (flag == "--seconds")
      seconds = std::atof(value);
    else if (flag == "--domain")
      domain = std::atoi(value);
    else {
      std::fprintf(stderr, "usage: %s [--samples N] [--seconds S] [--domain D]\n", argv[0]);
      return 2;
    }
  }
  const int warmup = 20;
  std::vector<Path> paths = {{"Fast DDS -> Fast DDS", "SHM+UDP", true, ""}, {"Fast DDS -> Fast DDS", "UDP", false, ""}};
#ifdef SF_CYCLONE_PONG
  paths.push_back({"Fast DDS -> Cyclone DDS", "UDP", false, SF_CYCLONE_PONG});
#endif

  fmt::print("== DDS: fused state ({} B serialized), one host, loopback, receiver in a second process\n",
             serialized_size(bench_state()));
  fmt::print(
      "one-way latency at 100 Hz, best effort depth 1 (the state's default QoS), {} samples\n"
      "after {} warm-up; CLOCK_MONOTONIC stamped before write() (asynchronous publication)\n"
      "and after take(), one clock for both processes; UDP+SHM: same-host data goes by SHM\n",
      samples, warmup);
  fmt::print("{:<24} {:<9} {:>10} {:>8} {:>8} {:>8}\n", "path", "transport", "received", "p50 us", "p99 us", "max us");
  int n = 0;
  for (const auto& p : paths) {
    const Latency l = measure_latency(p, domain, fmt::format("seafuse_bench_latency_{}", n++), samples, warmup);
    if (!l.error.empty())
      fmt::print("{:<24} {:<9} {}\n", p.name, p.transport, l.error);
    else
      fmt::print("{:<24} {:<9} {:>10} {:>8.0f} {:>8.0f} {:>8.0f}\n", p.name, p.transport,
                 fmt::format("{}/{}", l.received, l.sent), l.p50_us, l.p99_us, l.max_us);
  }
#ifndef SF_CYCLONE_PONG
  fmt::print("{:<24} {:<9} {}\n", "Fast DDS -> Cyclone DDS", "UDP", "not built (no CycloneDDS)");
#endif

  fmt::print(
      "max sustained rate: write() as fast as possible for {:g} s, KEEP_LAST 100 both ends;\n"
      "received/s from the first to the last sample received; not received = overwritten in the\n"
      "writer's history before it was sent, or dropped on the way (best effort)\n",
      seconds);
  fmt::print("{:<24} {:<9} {:<11} {:>11} {:>11} {:>9}\n", "path", "transport", "QoS", "written/s", "received/s",
             "not recv");
  for (const auto& p : paths)
    for (const bool reliable : {false, true}) {
      const Rate r = measure_rate(p, domain, reliable, fmt::format("seafuse_bench_rate_{}", n++), seconds);
      const char* qos = reliable ? "reliable" : "best effort";
      if (!r.error.empty())
        fmt::print("{:<24} {:<9} {:<11} {}\n", p.name, p.transport, qos, r.error);
      else
        fmt::print("{:<24} {:<9} {:<11} {:>11.0f} {:>11.0f} {:>8.1f}%\n", p.name, p.transport, qos, r.written_per_s,
                   r.received_per_s,
                   100.0 * static_cast<double>(r.written - r.received) / static_cast<double>(r.written));
    }
  return 0;
}

}  // namespace
}  // namespace sf

int main(int argc, char** argv) {
  try {
    if (argc > 1 && std::string(argv[1]) == "receive") return sf::receive_main(argc, argv);
    return sf::bench_main(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "dds_latency: %s\n", e.what());
    return 1;
  }
}
