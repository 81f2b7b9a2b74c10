#include "output/async_output.hpp"

#include <chrono>
#include <utility>

#include <spdlog/spdlog.h>

namespace sf {

AsyncOutput::AsyncOutput(std::unique_ptr<Output> output, std::size_t capacity, bool wait_when_full)
    : output_(std::move(output)),
      wants_measurements_(output_->wants_measurements()),
      wants_samples_(output_->wants_samples()),
      capacity_(capacity),
      wait_when_full_(wait_when_full),
      thread_([this] { run(); }) {}

AsyncOutput::~AsyncOutput() { close(); }

void AsyncOutput::on_state(const FusedState& state) { enqueue(state); }
void AsyncOutput::on_measurement(const Measurement& measurement) {
  if (wants_measurements_) enqueue(measurement);
}

void AsyncOutput::on_sample(const GeoreferencedSample& sample) {
  if (wants_samples_) enqueue(sample);
}

void AsyncOutput::enqueue(Entry entry) {
  pending_.push_back(std::move(entry));
  if (pending_.size() >= kHandOverAt) hand_over();
}

void AsyncOutput::hand_over() {
  if (pending_.empty()) return;
  {
    std::unique_lock lock(mutex_);
    for (Entry& entry : pending_) {
      if (wait_when_full_ && queued() >= capacity_) {
        wake_.notify_one();  // it may be asleep with a full queue: it has not been told yet
        space_.wait(lock, [this] { return closing_ || queued() < capacity_; });
      }
      if (closing_) break;
      if (queued() >= capacity_) {
        queue_[queue_front_++] = Entry{};  // the oldest, dropped (its memory freed now)
        if (dropped_++ % 1000 == 0)
          spdlog::warn("{}: output too slow, dropping oldest ({} dropped so far)", output_->describe(), dropped_);
        // Behind a stuck output the dropped places would pile up at the front:
        // removed once they are as many as the queue holds (amortised O(1)).
        if (queue_front_ >= capacity_) {
          queue_.erase(queue_.begin(), queue_.begin() + static_cast<std::ptrdiff_t>(queue_front_));
          queue_front_ = 0;
        }
      }
      queue_.push_back(std::move(entry));
    }
  }
  pending_.clear();
  wake_.notify_one();
}

void AsyncOutput::deliver(const Entry& e) {
  try {
    if (const auto* s = std::get_if<FusedState>(&e)) {
      output_->on_state(*s);
    } else if (const auto* m = std::get_if<Measurement>(&e)) {
      output_->on_measurement(*m);
    } else {
      output_->on_sample(std::get<GeoreferencedSample>(e));
    }
  } catch (const std::exception& ex) {
    last_error_ = ex.what();
    std::uint64_t errors = 0;
    {
      std::lock_guard lock(mutex_);
      errors = ++errors_;
    }
    // A disk or link that fails fails for every record: the first and every
    // thousandth are enough for the log; diagnostics carry the count.
    if (errors % 1000 == 1) spdlog::error("{}: {} ({} errors so far)", output_->describe(), ex.what(), errors);
  }
}

void AsyncOutput::flush_and_assess() {
  try {
    output_->flush();
  } catch (const std::exception& ex) {
    last_error_ = ex.what();
    std::lock_guard lock(mutex_);
    if (errors_++ % 1000 == 0) spdlog::error("{}: {}", output_->describe(), ex.what());
  }
  OutputHealth health = output_->health();
  std::lock_guard lock(mutex_);
  if (errors_ != errors_before_flush_ && health.state == "ok") {
    health.state = "failing";
    health.last_error = last_error_;
  }
  errors_before_flush_ = errors_;
  health_ = std::move(health);
}

void AsyncOutput::run() {
  using namespace std::chrono_literals;
  auto last_flush = std::chrono::steady_clock::now();
  std::vector<Entry> batch;  // swapped with queue_: the two keep their capacity
  std::unique_lock lock(mutex_);
  while (true) {
    wake_.wait_for(lock, 1s, [this] { return closing_ || queued() > 0; });
    batch.swap(queue_);
    const std::size_t first = std::exchange(queue_front_, 0);
    const bool closing = closing_;
    lock.unlock();
    space_.notify_all();
    for (std::size_t i = first; i < batch.size(); ++i) deliver(batch[i]);
    const std::size_t delivered = batch.size() - first;
    batch.clear();
    // Flush about once a second, so a power cut loses at most that much.
    if (closing || std::chrono::steady_clock::now() - last_flush >= 1s) {
      flush_and_assess();
      last_flush = std::chrono::steady_clock::now();
    }
    lock.lock();
    written_ += delivered;
    if (closing && queued() == 0) return;
  }
}

void AsyncOutput::close() {
  hand_over();
  {
    std::lock_guard lock(mutex_);
    if (closing_ && !thread_.joinable()) return;
    closing_ = true;
  }
  wake_.notify_one();
  space_.notify_all();
  if (thread_.joinable()) thread_.join();
}

std::uint64_t AsyncOutput::dropped() const {
  std::lock_guard lock(mutex_);
  return dropped_;
}

std::uint64_t AsyncOutput::written() const {
  std::lock_guard lock(mutex_);
  return written_;
}

OutputHealth AsyncOutput::health() const {
  std::lock_guard lock(mutex_);
  return health_;
}

std::uint64_t AsyncOutput::errors() const {
  std::lock_guard lock(mutex_);
  return errors_;
}

}  // namespace sf
