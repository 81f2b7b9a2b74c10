#include "run/sensor_rate_log.hpp"

#include <spdlog/spdlog.h>

namespace sf {

SensorRateLog::SensorRateLog(boost::asio::io_context& io, const std::vector<std::unique_ptr<SensorChannel>>& sensors,
                             double interval_s)
    : sensors_(sensors), interval_s_(interval_s), timer_(io), previous_(sensors.size()) {}

void SensorRateLog::schedule() {
  timer_.expires_after(std::chrono::milliseconds(static_cast<std::int64_t>(interval_s_ * 1000)));
  timer_.async_wait([this](const boost::system::error_code& ec) {
    if (ec || cancelled_) return;
    report();
    schedule();
  });
}

void SensorRateLog::report() {
  const TimeNs now = host_now_ns();
  for (std::size_t i = 0; i < sensors_.size(); ++i) {
    SensorChannel& sensor = *sensors_[i];
    const SensorCounters c = sensor.counters();
    const double rate = static_cast<double>(c.messages - previous_[i].messages) / interval_s_;
    const std::string age = c.last_message_host_ns == 0
                                ? std::string("no message yet")
                                : fmt::format("last {:.1f} s ago", ns_to_seconds(now - c.last_message_host_ns));
    spdlog::info("{}: {:.1f} msg/s, {} bytes, {} parse errors, {} dropped, {}{}", sensor.name(), rate, c.bytes,
                 c.parse_errors, c.dropped_late + c.dropped_overflow, age,
                 sensor.transport().connected() ? "" : "; disconnected, reopening");
    previous_[i] = c;
  }
}

}  // namespace sf
