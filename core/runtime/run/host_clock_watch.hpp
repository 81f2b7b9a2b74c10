#pragma once
// Says in the log when the host's system clock is stepped under a running
// vessel. seafuse's own host time (host_now_ns) does not follow the step, so
// nothing fused jumps; the operator learns that its times are now that far from
// the system clock's, and that a restart adopts the new time.

#include <boost/asio/io_context.hpp>
#include <boost/asio/steady_timer.hpp>

#include "sf/time.hpp"

namespace sf {

class HostClockWatch {
 public:
  /// A difference that grows by more than this between two looks is a step:
  /// well above the microseconds between the two clocks' readings and any slew.
  static constexpr TimeNs kStepNs = 500'000'000;

  explicit HostClockWatch(boost::asio::io_context& io) : timer_(io) {}
  void start() { schedule(); }
  /// On the Asio thread (SensorRateLog::cancel() says why the flag).
  void cancel() {
    cancelled_ = true;
    timer_.cancel();
  }

  /// One look (the timer's, once a second): logs a step since the last look.
  void look();

 private:
  void schedule();

  boost::asio::steady_timer timer_;
  bool cancelled_ = false;  // the Asio thread only
  TimeNs reported_ns_ = 0;  ///< the system clock's offset as last reported (0: none)
};

}  // namespace sf
