#pragma once
// Runs one Output on its own thread behind a bounded queue. Live, when the queue
// is full the oldest entry is dropped and counted: fusion never waits for an
// output. Replaying a recording, nothing is live to fall behind, so a full queue
// makes fusion wait instead and every output is complete.

#include <condition_variable>
#include <deque>
#include <memory>
#include <mutex>
#include <thread>
#include <variant>

#include "output/output.hpp"

namespace sf {

class AsyncOutput {
 public:
  AsyncOutput(std::unique_ptr<Output> output, std::size_t capacity, bool wait_when_full = false);
  ~AsyncOutput();

  void on_state(const FusedState& state);
  void on_measurement(const Measurement& measurement);
  void on_sample(const GeoreferencedSample& sample);
  /// Drains what is queued, flushes, and joins the thread.
  void close();

  std::uint64_t dropped() const;
  std::uint64_t written() const;
  /// The output's health as of its last flush; an output that threw since its
  /// previous flush is "failing" with the exception's message.
  OutputHealth health() const;
  /// Exceptions the output threw (each logged, the first of a run of them at once).
  std::uint64_t errors() const;
  std::string describe() const { return output_->describe(); }
  StateDemand state_demand() const { return output_->state_demand(); }

 private:
  using Entry = std::variant<FusedState, Measurement, GeoreferencedSample>;
  void enqueue(Entry entry);
  void run();
  void deliver(const Entry& entry);
  void flush_and_assess();

  std::unique_ptr<Output> output_;
  bool wants_measurements_, wants_samples_;
  std::size_t capacity_;
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::condition_variable space_;
  bool wait_when_full_;
  std::deque<Entry> queue_;
  bool closing_ = false;
  std::uint64_t dropped_ = 0;
  std::uint64_t written_ = 0;
  std::uint64_t errors_ = 0;
  std::uint64_t errors_before_flush_ = 0;  ///< run()'s thread only
  std::string last_error_;                 ///< run()'s thread only
  OutputHealth health_;
  std::thread thread_;
};

}  // namespace sf
