#include "run/host_clock_watch.hpp"

#include <cstdlib>

#include <spdlog/spdlog.h>

#include "transport/transport.hpp"

namespace sf {

void HostClockWatch::schedule() {
  timer_.expires_after(std::chrono::seconds(1));
  timer_.async_wait([this](const boost::system::error_code& ec) {
    if (ec || cancelled_) return;
    look();
    schedule();
  });
}

void HostClockWatch::look() {
  const TimeNs offset = host_clock_step_ns();
  if (std::llabs(offset - reported_ns_) < kStepNs) return;
  spdlog::warn(
      "the host's clock was stepped by {:+.3f} s (it is now {:+.3f} s from the time this run started with); seafuse "
      "keeps its own time going without the step, so nothing fused jumps: its host times are now that far from the "
      "system clock's. Restart seafuse to adopt the new time",
      ns_to_seconds(offset - reported_ns_), ns_to_seconds(offset));
  reported_ns_ = offset;
}

}  // namespace sf
