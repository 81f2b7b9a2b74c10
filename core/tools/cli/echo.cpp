#include "cli/echo.hpp"

#include <atomic>
#include <chrono>
#include <csignal>
#include <mutex>
#include <thread>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "dds/fused_state_topic.hpp"
#include "json/json_conversion.hpp"

namespace sf {

namespace {

std::atomic<bool> g_echo_interrupted{false};
extern "C" void on_signal(int) { g_echo_interrupted = true; }

std::string status_text(std::uint32_t status) {
  static constexpr std::pair<std::uint32_t, const char*> kNames[] = {{kPositionValid, "pos"},
                                                                     {kVelocityValid, "vel"},
                                                                     {kAttitudeValid, "att"},
                                                                     {kHeadingValid, "hdg"},
                                                                     {kDeadReckoning, "DR"},
                                                                     {kAligning, "align"},
                                                                     {kInitialising, "init"},
                                                                     {kSensorFault, "FAULT"},
                                                                     {kCovarianceRepaired, "P-repaired"},
                                                                     {kSmoothed, "smoothed"},
                                                                     {kSmootherDisagrees, "F/B-DISAGREE"}};
  std::string s;
  for (const auto& [bit, name] : kNames)
    if (status & bit) {
      // Appended piece by piece: GCC 12 warns (-Wrestrict, a false positive) on "|" + std::string.
      if (!s.empty()) s += '|';
      s += name;
    }
  return s.empty() ? "-" : s;
}

std::string table_line(const msg::FusedState& m) {
  const double sigma_n = std::sqrt(m.cov()[0]), sigma_e = std::sqrt(m.cov()[10]);
  const auto& v = m.v_ned_mps();
  const std::string heading = (m.status() & kHeadingValid) ? fmt::format("yaw {:5.1f}°", m.rpy_deg()[2]) : "yaw   -  ";
  return fmt::format(
      "{} {}/{} lat {:.7f} lon {:.7f} h {:.2f} m | v NED {:+.2f} {:+.2f} {:+.2f} m/s "
      "| {} | σN {:.2f} σE {:.2f} m, h95 {:.2f} m | {}",
      format_iso8601(m.t_ns()), m.vessel(), m.filter(), m.lat_deg(), m.lon_deg(), m.height_m(), v[0], v[1], v[2],
      heading, sigma_n, sigma_e, m.h95_m(), status_text(m.status()));
}

nlohmann::json json_line(const msg::FusedState& m) {
  nlohmann::json j = to_json(from_message(m));
  j["vessel"] = m.vessel();
  return j;
}

}  // namespace

std::uint64_t echo_states(const EchoOptions& options, std::FILE* out) {
  using Clock = std::chrono::steady_clock;
  auto participant = make_participant(options.dds);
  std::mutex mutex;
  std::uint64_t received = 0;
  Clock::time_point last_data = Clock::now();
  FusedStateReader reader(*participant, options.topic, TopicQos{options.reliable, 100}, [&](const msg::FusedState& m) {
    std::lock_guard lock(mutex);
    last_data = Clock::now();
    if (received++ % options.every != 0) return;
    const std::string line = options.json ? json_line(m).dump() : table_line(m);
    fmt::print(out, "{}\n", line);
    std::fflush(out);
  });
  spdlog::info("listening on DDS domain {} topic '{}'", options.dds.domain, options.topic);
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  const auto start = Clock::now();
  bool seen_data = false;
  while (!g_echo_interrupted) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    std::lock_guard lock(mutex);
    seen_data = seen_data || received > 0;
    if (options.count > 0 && received >= options.count) break;
    const auto now = Clock::now();
    if (options.timeout_s > 0 && now - start > std::chrono::duration<double>(options.timeout_s)) break;
    if (options.idle_exit_s > 0 && seen_data && now - last_data > std::chrono::duration<double>(options.idle_exit_s))
      break;
  }
  std::lock_guard lock(mutex);
  return received;
}

}  // namespace sf
