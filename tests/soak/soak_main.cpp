// seafuse_soak: a live vessel (`seafuse run` in its own process) on
// pseudo-terminals for minutes or hours, with faults on a schedule, sampling its
// resident set, descriptors, threads, the states' age at a DDS subscriber and
// the sensors' counters; writes soak.csv and soak.svg and prints a verdict
// (scripts/soak; a 3-minute run is a test in scripts/test).
//
// Each cycle (--cycle-s) injects, at fixed fractions of it: the GPS's serial
// adapter unplugged for 3 s (20 %), 2 s of garbage on the compass (40 %), a
// GPS outage of 15 % of the cycle (60 %), and a DDS subscriber that joins and
// leaves (80 %).

#include <spdlog/spdlog.h>
#include <CLI/CLI.hpp>

#include <dirent.h>
#include <unistd.h>
#include <algorithm>
#include <fstream>
#include <map>
#include <mutex>
#include <random>
#include <thread>

#include "Diagnostics.h"
#include "DiagnosticsPubSubTypes.h"
#include "FusedState.h"
#include "FusedStatePubSubTypes.h"
#include "dds/participant.hpp"
#include "dds/topic.hpp"
#include "live_vessel.hpp"
#include "soak_report.hpp"

namespace sf::soak {
namespace {

using StateReader = TopicReader<msg::FusedState, msg::FusedStatePubSubType>;
const TopicQos kStateQos{.reliable = true, .history_depth = 1000};
const TopicQos kDiagnosticsQos{.reliable = true, .history_depth = 1, .transient_local = true};

/// A field of /proc/<pid>/status ("VmRSS", "Threads"), as a number; -1 if absent.
double proc_status(int pid, const std::string& field) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/status");
  for (std::string line; std::getline(in, line);)
    if (line.rfind(field + ":", 0) == 0) return std::stod(line.substr(field.size() + 1));
  return -1;
}

int open_descriptors(int pid) {
  DIR* dir = opendir(("/proc/" + std::to_string(pid) + "/fd").c_str());
  if (!dir) return -1;
  int n = 0;
  while (const dirent* e = readdir(dir)) n += e->d_name[0] != '.';
  closedir(dir);
  return n;
}

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return -1;
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1))];
}

struct Options {
  double minutes = 120, sample_s = 60, cycle_s = 300, warmup_s = -1;
  double aim_mib_per_h = 0.5;
  /// Outside the tests' 100–229 (test_domain()), so a soak running beside them
  /// never shares their topics; two soaks at once need two domains.
  int domain = 230;
  std::string out = "soak-out";
  bool survey = true;  ///< a sonde and outputs.survey (the GeoPackage)
  bool truth = true;   ///< outputs.truth: the filter scored against the simulator's truth
  /// The runtime in this process: its heap in use is then read exactly
  /// (allocated and not freed), which pages touched late do not inflate.
  bool in_process = false;
  bool faults = true;  ///< false: the same vessel with nothing injected (a baseline)
};

/// What the subscriber side sees: state ages since the last sample, the latest
/// diagnostics of each sensor, the latest state's status.
class Observer {
 public:
  Observer(eprosima::fastdds::dds::DomainParticipant& p)
      : states_(p, "seafuse/fault_boat/state", kStateQos, [this](const msg::FusedState& s) { on_state(s); }),
        sensors_(p, "seafuse/fault_boat/diagnostics/sensors", kDiagnosticsQos, [this](const msg::SensorDiagnostics& d) {
          std::lock_guard lock(mutex_);
          sensors_latest_[d.sensor()] = d;
        }) {}

  void take(Sample& s) {
    std::lock_guard lock(mutex_);
    s.states = ages_ms_.size();
    s.age_p50_ms = quantile(ages_ms_, 0.5);
    s.age_p99_ms = quantile(ages_ms_, 0.99);
    ages_ms_.clear();
    for (const auto& [name, d] : sensors_latest_) {
      s.parse_errors += d.parse_errors();
      s.dropped += d.dropped();
      s.reconnects += d.reconnects();
    }
  }
  std::map<std::string, msg::SensorDiagnostics> sensors() const {
    std::lock_guard lock(mutex_);
    return sensors_latest_;
  }
  std::uint32_t last_status() const {
    std::lock_guard lock(mutex_);
    return last_status_;
  }

 private:
  void on_state(const msg::FusedState& s) {
    const double age_ms = static_cast<double>(host_now_ns() - s.t_ns()) * 1e-6;
    std::lock_guard lock(mutex_);
    ages_ms_.push_back(age_ms);
    last_status_ = s.status();
  }
  mutable std::mutex mutex_;
  std::vector<double> ages_ms_;
  std::map<std::string, msg::SensorDiagnostics> sensors_latest_;
  std::uint32_t last_status_ = 0;
  StateReader states_;
  TopicReader<msg::SensorDiagnostics, msg::SensorDiagnosticsPubSubType> sensors_;
};

