#include "transport/transport.hpp"

#include <chrono>

namespace sf {

namespace {

TimeNs system_now_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch())
      .count();
}

TimeNs steady_now_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

/// UTC minus the monotonic clock, read once.
TimeNs utc_minus_steady_ns() {
  static const TimeNs offset = system_now_ns() - steady_now_ns();
  return offset;
}

}  // namespace

TimeNs host_now_ns() { return steady_now_ns() + utc_minus_steady_ns(); }

TimeNs host_clock_step_ns() { return system_now_ns() - host_now_ns(); }

}  // namespace sf
