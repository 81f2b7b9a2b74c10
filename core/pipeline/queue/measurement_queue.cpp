#include "queue/measurement_queue.hpp"

#include <algorithm>

namespace sf {

MeasurementQueue::MeasurementQueue(Options options) : options_(options) {}

SourceId MeasurementQueue::add_source(std::string name, bool live) {
  std::lock_guard lock(mutex_);
  sources_.push_back(Source{std::move(name), live});
  any_live_ = any_live_ || live;
  return static_cast<SourceId>(sources_.size() - 1);
}

MeasurementQueue::PushResult MeasurementQueue::push_locked(SourceId source, Measurement&& measurement) {
  const TimeNs t = measurement.header.t_valid_ns;
  Source& s = sources_.at(source);
  s.watermark = std::max(s.watermark, t);
  if (t < last_released_ns_ && !is_survey_record(measurement.kind())) {
    ++stats_.late;
    return PushResult::late;
  }
  if (heap_.size() >= options_.capacity) {
    ++stats_.overflow;
    return PushResult::overflow;
  }
  std::uint32_t slot;
  if (free_slots_.empty()) {
    slot = static_cast<std::uint32_t>(slots_.size());
    slots_.emplace_back();
  } else {
    slot = free_slots_.back();
    free_slots_.pop_back();
  }
  slots_[slot] = Item{std::move(measurement), source, any_live_ ? Clock::now() : Clock::time_point{}};
  heap_.push_back(Key{t, next_order_++, slot});
  std::push_heap(heap_.begin(), heap_.end(), Later{});
  ++stats_.pushed;
  stats_.max_size = std::max(stats_.max_size, heap_.size());
  return PushResult::accepted;
}

MeasurementQueue::PushResult MeasurementQueue::push(SourceId source, Measurement measurement) {
  PushResult result;
  {
    std::lock_guard lock(mutex_);
    result = push_locked(source, std::move(measurement));
    // A wake-up costs a system call: only when fusion is waiting for one (a
    // refused push still moved the watermark).
    if (!consumer_waiting_ || !wake_after_push()) return result;
  }
  ready_.notify_one();
  return result;
}

MeasurementQueue::BatchResult MeasurementQueue::push_batch(SourceId source, std::span<Measurement> batch) {
  BatchResult result;
  {
    std::lock_guard lock(mutex_);
    for (Measurement& m : batch) {
      switch (push_locked(source, std::move(m))) {
        case PushResult::accepted: ++result.accepted; break;
        case PushResult::late: ++result.late; break;
        case PushResult::overflow: ++result.overflow; break;
      }
    }
    if (!consumer_waiting_ || !wake_after_push()) return result;
  }
  ready_.notify_one();
  return result;
}

void MeasurementQueue::finish_source(SourceId source) {
  {
    std::lock_guard lock(mutex_);
    sources_.at(source).finished = true;
  }
  ready_.notify_all();
}

void MeasurementQueue::close() {
  {
    std::lock_guard lock(mutex_);
    closed_ = true;
  }
  ready_.notify_all();
  space_.notify_all();
}

bool MeasurementQueue::releasable(std::optional<Clock::time_point>& wait_until) const {
  wait_until.reset();
  if (heap_.empty()) return false;
  if (closed_ || heap_.size() >= options_.capacity) return true;
  const TimeNs t = heap_.front().t_valid_ns;
  const bool all_past =
      std::all_of(sources_.begin(), sources_.end(), [t](const Source& s) { return s.finished || s.watermark >= t; });
  if (all_past) return true;
  if (any_live_) {
    const auto deadline = slots_[heap_.front().slot].arrived + options_.reorder_window;
    if (Clock::now() >= deadline) return true;
    wait_until = deadline;
  }
  return false;
}

std::optional<MeasurementQueue::Released> MeasurementQueue::pop() {
  std::vector<Released> one;
  if (pop_batch(one, 1) == 0) return std::nullopt;
  return std::move(one.front());
}

std::size_t MeasurementQueue::pop_batch(std::vector<Released>& out, std::size_t max) {
  out.clear();
  std::unique_lock lock(mutex_);
  std::optional<Clock::time_point> wait_until;
  while (!releasable(wait_until)) {
    const bool all_finished = std::all_of(sources_.begin(), sources_.end(), [](const Source& s) { return s.finished; });
    if (heap_.empty() && (closed_ || all_finished)) return 0;
    consumer_waiting_ = true;
    // Nothing may go until some source moves on: a replay waiting for space must
    // push now, however full the queue (else neither side could go on).
    if (producers_waiting_ > 0) space_.notify_all();
    if (wait_until) {
      ready_.wait_until(lock, *wait_until);
    } else {
      ready_.wait(lock);
    }
    consumer_waiting_ = false;
  }
  do {
    out.push_back(release_top());
  } while (out.size() < max && releasable(wait_until));
  const bool wake_producers = producers_waiting_ > 0 && heap_.size() <= replay_low_mark();
  lock.unlock();
  if (wake_producers) space_.notify_all();
  return out.size();
}

MeasurementQueue::Released MeasurementQueue::release_top() {
  if (heap_.size() >= options_.capacity && !closed_) {
    // Count as forced only when the ordering rule alone would not have allowed it.
    const TimeNs t = heap_.front().t_valid_ns;
    const bool by_rule =
        std::all_of(sources_.begin(), sources_.end(), [t](const Source& s) { return s.finished || s.watermark >= t; });
    if (!by_rule) ++stats_.forced;
  }
  std::pop_heap(heap_.begin(), heap_.end(), Later{});
  const std::uint32_t slot = heap_.back().slot;
  heap_.pop_back();
  // The next item was most likely written by a producer on another core: ask for
  // its cache lines now, so that they travel while this one is handed over.
  if (!heap_.empty()) {
    const auto* next = reinterpret_cast<const char*>(&slots_[heap_.front().slot]);
    for (std::size_t line = 0; line < sizeof(Item); line += 64) __builtin_prefetch(next + line);
  }
  Released out{slots_[slot].source, std::move(slots_[slot].measurement)};
  free_slots_.push_back(slot);
  last_released_ns_ = std::max(last_released_ns_, out.measurement.header.t_valid_ns);
  ++stats_.released;
  return out;
}

// A replay needs to run only a little ahead of fusion: the driver interleaves
// the files by time, so what it holds back is about a chunk's worth per source.
// Filling a 65536-item queue instead cost ~14 MB of RSS for nothing
// (scripts/bench-replay).
std::size_t MeasurementQueue::replay_limit() const { return std::min(options_.capacity, kReplayAhead); }
std::size_t MeasurementQueue::replay_low_mark() const { return replay_limit() / 2; }

bool MeasurementQueue::wait_for_space() {
  std::unique_lock lock(mutex_);
  // Headroom for what one chunk may hold.
  const std::size_t headroom = std::max<std::size_t>(1, replay_limit() / 8);
  if (closed_ || heap_.size() + headroom <= replay_limit()) return !closed_;
  // Once full, wait until fusion has taken half (one wake-up per half a queue,
  // not one per measurement), or until fusion waits for data: what it holds
  // cannot go before some source's watermark moves (a chunk of one file far
  // ahead of another's), so the replay must push whatever the queue holds.
  ++producers_waiting_;
  // Fusion may be waiting for the wake-up pushes held back (replay_wake_batch).
  if (consumer_waiting_) ready_.notify_one();
  // (Fusion's flag alone is not enough: it stays set until fusion runs again,
  // after a push has given it something to take.)
  std::optional<Clock::time_point> ignored;
  space_.wait(lock, [&] {
    return closed_ || heap_.size() <= replay_low_mark() || (consumer_waiting_ && !releasable(ignored));
  });
  --producers_waiting_;
  return !closed_;
}

TimeNs MeasurementQueue::watermark(SourceId source) const {
  std::lock_guard lock(mutex_);
  return sources_.at(source).watermark;
}

std::size_t MeasurementQueue::size() const {
  std::lock_guard lock(mutex_);
  return heap_.size();
}

MeasurementQueue::Stats MeasurementQueue::stats() const {
  std::lock_guard lock(mutex_);
  return stats_;
}

}  // namespace sf