/// The faults of one cycle, applied to the wire as events come due.
class FaultSchedule {
 public:
  FaultSchedule(test::LiveVessel& v, double cycle_s, bool enabled)
      : v_(v), cycle_ns_(static_cast<TimeNs>(cycle_s * 1e9)), enabled_(enabled) {}

  bool edit(test::WireEvent& e) {
    if (!enabled_) return true;
    const TimeNs into = (e.t_ns - v_.start_ns) % cycle_ns_;
    const std::int64_t cycle = (e.t_ns - v_.start_ns) / cycle_ns_;
    const auto in = [&](double from, TimeNs length_ns) {
      const TimeNs start = static_cast<TimeNs>(from * static_cast<double>(cycle_ns_));
      return into >= start && into < start + length_ns;
    };
    auto& gps = v_.wire<test::PtyWire>("gps");
    const bool unplugged = in(0.2, 3 * kNsPerSecond);
    if (unplugged && unplugged_cycle_ != cycle) {
      gps.unplug();
      unplugged_cycle_ = cycle;
      ++unplugs_;
    } else if (!unplugged && unplugged_cycle_ == cycle && !plugged_) {
      gps.plug();
      plugged_ = true;
    }
    if (unplugged) plugged_ = false;
    if (e.stream == "compass" && in(0.4, 2 * kNsPerSecond))
      for (auto& b : e.bytes) b = static_cast<std::uint8_t>(random_());
    if (e.stream == "gps" && in(0.6, cycle_ns_ * 15 / 100)) return false;
    return true;
  }
  int unplugs() const { return unplugs_; }

 private:
  test::LiveVessel& v_;
  TimeNs cycle_ns_;
  bool enabled_;
  std::int64_t unplugged_cycle_ = -1;
  bool plugged_ = true;
  int unplugs_ = 0;
  std::mt19937 random_{5};
};

