#pragma once
// A transport owns a device, socket or file and hands its bytes on. Live
// transports run on the runtime's Asio thread; replay is driven by ReplayDriver.

#include <cstdint>
#include <functional>
#include <span>
#include <string>

#include "sf/time.hpp"

namespace sf {

class Transport {
 public:
  /// Bytes in arrival order, with the host clock at arrival.
  using BytesHandler = std::function<void(std::span<const std::uint8_t>, TimeNs t_receive_ns)>;
  /// Called (on the transport thread) when the link comes up: `first` is false
  /// after a loss, when the plugin must drop partial input and re-command.
  using LinkHandler = std::function<void(bool first)>;

  virtual ~Transport() = default;
  virtual void start(BytesHandler on_bytes, LinkHandler on_link) = 0;
  /// Best effort: dropped (and logged) when the link is down.
  virtual void write(std::span<const std::uint8_t> bytes) = 0;
  virtual void stop() = 0;
  virtual std::string describe() const = 0;
  /// A live transport's data keeps coming in real time; a replay's does not.
  virtual bool live() const { return true; }
  /// The device or connection is open now (false while it is being reopened).
  /// Call it on the transport's thread.
  virtual bool connected() const { return true; }
};

/// Host clock, UTC nanoseconds, without steps: the system clock's reading at the
/// first call, carried forward by the monotonic clock. NTP slews both alike, so
/// the two agree until someone steps the system clock (set by hand, a first NTP
/// sync, a virtual machine resumed). Stepped, host-stamped measurements would
/// jump an hour ahead of the GPS's, or go back an hour and be refused as going
/// back for that hour; this clock keeps going instead (docs/architecture.md,
/// "Time").
TimeNs host_now_ns();
/// How far the system clock is now from host_now_ns(): 0 but for steps (and
/// the few microseconds between the two readings).
TimeNs host_clock_step_ns();

}  // namespace sf
