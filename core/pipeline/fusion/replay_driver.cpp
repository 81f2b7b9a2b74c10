#include "fusion/replay_driver.hpp"

#include <chrono>
#include <limits>
#include <optional>

#include <spdlog/spdlog.h>

namespace sf {

ReplayDriver::ReplayDriver(std::vector<Source> sources, MeasurementQueue& queue)
    : sources_(std::move(sources)), queue_(queue) {}

ReplayDriver::~ReplayDriver() {
  stop();
  join();
}

void ReplayDriver::start() {
  if (sources_.empty()) {
    done_ = true;
    return;
  }
  thread_ = std::thread([this] { run(); });
}

void ReplayDriver::join() {
  if (thread_.joinable()) thread_.join();
}

void ReplayDriver::run() {
  using Clock = std::chrono::steady_clock;
  std::vector<bool> active(sources_.size(), true);
  std::size_t remaining = sources_.size();
  // Paced replay: data time t maps to wall time wall0 + (t − t0) / speed.
  std::optional<TimeNs> t0;
  Clock::time_point wall0;

  while (remaining > 0 && !stop_) {
    // The furthest-behind source goes next (one that has not produced a
    // measurement yet first); the next one behind it bounds its turn.
    std::size_t next = 0;
    TimeNs lowest = std::numeric_limits<TimeNs>::max(), second = lowest;
    bool found = false;
    for (std::size_t i = 0; i < sources_.size(); ++i) {
      if (!active[i]) continue;
      const TimeNs w = sources_[i].channel->latest_valid_ns();
      if (!found || w < lowest) {
        if (found) second = lowest;
        lowest = w;
        next = i;
        found = true;
      } else if (w < second) {
        second = w;
      }
    }
    if (!queue_.wait_for_space()) break;
    Source& source = sources_[next];
    const double speed = source.transport->speed();
    // As fast as it reads, a source keeps its turn while it is still behind the
    // next one, for up to kChunksPerTurn chunks and kMeasurementsPerTurn
    // measurements, pushed to the queue as one batch: a recording of one IMU
    // sample per chunk would otherwise take the queue's lock several times per
    // sample. Paced, one chunk a turn, so that the sleeps below keep time.
    const std::size_t turn = speed <= 0 ? kChunksPerTurn : 1;
    bool ended = false;
    source.channel->begin_batch();
    for (std::size_t k = 0; k < turn; ++k) {
      if (!source.transport->deliver_next_chunk()) {
        ended = true;
        break;
      }
      if (source.channel->latest_valid_ns() > second || source.channel->batched() >= kMeasurementsPerTurn) break;
    }
    source.channel->end_batch();
    if (ended) {
      active[next] = false;
      --remaining;
      source.channel->stop();  // lets the plugin hand over what it still holds
      source.channel->finish();
      spdlog::info("{}: end of replay ({} bytes)", source.channel->name(), source.transport->bytes_read());
      continue;
    }
    if (speed <= 0) continue;
    const TimeNs w = source.channel->latest_valid_ns();
    if (w == std::numeric_limits<TimeNs>::min()) continue;
    if (!t0) {
      t0 = w;
      wall0 = Clock::now();
    }
    const auto due = wall0 + std::chrono::nanoseconds(static_cast<std::int64_t>(static_cast<double>(w - *t0) / speed));
    // Sleep only once ahead by a few milliseconds: every sleep overshoots a little,
    // and a 100 Hz recording would otherwise pay that overshoot 100 times a second.
    if (due - Clock::now() < std::chrono::milliseconds(5)) continue;
    // Sleep in short steps so that stop() is honoured promptly.
    while (!stop_ && Clock::now() < due)
      std::this_thread::sleep_for(std::min<Clock::duration>(due - Clock::now(), std::chrono::milliseconds(50)));
  }
  for (std::size_t i = 0; i < sources_.size(); ++i) {
    if (!active[i]) continue;
    sources_[i].channel->stop();
    sources_[i].channel->finish();
  }
  done_ = true;
}

}  // namespace sf