int run(const Options& o) {
  const double warmup_s = o.warmup_s >= 0 ? o.warmup_s : std::max(2 * o.sample_s, 0.1 * o.minutes * 60);
  const int domain = o.domain;
  auto options = test::live_options(o.minutes * 60);
  options.in_child_process = !o.in_process;
  options.json_files = false;
  options.sonde = o.survey;
  options.truth = o.truth;
  options.outputs = std::string(o.survey ? "  survey: {filter: ekf, geopackage: survey.gpkg}\n" : "") +
                    "  dds:\n    - {domain: " + std::to_string(domain) +
                    ", interfaces: [127.0.0.1], peers: [127.0.0.1], topics: [{type: state, reliability: reliable, "
                    "history_depth: 1000}, {type: diagnostics, period_s: 1}]}\n";
  test::LiveVessel v(options);
  auto participant = make_participant(DdsParticipantOptions::loopback(domain));
  Observer observer(*participant);
  FaultSchedule faults(v, o.cycle_s, o.faults);

  std::vector<Sample> samples;
  std::atomic<bool> done{false};
  std::thread sampler([&] {
    while (!o.in_process && v.child_pid == 0 && !done) std::this_thread::sleep_for(std::chrono::milliseconds(10));
    const auto start = std::chrono::steady_clock::now();
    for (int k = 1; !done; ++k) {
      const auto due = start + std::chrono::milliseconds(static_cast<std::int64_t>(k * o.sample_s * 1000));
      std::int64_t churned = -1;
      while (!done && std::chrono::steady_clock::now() < due) {
        const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        const auto cycle = static_cast<std::int64_t>(t / o.cycle_s);
        if (o.faults && t - static_cast<double>(cycle) * o.cycle_s > 0.8 * o.cycle_s && churned != cycle) {
          StateReader joiner(*participant, "seafuse/fault_boat/state", kStateQos, [](const msg::FusedState&) {});
          std::this_thread::sleep_for(std::chrono::seconds(1));
          churned = cycle;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
      }
      const int pid = o.in_process ? getpid() : v.child_pid.load();
      if (done || pid == 0) break;
      Sample s;
      s.elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      s.rss_mib = proc_status(pid, "VmRSS") / 1024.0;
      s.threads = static_cast<int>(proc_status(pid, "Threads"));
      s.fds = open_descriptors(pid);
      if (o.in_process) s.heap_mib = static_cast<double>(test::heap_in_use_bytes()) / (1 << 20);
      observer.take(s);
      spdlog::info(
          "{:7.0f} s  RSS {:7.2f} MiB  fds {:3}  threads {:3}  states {:6}  age p50 {:6.2f} ms p99 {:6.2f} ms  "
          "errors {}  dropped {}  reconnects {}",
          s.elapsed_s, s.rss_mib, s.fds, s.threads, s.states, s.age_p50_ms, s.age_p99_ms, s.parse_errors, s.dropped,
          s.reconnects);
      samples.push_back(s);
    }
  });
  v.run([&](test::WireEvent& e) { return faults.edit(e); });
  done = true;
  sampler.join();

  std::filesystem::create_directories(o.out);
  const auto series = o.in_process ? &Sample::heap_mib : &Sample::rss_mib;
  const char* measured = o.in_process ? "heap in use" : "RSS";
  const Slope slope = slope_of(samples, warmup_s, series);
  write_csv(samples, std::filesystem::path(o.out) / "soak.csv");
  write_svg(samples, warmup_s, slope, series, std::filesystem::path(o.out) / "soak.svg");
  if (!o.in_process) std::ofstream(std::filesystem::path(o.out) / "run.log") << v.child_log();

  // The verdict. The slope's bound: the aim, unless a run this short cannot
  // tell the aim from its own noise: then 3 standard errors above it.
  std::vector<std::string> failures;
  const double bound = o.aim_mib_per_h + 3 * slope.standard_error_mib_per_h;
  if (slope.samples < 3) failures.push_back("fewer than 3 samples after warm-up");
  if (slope.mib_per_h > bound)
    failures.push_back(fmt::format("{} grows {:+.2f} MiB/h, above {:.2f} (aim {} + 3 × {:.2f} standard error)",
                                   measured, slope.mib_per_h, bound, o.aim_mib_per_h, slope.standard_error_mib_per_h));
  // Descriptors: the most open in the last cycle against the first after warm-up.
  int first_fds = -1, last_fds = -1;
  for (const auto& s : samples) {
    if (s.elapsed_s < warmup_s) continue;
    if (s.elapsed_s < warmup_s + o.cycle_s) first_fds = std::max(first_fds, s.fds);
    if (s.elapsed_s > samples.back().elapsed_s - o.cycle_s) last_fds = std::max(last_fds, s.fds);
  }
  if (last_fds > first_fds) failures.push_back(fmt::format("descriptors grew from {} to {}", first_fds, last_fds));
  const auto sensors = observer.sensors();
  if (auto gps = sensors.find("gps");
      gps == sensors.end() || gps->second.reconnects() < std::uint64_t(faults.unplugs()))
    failures.push_back(fmt::format("the GPS was unplugged {} times and reconnected {}", faults.unplugs(),
                                   gps == sensors.end() ? 0 : gps->second.reconnects()));
  for (const auto& [name, d] : sensors)
    if (d.state() != "ok") failures.push_back(name + " is " + d.state() + " at the end");
  if (observer.last_status() & kDeadReckoning) failures.push_back("the filter is dead reckoning at the end");
  if (!o.in_process && (!WIFEXITED(v.child_status) || WEXITSTATUS(v.child_status) != 0))
    failures.push_back(fmt::format("seafuse run exited with status {}", v.child_status));

  spdlog::info(
      "soak: {:.0f} min, {} samples; {} slope after {:.0f} s: {:+.3f} ± {:.3f} MiB/h (aim {}); descriptors "
      "{} → {}; GPS unplugged {} times; {} in {}",
      o.minutes, samples.size(), measured, warmup_s, slope.mib_per_h, slope.standard_error_mib_per_h, o.aim_mib_per_h,
      first_fds, last_fds, faults.unplugs(), failures.empty() ? "PASS" : "FAIL", o.out);
  for (const auto& f : failures) spdlog::error("soak: {}", f);
  return failures.empty() ? 0 : 1;
}

}  // namespace
}  // namespace sf::soak

int main(int argc, char** argv) {
  sf::soak::Options o;
  CLI::App app{"A live vessel with faults on a schedule: memory, descriptors, latency and recovery over time"};
  app.add_option("--minutes", o.minutes, "how long the survey plays")->capture_default_str();
  app.add_option("--sample-s", o.sample_s, "seconds between samples")->capture_default_str();
  app.add_option("--cycle-s", o.cycle_s, "seconds between repeats of the fault schedule")->capture_default_str();
  app.add_option("--warmup-s", o.warmup_s, "samples before this are not fitted (default: 10 % of the run)");
  app.add_option("--aim", o.aim_mib_per_h, "RSS slope aim, MiB/h")->capture_default_str();
  app.add_flag("--in-process", o.in_process, "the runtime in this process, its heap in use fitted instead of RSS");
  app.add_flag("!--no-faults", o.faults, "nothing injected: the baseline the faults are judged against");
  app.add_flag("!--no-survey", o.survey, "without the sonde and the survey GeoPackage");
  app.add_flag("!--no-truth", o.truth, "without outputs.truth (which holds the last 120 s of truth: a warm-up)");
  app.add_option("--domain", o.domain, "DDS domain of the vessel and the subscriber")->capture_default_str();
  app.add_option("--out", o.out, "folder for soak.csv, soak.svg and seafuse's log")->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  try {
    return sf::soak::run(o);
  } catch (const std::exception& e) {
    spdlog::error("soak: {}", e.what());
    return 2;
  }
}
