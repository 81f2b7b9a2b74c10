#pragma once
// One sensor instance at run time: its transport, its plugin, and the counters
// the runtime reports. It is the plugin's SensorContext.

#include <array>
#include <atomic>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "fusion/plugin_log_sink.hpp"
#include "plugins/plugin_loader.hpp"
#include "queue/measurement_queue.hpp"
#include "sf/sensor_plugin.hpp"
#include "transport/transport.hpp"

namespace sf {

struct SensorCounters {
  std::uint64_t bytes = 0;
  std::uint64_t messages = 0;
  std::uint64_t parse_errors = 0;
  std::uint64_t dropped_late = 0;
  std::uint64_t dropped_overflow = 0;
  std::uint64_t reconnects = 0;
  /// Exceptions the plugin threw (each call is guarded; the runtime goes on).
  std::uint64_t plugin_errors = 0;
  /// Measurements that broke the SDK contract (sf/validate.hpp): counted, not fused.
  std::uint64_t invalid_measurements = 0;
  /// The plugin threw kMaxPluginErrors times and is no longer called: the sensor
  /// is reported faulty.
  bool plugin_disabled = false;
  /// Host clock when the last message was emitted (a replay's recorded receive
  /// times are in the past: age is measured on this clock). 0: none yet.
  TimeNs last_message_host_ns = 0;
  /// Parse errors since the last measurement, and the host time of the first of
  /// them (0: none): bytes that arrive but never parse (a wrong baud rate) show here.
  std::uint64_t errors_since_message = 0;
  TimeNs first_error_since_message_host_ns = 0;
  std::map<std::string, std::uint64_t, std::less<>> errors_by_reason;
};

class SensorChannel : public SensorContext {
 public:
  using ErrorObserver = std::function<void(std::string_view what, std::string_view detail)>;

  /// After this many exceptions a plugin is no longer called (docs/writing-a-plugin.md,
  /// "When a plugin fails"): a plugin that throws on every line would otherwise fill
  /// the log and cost every byte a stack unwinding.
  static constexpr std::uint64_t kMaxPluginErrors = 100;
  /// Parse errors for this long, and at least kNoValidDataErrors of them, with no
  /// measurement in between: logged once with a hint (a wrong baud rate or device).
  static constexpr TimeNs kNoValidDataNs = 3 * kNsPerSecond;
  static constexpr std::uint64_t kNoValidDataErrors = 5;

  /// `max_time_ahead_ns`: how far after its receive time a measurement may be
  /// dated (see QueueConfig::max_time_ahead_s).
  SensorChannel(std::string name, std::shared_ptr<PluginLibrary> library, std::unique_ptr<SensorPlugin> plugin,
                MeasurementQueue& queue, TimeNs max_time_ahead_ns = kNsPerSecond);
  ~SensorChannel() override;

  /// Takes the transport and registers the sensor as a queue source. Every
  /// source is registered before any starts, so none is released early.
  void attach(std::unique_ptr<Transport> transport);
  /// Starts the transport; the plugin's start() runs when the link is up.
  void start();
  /// Calls the plugin's stop() and stops the transport (on the transport's thread
  /// for live transports; on the caller's for a replay).
  void stop();
  /// The source is finished: no more measurements will come.
  void finish();
  /// Destroys the transport (after stop()): its Asio objects must not outlive
  /// the io_context they were made with.
  void release_transport() { transport_.reset(); }
  /// Before start(): `observer` also sees every parse error (`seafuse decode` prints them).
  void observe_errors(ErrorObserver observer) { error_observer_ = std::move(observer); }

  const std::string& name() const { return name_; }
  SourceId source() const { return source_; }
  Transport& transport() { return *transport_; }
  SensorCounters counters() const;

  /// Between the two, what the plugin emits is held and pushed to the queue as
  /// one batch at end_batch() (on_bytes() does the same for each read). The
  /// transport's thread only, as the two below.
  void begin_batch() { ++batch_depth_; }
  void end_batch();
  /// Measurements held in the current batch.
  std::size_t batched() const { return collected_.size(); }
  /// The latest time of validity emitted: the queue's watermark for this source,
  /// known without its lock. The minimum TimeNs before the first.
  TimeNs latest_valid_ns() const { return latest_valid_ns_; }

  // SensorContext
  void emit(Measurement measurement) override;
  void write(std::span<const std::uint8_t> bytes) override;
  void parse_error(std::string_view what, std::string_view detail) override;
  PluginLog& log() override { return log_; }

 private:
  void on_bytes(std::span<const std::uint8_t> bytes, TimeNs t_receive_ns);
  /// Counts (and logs the first of) measurements the queue refused.
  void count_refused(std::uint64_t late, std::uint64_t overflow);
  /// Calls into the plugin, catching what it throws (`call` names the entry point).
  template <class Call>
  void guarded(const char* call, Call&& f);
  void plugin_failed(const char* call, const char* what);
  void on_link(bool first);
  /// Rejects (counting the reason) a time of validity that cannot be true.
  bool plausible_time(const Measurement& m);
  /// counters_mutex_ held: counts a parse error towards "no valid data" and warns once.
  void note_error_without_data(std::string_view what);

  std::string name_;
  std::shared_ptr<PluginLibrary> library_;  // declared before plugin_: outlives it
  std::unique_ptr<SensorPlugin> plugin_;
  MeasurementQueue& queue_;
  SourceId source_;
  std::unique_ptr<Transport> transport_;
  PluginLogSink log_;
  ErrorObserver error_observer_;
  std::uint64_t next_seq_ = 0;
  TimeNs max_time_ahead_ns_;
  /// Per measurement kind, the last time of validity handed on (emit's thread only).
  std::array<TimeNs, kMeasurementKindCount> last_valid_ns_;
  /// emit() collects rather than pushes inside a batch (the transport's thread only).
  int batch_depth_ = 0;
  std::vector<Measurement> collected_;
  TimeNs latest_valid_ns_ = std::numeric_limits<TimeNs>::min();
  bool started_ = false;
  bool stopped_ = false;
  bool finished_ = false;
  bool disabled_ = false;              // the plugin's thread only
  bool warned_no_valid_data_ = false;  // under counters_mutex_
  mutable std::mutex counters_mutex_;
  SensorCounters counters_;
};

}  // namespace sf
