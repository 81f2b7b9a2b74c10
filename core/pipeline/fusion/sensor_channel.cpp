#include "fusion/sensor_channel.hpp"

#include <spdlog/spdlog.h>

#include <limits>

#include "sf/validate.hpp"

namespace sf {

namespace {
// The first few errors of each reason are logged in full; after that, one line per
// this many, so a wrong baud rate cannot flood the log.
constexpr std::uint64_t kLoggedErrorsPerReason = 5;
constexpr std::uint64_t kErrorLogInterval = 1000;

// Offending input may be binary: show it as text with \xNN escapes, at most 120 bytes.
std::string printable(std::string_view raw) {
  std::string out;
  for (const char c : raw.substr(0, 120)) {
    const auto byte = static_cast<unsigned char>(c);
    if (byte >= 0x20 && byte < 0x7f) {
      out += c;
    } else {
      static constexpr char kHex[] = "0123456789abcdef";
      out += "\\x";
      out += kHex[byte >> 4];
      out += kHex[byte & 0xf];
    }
  }
  if (raw.size() > 120) out += "…";
  return out;
}
}  // namespace

SensorChannel::SensorChannel(std::string name, std::shared_ptr<PluginLibrary> library,
                             std::unique_ptr<SensorPlugin> plugin, MeasurementQueue& queue, TimeNs max_time_ahead_ns)
    : name_(std::move(name)),
      library_(std::move(library)),
      plugin_(std::move(plugin)),
      queue_(queue),
      source_(0),
      log_(name_),
      max_time_ahead_ns_(max_time_ahead_ns) {
  last_valid_ns_.fill(std::numeric_limits<TimeNs>::min());
}

SensorChannel::~SensorChannel() {
  transport_.reset();
  plugin_.reset();  // before library_ unloads the code
}

void SensorChannel::attach(std::unique_ptr<Transport> transport) {
  transport_ = std::move(transport);
  source_ = queue_.add_source(name_, transport_->live());
}

void SensorChannel::start() {
  transport_->start([this](std::span<const std::uint8_t> b, TimeNs t) { on_bytes(b, t); },
                    [this](bool first) { on_link(first); });
}

template <class Call>
void SensorChannel::guarded(const char* call, Call&& f) {
  if (disabled_) return;
  try {
    f();
  } catch (const std::exception& e) {
    plugin_failed(call, e.what());
  } catch (...) {
    plugin_failed(call, "an exception not derived from std::exception");
  }
}

void SensorChannel::plugin_failed(const char* call, const char* what) {
  std::lock_guard lock(counters_mutex_);
  const std::uint64_t n = ++counters_.plugin_errors;
  ++counters_.errors_by_reason["plugin threw an exception"];
  if (n <= kLoggedErrorsPerReason || n % kErrorLogInterval == 0)
    spdlog::error("{}: plugin threw in {}(): {} ({} so far)", name_, call, what, n);
  if (n >= kMaxPluginErrors) {
    disabled_ = true;
    counters_.plugin_disabled = true;
    spdlog::error(
        "{}: plugin threw {} times: it is no longer called and the sensor is reported "
        "faulty; the other sensors and the filters go on",
        name_, n);
  }
}

void SensorChannel::on_link(bool first) {
  if (first || !started_) {
    started_ = true;
    guarded("start", [&] { plugin_->start(*this); });
  } else {
    {
      std::lock_guard lock(counters_mutex_);
      ++counters_.reconnects;
    }
    guarded("on_reconnect", [&] { plugin_->on_reconnect(*this); });
  }
}

void SensorChannel::on_bytes(std::span<const std::uint8_t> bytes, TimeNs t_receive_ns) {
  {
    std::lock_guard lock(counters_mutex_);
    counters_.bytes += bytes.size();
  }
  // What the plugin emits from these bytes goes to the queue at once when it
  // returns: one lock and at most one wake-up of fusion per read, not per
  // measurement (a replay's chunk holds a hundred IMU samples).
  begin_batch();
  guarded("on_bytes", [&] { plugin_->on_bytes(bytes, t_receive_ns, *this); });
  end_batch();
}

void SensorChannel::end_batch() {
  if (--batch_depth_ > 0 || collected_.empty()) return;
  const auto result = queue_.push_batch(source_, collected_);
  collected_.clear();
  if (result.late > 0 || result.overflow > 0) count_refused(result.late, result.overflow);
}

void SensorChannel::count_refused(std::uint64_t late, std::uint64_t overflow) {
  std::lock_guard lock(counters_mutex_);
  for (std::uint64_t i = 0; i < late; ++i) {
    if (counters_.dropped_late++ < kLoggedErrorsPerReason)
      spdlog::warn(
          "{}: measurement older than the reorder window, dropped (raise "
          "queue.reorder_window_ms if this sensor has that much latency)",
          name_);
  }
  for (std::uint64_t i = 0; i < overflow; ++i) {
    if (counters_.dropped_overflow++ % kErrorLogInterval == 0)
      spdlog::warn("{}: measurement queue full, {} dropped so far", name_, counters_.dropped_overflow);
  }
}

void SensorChannel::stop() {
  if (!transport_ || stopped_) return;
  stopped_ = true;
  if (started_) guarded("stop", [&] { plugin_->stop(*this); });
  transport_->stop();
}

void SensorChannel::finish() {
  if (finished_) return;
  finished_ = true;
  queue_.finish_source(source_);
}

bool SensorChannel::plausible_time(const Measurement& m) {
  const TimeNs t = m.header.t_valid_ns;
  // Live, the queue releases by the host clock: a fix dated an hour ahead would
  // sit an hour in it, and every later one would look out of order to the
  // filters. No sensor reports the future, so such a time is a glitch.
  // (A raw-file replay is stamped on arrival with the host clock, after the
  // recorded times: this only ever passes.)
  // (Compared without subtracting t: an out-of-tree plugin may send any value.)
  if (m.header.t_receive_ns > 0 && t > m.header.t_receive_ns + max_time_ahead_ns_) {
    parse_error(
        "time of validity ahead of its receive time (a bad timestamp, or a host "
        "clock not synchronised to UTC)",
        fmt::format("{:.3f} s ahead", static_cast<double>(t - m.header.t_receive_ns) * 1e-9));
    return false;
  }
  // A survey record (a sonde's lag groups) may go back in time on purpose; the
  // queue takes it late, and the georeferencer places it by its own time.
  if (is_survey_record(m.kind())) return true;
  TimeNs& last = last_valid_ns_[static_cast<std::size_t>(m.kind())];
  if (t <= last) {
    // The same fix twice would be fused twice (its information counted double);
    // one from the past would reach the filters out of order.
    if (t == last)
      parse_error("time of validity repeats the previous one", "");
    else
      parse_error(
          "time of validity goes back",
          fmt::format("{:.3f} s before the previous one", (static_cast<double>(last) - static_cast<double>(t)) * 1e-9));
    return false;
  }
  last = t;
  return true;
}

void SensorChannel::emit(Measurement measurement) {
  if (const auto why = contract_violation(measurement)) {
    {
      std::lock_guard lock(counters_mutex_);
      ++counters_.invalid_measurements;
    }
    return parse_error("measurement breaks the SDK contract (not fused)", *why);
  }
  if (!plausible_time(measurement)) return;
  measurement.header.sensor = name_;
  measurement.header.seq = next_seq_++;
  {
    std::lock_guard lock(counters_mutex_);
    ++counters_.messages;
    counters_.last_message_host_ns = host_now_ns();
    counters_.errors_since_message = 0;
    counters_.first_error_since_message_host_ns = 0;
    warned_no_valid_data_ = false;
  }
  latest_valid_ns_ = std::max(latest_valid_ns_, measurement.header.t_valid_ns);
  if (batch_depth_ > 0) return collected_.push_back(std::move(measurement));
  const auto result = queue_.push(source_, std::move(measurement));
  if (result == MeasurementQueue::PushResult::late) count_refused(1, 0);
  if (result == MeasurementQueue::PushResult::overflow) count_refused(0, 1);
}

void SensorChannel::write(std::span<const std::uint8_t> bytes) { transport_->write(bytes); }

void SensorChannel::parse_error(std::string_view what, std::string_view detail) {
  if (error_observer_) error_observer_(what, detail);
  std::lock_guard lock(counters_mutex_);
  ++counters_.parse_errors;
  auto it = counters_.errors_by_reason.find(what);
  if (it == counters_.errors_by_reason.end()) it = counters_.errors_by_reason.emplace(std::string(what), 0).first;
  const std::uint64_t n = ++it->second;
  if (n <= kLoggedErrorsPerReason) {
    spdlog::warn("{}: {}{}{}", name_, what, detail.empty() ? "" : ": ", printable(detail));
  } else if (n % kErrorLogInterval == 0) {
    spdlog::warn("{}: {} ({} so far)", name_, what, n);
  }
  note_error_without_data(what);
}

void SensorChannel::note_error_without_data(std::string_view what) {
  const TimeNs now = host_now_ns();
  if (counters_.errors_since_message++ == 0) counters_.first_error_since_message_host_ns = now;
  if (warned_no_valid_data_ || counters_.errors_since_message < kNoValidDataErrors ||
      now - counters_.first_error_since_message_host_ns < kNoValidDataNs)
    return;
  warned_no_valid_data_ = true;
  spdlog::warn(
      "{}: no valid data for {:.1f} s: {} parse errors and no measurement (the latest: {}). Bytes arrive but do "
      "not parse: is the port's baud rate the device's, and is this the device the plugin expects?",
      name_, ns_to_seconds(now - counters_.first_error_since_message_host_ns), counters_.errors_since_message, what);
}

SensorCounters SensorChannel::counters() const {
  std::lock_guard lock(counters_mutex_);
  return counters_;
}

}  // namespace sf
