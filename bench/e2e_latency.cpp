// Latency from a sensor's bytes arriving to the fused state reaching a DDS
// subscriber, through a real `seafuse run`: a GPS (topcon_gps) on a serial port
// (a pseudo-terminal; or a UDP port on loopback), the linear KF, and the
// fused-state topic at its default QoS (best effort, depth 1) on a loopback DDS
// link. `scripts/bench` runs it.
//
//   e2e_latency --seafuse PATH [--transport pty|udp] [--seconds S] [--domain D]
//               [--port P] [--work DIR]
//
// Method. This program is the GPS and the subscriber: every 200 ms, on the UTC
// 200 ms boundary, it writes an RMC and then a GGA for that epoch, stamping
// CLOCK_MONOTONIC just before the GGA's write (the GGA completes the fix:
// without GST in the stream the parser emits it at once). Its reader stamps each
// state on arrival; the state's time of validity is the fix's, which names the
// epoch. Both stamps are on one clock in one process, so arrival − send is the
// one-way latency through the runtime's transport, parser, queue, filter,
// output thread and DDS. The linear KF publishes one state per fix; the GPS/INS
// EKF would add the queue's wait for its slowest live source (up to the reorder
// window) and is not measured here.
//
// Prints `key value` lines: sent, received, p50_us, p90_us, p99_us, max_us, and
// slowest_us (the eight slowest epochs).

#include <arpa/inet.h>
#include <fcntl.h>
#include <fmt/format.h>
#include <netinet/in.h>
#include <pty.h>
#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <termios.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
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

std::string with_checksum(const std::string& body) {
  unsigned sum = 0;
  for (char c : body) sum ^= static_cast<unsigned char>(c);
  return fmt::format("${}*{:02X}\r\n", body, sum);
}

// NMEA ddmm.mmmmmm / dddmm.mmmmmm of a positive angle in degrees.
std::string nmea_angle(double deg, int degree_digits) {
  const int whole = static_cast<int>(deg);
  return fmt::format("{:0{}d}{:09.6f}", whole, degree_digits, (deg - whole) * 60.0);
}

