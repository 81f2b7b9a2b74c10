#pragma once
// The one time-ordered queue that every sensor feeds and the fusion thread drains.
//
// Ordering (docs/architecture.md, "Ordering"): the item with
// the smallest time of validity is released once every unfinished source has
// handed over data at or past that time (its watermark). That rule alone decides
// when every source is a replay, so a replay gives the same order at any speed.
// With live sources, an item is also released once it has waited longer than the
// reorder window, so a silent sensor delays fusion by at most the window.
// An item older than one already released is late: counted and dropped — except a
// survey record (sf::is_survey_record: water quality, depth, current, quantity),
// which no in-tree filter consumes and which a probe's response lag legitimately
// dates seconds back: it is released at once, and georeferencing looks back for
// the states around it. The queue
// holds at most `capacity` items: a live push into a full queue is dropped and
// counted; when full, the oldest item is released at once (counted as forced).

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <limits>
#include <mutex>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "sf/measurement.hpp"

namespace sf {

using SourceId = std::uint32_t;

class MeasurementQueue {
 public:
  using Clock = std::chrono::steady_clock;

  struct Options {
    std::chrono::nanoseconds reorder_window{std::chrono::milliseconds(100)};
    std::size_t capacity = 65536;
    /// With no live source, fusion waiting for data is woken once this many
    /// items are queued (or a source finishes, or a replay waits for space),
    /// not at every push: an unpaced replay otherwise hands over a chunk at a
    /// time, and each hand-over is a sleep and a wake-up on both sides (a
    /// quarter of a 10-hour replay's time on 2 cores). 1: at every push, what
    /// a paced replay needs.
    std::size_t replay_wake_batch = 1;
  };

  enum class PushResult { accepted, late, overflow };

  /// Most items a replay keeps queued ahead of fusion.
  static constexpr std::size_t kReplayAhead = 8192;

  struct Released {
    SourceId source;
    Measurement measurement;
  };

  struct Stats {
    std::uint64_t pushed = 0;
    std::uint64_t released = 0;
    std::uint64_t late = 0;
    std::uint64_t overflow = 0;
    std::uint64_t forced = 0;  ///< released before the ordering rule allowed (queue full)
    std::size_t max_size = 0;
  };

  explicit MeasurementQueue(Options options);

  /// Registers a source before any push. `live`: its data arrives in real time.
  SourceId add_source(std::string name, bool live);

  /// Thread-safe. Updates the source's watermark.
  PushResult push(SourceId source, Measurement measurement);
  struct BatchResult {
    std::size_t accepted = 0, late = 0, overflow = 0;
  };
  /// push() for each measurement of `batch` (moved from) under one lock, with at
  /// most one wake-up: what a replay hands over in chunks.
  BatchResult push_batch(SourceId source, std::span<Measurement> batch);
  /// The source will push no more (end of a replay, sensor stopped).
  void finish_source(SourceId source);
  /// Blocks until an item may be released; nullopt once every source has
  /// finished (or close() was called) and the queue is empty.
  std::optional<Released> pop();
  /// pop() for up to `max` items at once, under one lock: blocks as pop() does
  /// for the first, then takes those that may go now. Fills `out` (cleared
  /// first; its capacity is reused) and returns how many; 0 as pop()'s nullopt.
  std::size_t pop_batch(std::vector<Released>& out, std::size_t max);
  /// Stops waiting for watermarks: what is held is released in order, then pop()
  /// returns nullopt.
  void close();

  /// Replay back-pressure: returns at once while the queue holds less than a
  /// replay needs ahead of fusion (kReplayAhead, or the capacity if smaller,
  /// less headroom for one chunk's measurements); past that, blocks until fusion
  /// has drained it to half, or until fusion waits for data (what is queued
  /// cannot go before some source moves on). False after close().
  bool wait_for_space();

  TimeNs watermark(SourceId source) const;
  std::size_t size() const;
  Stats stats() const;

 private:
  // The heap orders small keys; the measurements stay in their slots, so that
  // a push or a pop moves a measurement once rather than at every level of the heap.
  struct Item {
    Measurement measurement;
    SourceId source;
    Clock::time_point arrived;  ///< for the reorder window (live sources only)
  };
  struct Key {
    TimeNs t_valid_ns;
    std::uint64_t order;  // push order: ties in time release in arrival order
    std::uint32_t slot;   // in slots_
  };
  struct Later {
    bool operator()(const Key& a, const Key& b) const {
      if (a.t_valid_ns != b.t_valid_ns) return a.t_valid_ns > b.t_valid_ns;
      return a.order > b.order;
    }
  };
  struct Source {
    std::string name;
    bool live;
    bool finished = false;
    TimeNs watermark = std::numeric_limits<TimeNs>::min();
  };

  /// With the lock held: may the top item go now? If not, until when to wait.
  bool releasable(std::optional<Clock::time_point>& wait_until) const;
  Released release_top();  ///< with the lock held and the heap not empty
  PushResult push_locked(SourceId source, Measurement&& measurement);
  std::size_t replay_limit() const;
  std::size_t replay_low_mark() const;
  /// With the lock held: whether a push should wake fusion if it waits.
  bool wake_after_push() const { return any_live_ || heap_.size() >= options_.replay_wake_batch; }

  Options options_;
  mutable std::mutex mutex_;
  std::condition_variable ready_;
  std::condition_variable space_;
  std::vector<Key> heap_;  // a binary heap under Later: the earliest item at front()
  std::vector<Item> slots_;
  std::vector<std::uint32_t> free_slots_;
  std::vector<Source> sources_;
  bool any_live_ = false;
  bool closed_ = false;
  bool consumer_waiting_ = false;  ///< pop() is waiting on ready_
  int producers_waiting_ = 0;      ///< replays waiting on space_
  std::uint64_t next_order_ = 0;
  TimeNs last_released_ns_ = std::numeric_limits<TimeNs>::min();
  Stats stats_;
};

}  // namespace sf
