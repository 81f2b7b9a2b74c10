#include "sf/device_clock.hpp"

#include <cmath>

namespace sf {

DeviceClock::DeviceClock(double ticks_per_second, std::uint64_t wrap_ticks, TimeNs known_latency_ns, TimeNs window_ns,
                         TimeNs resync_after_ns)
    : ns_per_tick_(1e9 / ticks_per_second),
      wrap_ticks_(wrap_ticks),
      known_latency_ns_(known_latency_ns),
      window_ns_(window_ns),
      resync_after_ns_(resync_after_ns) {}

void DeviceClock::reset() {
  last_ticks_.reset();
  last_device_ns_.reset();
  last_receive_ns_.reset();
  minimum_.clear();
  wraps_ = 0;
}

TimeNs DeviceClock::to_utc(std::uint64_t ticks, TimeNs t_receive_ns) {
  ticks %= wrap_ticks_;
  if (last_ticks_) {
    const bool paused = t_receive_ns - *last_receive_ns_ > resync_after_ns_;
    if (ticks < *last_ticks_) {
      // Backwards: a wrap if the counter was near its end, else a device reset.
      if (*last_ticks_ - ticks > wrap_ticks_ / 2 && !paused) {
        ++wraps_;
      } else {
        reset();
        ++resyncs_;
      }
    } else if (paused) {
      reset();
      ++resyncs_;
    }
  }
  const double unwrapped = static_cast<double>(wraps_) * static_cast<double>(wrap_ticks_) + static_cast<double>(ticks);
  const auto device_ns = static_cast<TimeNs>(std::llround(unwrapped * ns_per_tick_));
  last_ticks_ = ticks;
  last_device_ns_ = device_ns;
  last_receive_ns_ = t_receive_ns;

  // Sliding-window minimum of the offset (monotonic deque: O(1) amortised).
  const TimeNs offset = t_receive_ns - device_ns;
  while (!minimum_.empty() && minimum_.back().second >= offset) minimum_.pop_back();
  minimum_.emplace_back(device_ns, offset);
  while (minimum_.front().first < device_ns - window_ns_) minimum_.pop_front();
  return device_ns + minimum_.front().second - known_latency_ns_;
}

}  // namespace sf