// The RMC and GGA of one epoch (UTC ns since the epoch, on a 10 ms boundary).
std::pair<std::string, std::string> epoch_sentences(long long utc_ns, int index) {
  const time_t seconds = static_cast<time_t>(utc_ns / 1'000'000'000LL);
  const int centis = static_cast<int>(utc_ns / 10'000'000LL % 100);
  tm t{};
  gmtime_r(&seconds, &t);
  const std::string hhmmss = fmt::format("{:02d}{:02d}{:02d}.{:02d}", t.tm_hour, t.tm_min, t.tm_sec, centis);
  // A boat drifting north at 0.5 m/s from Lausanne-Ouchy, with a little jitter.
  const double lat = 46.49 + index * 0.1 / 111'132.0 + 2e-6 * std::sin(index * 1.7);
  const double lon = 6.62 + 2e-6 * std::cos(index * 2.3);
  const std::string position = fmt::format("{},N,{},E", nmea_angle(lat, 2), nmea_angle(lon, 3));
  const std::string rmc = with_checksum(fmt::format("GPRMC,{},A,{},0.97,0.0,{:02d}{:02d}{:02d},,,A", hhmmss, position,
                                                    t.tm_mday, t.tm_mon + 1, t.tm_year % 100));
  const std::string gga = with_checksum(fmt::format("GPGGA,{},{},1,11,0.90,372.000,M,49.500,M,,", hhmmss, position));
  return {rmc, gga};
}

// Nearest rank: the smallest value with at least q of the samples at or below it.
double percentile(const std::vector<double>& sorted, double q) {
  const auto rank = static_cast<std::size_t>(std::ceil(q * static_cast<double>(sorted.size())));
  return sorted[std::max<std::size_t>(rank, 1) - 1];
}

int run(int argc, char** argv) {
  std::string seafuse;
  double seconds = 20;
  int domain = 198, port = 39517;
  std::string transport = "pty";
  std::filesystem::path work = std::filesystem::temp_directory_path() / "seafuse-e2e-latency";
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string flag = argv[i], value = argv[i + 1];
    if (flag == "--seafuse")
      seafuse = value;
    else if (flag == "--seconds")
      seconds = std::stod(value);
    else if (flag == "--domain")
      domain = std::stoi(value);
    else if (flag == "--port")
      port = std::stoi(value);
    else if (flag == "--work")
      work = value;
    else if (flag == "--transport")
      transport = value;
  }
  if (transport != "pty" && transport != "udp") {
    std::fprintf(stderr, "e2e_latency: --transport is pty or udp\n");
    return 2;
  }
  // The GPS's end of its serial line: a pseudo-terminal in raw mode, as a
  // USB-serial adapter would be.
  int master = -1;
  std::string device;
  if (transport == "pty") {
    termios raw{};
    cfmakeraw(&raw);
    int slave = -1;
    char name[128];
    if (openpty(&master, &slave, name, &raw, nullptr) != 0) {
      std::fprintf(stderr, "e2e_latency: openpty failed\n");
      return 1;
    }
    device = name;  // the slave stays open here, so bytes written early are kept
  }
  if (seafuse.empty()) {
    std::fprintf(stderr, "usage: %s --seafuse PATH [--seconds S] [--domain D] [--port P] [--work DIR]\n", argv[0]);
    return 2;
  }
  std::filesystem::create_directories(work);
  const std::string topic = "seafuse/e2e_bench/state";
  const auto vessel = work / "e2e-latency.yaml";
  std::ofstream(vessel) << fmt::format(
      "# Written by bench/e2e_latency: a GPS through the linear KF onto DDS.\n"
      "vessel: e2e_bench\n"
      "log: {{level: info, stats_interval_s: 3600}}\n"
      "sensors:\n"
      "  - name: gps_main\n"
      "    plugin: topcon_gps\n"
      "    transport: {}\n"
      "filters:\n"
      "  - {{name: kf, plugin: linear_kf, inputs: [gps_main]}}\n"
      "outputs:\n"
      "  dds:\n"
      "    - name: boat\n"
      "      domain: {}\n"
      "      interfaces: [127.0.0.1]\n"
      "      peers: [127.0.0.1]\n"
      "      topics:\n"
      "        - {{type: state, name: {}}}   # best effort, keep last 1: the default\n",
      transport == "pty" ? fmt::format("{{type: serial, device: {}, baud: 115200}}", device)
                         : fmt::format("{{type: udp, bind: 127.0.0.1, port: {}}}", port),
      domain, topic);

  std::mutex mutex;
  std::vector<std::pair<long long, long long>> arrivals;  // state time of validity, arrival
  auto participant = make_participant(DdsParticipantOptions::loopback(domain));
  FusedStateReader reader(*participant, topic, TopicQos{false, 100}, [&](const msg::FusedState& m) {
    const long long now = monotonic_ns();
    std::lock_guard lock(mutex);
    arrivals.emplace_back(m.t_ns(), now);
  });

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  const std::string log = (work / "e2e-latency.log").string();
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  std::vector<std::string> args = {seafuse, "run", vessel.string()};
  std::vector<char*> child_argv;
  for (auto& a : args) child_argv.push_back(a.data());
  child_argv.push_back(nullptr);
  pid_t child = -1;
  if (posix_spawn(&child, seafuse.c_str(), &actions, nullptr, child_argv.data(), environ) != 0) {
    std::fprintf(stderr, "e2e_latency: cannot start %s\n", seafuse.c_str());
    return 1;
  }
  posix_spawn_file_actions_destroy(&actions);

  const int sock = ::socket(AF_INET, SOCK_DGRAM, 0);
  sockaddr_in to{};
  to.sin_family = AF_INET;
  to.sin_port = htons(static_cast<std::uint16_t>(port));
  to.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  auto send = [&](const std::string& s) {
    if (master >= 0)
      (void)!::write(master, s.data(), s.size());
    else
      ::sendto(sock, s.data(), s.size(), 0, reinterpret_cast<const sockaddr*>(&to), sizeof to);
  };

  // Epochs from now on: the first seconds (start-up, discovery, the filter's first
  // fix) are warm-up, not counted.
  const double warmup_s = 5;
  std::map<long long, long long> sent_at;  // epoch (UTC ns) → send stamp
  const long long period_ns = 200'000'000;
  auto next = std::chrono::system_clock::now();
  const int epochs = static_cast<int>((warmup_s + seconds) * 5);
  for (int i = 0; i < epochs; ++i) {
    const long long now_ns =
        std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch())
            .count();
    const long long epoch_ns = (now_ns / period_ns + 1) * period_ns;
    next = std::chrono::system_clock::time_point(std::chrono::nanoseconds(epoch_ns));
    std::this_thread::sleep_until(next);
    const auto [rmc, gga] = epoch_sentences(epoch_ns, i);
    send(rmc);
    const long long stamp = monotonic_ns();
    send(gga);
    if (i >= warmup_s * 5) sent_at[epoch_ns] = stamp;
  }
  std::this_thread::sleep_for(500ms);
  ::close(sock);
  ::kill(child, SIGINT);
  if (master >= 0) ::close(master);
  ::waitpid(child, nullptr, 0);

  std::vector<double> latency_us;
  {
    std::lock_guard lock(mutex);
    for (const auto& [t_valid, arrived] : arrivals) {
      // The fix's time of validity is the epoch's, to the parser's centisecond.
      const auto it = sent_at.find((t_valid + period_ns / 2) / period_ns * period_ns);
      if (it != sent_at.end()) latency_us.push_back((arrived - it->second) * 1e-3);
    }
  }
  std::printf("sent %zu\nreceived %zu\n", sent_at.size(), latency_us.size());
  if (latency_us.empty()) {
    std::fprintf(stderr, "e2e_latency: no state received; see %s\n", log.c_str());
    return 1;
  }
  std::sort(latency_us.begin(), latency_us.end());
  std::printf("p50_us %.0f\np90_us %.0f\np99_us %.0f\nmax_us %.0f\n", percentile(latency_us, 0.5),
              percentile(latency_us, 0.9), percentile(latency_us, 0.99), latency_us.back());
  // The slowest epochs one by one: with 5 epochs a second, p99 is the second or
  // third slowest, and whether it is one outlier or a step in the distribution
  // shows only here.
  std::printf("slowest_us");
  for (std::size_t i = 0; i < std::min<std::size_t>(8, latency_us.size()); ++i)
    std::printf(" %.0f", latency_us[latency_us.size() - 1 - i]);
  std::printf("\n");
  return 0;
}

}  // namespace
}  // namespace sf

int main(int argc, char** argv) {
  try {
    return sf::run(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "e2e_latency: %s\n", e.what());
    return 1;
  }
}
