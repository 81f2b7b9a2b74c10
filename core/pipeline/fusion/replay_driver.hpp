#pragma once
// Feeds every replay source from its own thread, always reading next from the
// source that is furthest behind in time, so all recordings advance together and
// the queue stays small. With a speed factor, it sleeps so that data time runs at
// `speed` × wall time.

#include <atomic>
#include <thread>
#include <vector>

#include "fusion/sensor_channel.hpp"
#include "queue/measurement_queue.hpp"
#include "transport/replay_transport.hpp"

namespace sf {

class ReplayDriver {
 public:
  struct Source {
    SensorChannel* channel;
    ReplayTransport* transport;
  };

  ReplayDriver(std::vector<Source> sources, MeasurementQueue& queue);
  ~ReplayDriver();

  void start();
  /// Stops early (SIGINT during a replay); the sources are finished either way.
  void stop() { stop_ = true; }
  void join();
  bool done() const { return done_; }

 private:
  static constexpr std::size_t kChunksPerTurn = 64;
  static constexpr std::size_t kMeasurementsPerTurn = 64;
  void run();

  std::vector<Source> sources_;
  MeasurementQueue& queue_;
  std::atomic<bool> stop_{false};
  std::atomic<bool> done_{false};
  std::thread thread_;
};

}  // namespace sf
