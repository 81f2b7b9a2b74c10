#pragma once
// Runs one Output on its own thread behind a bounded queue. Live, when the queue
// is full the oldest entry is dropped and counted: fusion never waits for an
// output. Replaying a recording, nothing is live to fall behind, so a full queue
// makes fusion wait instead and every output is complete.
//
// Entries are handed to the thread in bulk: the producer (the fusion thread)
// gathers them and hands them over at hand_over() (after each batch fusion takes
// from the measurement queue) or every kHandOverAt entries, one lock and at most
// one wake-up for all. Handed over one by one, an output thread faster than fusion
// slept after each entry and fusion paid a system call to wake it, per state.

#include <condition_variable>
#include <memory>
#include <mutex>
#include <thread>
#include <variant>
#include <vector>

#include "output/output.hpp"

namespace sf {

class AsyncOutput {
 public:
  AsyncOutput(std::unique_ptr<Output> output, std::size_t capacity, bool wait_when_full = false);
  ~AsyncOutput();

  void on_state(const FusedState& state);
  void on_measurement(const Measurement& measurement);
  void on_sample(const GeoreferencedSample& sample);
  /// Passes what the producer gathered to the output's thread (the producer's thread only).
  void hand_over();
  /// Hands over, drains what is queued, flushes, and joins the thread.
  void close();

  static constexpr std::size_t kHandOverAt = 256;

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
  // A vector swapped whole with the thread's (a deque of entries this size
  // allocated one node per entry); entries before queue_front_ were dropped
  // (at most capacity_ of them: the vector holds at most twice the capacity).
  std::vector<Entry> queue_;
  std::size_t queue_front_ = 0;
  std::size_t queued() const { return queue_.size() - queue_front_; }
  std::vector<Entry> pending_;  ///< the producer's, until hand_over()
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
