#pragma once
// The periodic line per sensor in the log (rate, bytes, errors, drops, age),
// every `stats_interval_s` of the vessel file, on the Asio thread.

#include <chrono>
#include <memory>
#include <vector>

#include <boost/asio/io_context.hpp>
#include <boost/asio/steady_timer.hpp>

#include "fusion/sensor_channel.hpp"

namespace sf {

class SensorRateLog {
 public:
  SensorRateLog(boost::asio::io_context& io, const std::vector<std::unique_ptr<SensorChannel>>& sensors,
                double interval_s);
  void start() { schedule(); }
  /// On the Asio thread. A wait that already expired has its handler queued
  /// with success, and a cancel() then does nothing to it: the flag keeps that
  /// handler from arming the timer again (it kept the demo's Asio thread alive
  /// after the replay, now and then).
  void cancel() {
    cancelled_ = true;
    timer_.cancel();
  }

 private:
  void schedule();
  void report();

  const std::vector<std::unique_ptr<SensorChannel>>& sensors_;
  double interval_s_;
  boost::asio::steady_timer timer_;
  bool cancelled_ = false;  // the Asio thread only
  std::vector<SensorCounters> previous_;
};

}  // namespace sf
