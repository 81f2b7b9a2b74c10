#pragma once
// Rows received and not yet committed: filled by the DDS threads, emptied by
// the writer. Bounded: beyond its capacity the oldest rows are given up and
// counted (they stay in the vessels' GeoPackages, and `seafuse collect
// --backfill` loads them afterwards).

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <mutex>
#include <vector>

#include "collect/fleet_schema.hpp"

namespace sf {

class RowBuffer {
 public:
  explicit RowBuffer(std::size_t capacity) : capacity_(capacity) {}

  /// Returns false when a row had to be given up to make room.
  bool push(FleetRow row) {
    bool dropped = false;
    {
      std::lock_guard lock(mutex_);
      if (rows_.size() >= capacity_) {
        rows_.pop_front();
        ++given_up_;
        dropped = true;
      }
      rows_.push_back(std::move(row));
      ++received_;
      peak_ = std::max(peak_, rows_.size());
    }
    ready_.notify_one();
    return !dropped;
  }

  /// Up to `max` of the oldest rows, waiting at most `wait` for the first.
  std::vector<FleetRow> take(std::size_t max, std::chrono::milliseconds wait) {
    std::unique_lock lock(mutex_);
    ready_.wait_for(lock, wait, [&] { return !rows_.empty(); });
    std::vector<FleetRow> out;
    const std::size_t n = std::min(max, rows_.size());
    out.reserve(n);
    for (std::size_t i = 0; i < n; ++i) {
      out.push_back(std::move(rows_.front()));
      rows_.pop_front();
    }
    return out;
  }

  struct Counts {
    std::uint64_t received = 0, given_up = 0;
    std::size_t held = 0, peak = 0;
  };
  Counts counts() const {
    std::lock_guard lock(mutex_);
    return {received_, given_up_, rows_.size(), peak_};
  }

 private:
  mutable std::mutex mutex_;
  std::condition_variable ready_;
  std::deque<FleetRow> rows_;
  std::size_t capacity_;
  std::uint64_t received_ = 0, given_up_ = 0;
  std::size_t peak_ = 0;
};

}  // namespace sf
