#pragma once
/// @file
/// Where a plugin's parser puts what it makes of the bytes: measurements, the
/// lines it could not use with the reason, and the few facts an operator should
/// read once (the sentence type chosen, the device's identity). A parser written
/// against this small interface does no I/O and no logging of its own, so a test
/// feeds it bytes and reads back exactly what it emitted; the plugin glue hands
/// it a SensorContextSink.

#include <string_view>

#include "sf/measurement.hpp"
#include "sf/plugin_log.hpp"
#include "sf/sensor_plugin.hpp"

namespace sf {

class MeasurementSink {
 public:
  virtual ~MeasurementSink() = default;
  /// A measurement, its header's two times set (the runtime sets sensor and seq).
  virtual void emit(Measurement measurement) = 0;
  /// Input not turned into a measurement: `what` a short reason, counted per
  /// reason ("bad checksum"), `detail` the offending text or value.
  virtual void reject(std::string_view what, std::string_view detail = {}) = 0;
  /// A fact for the operator, not about one line: which source was chosen, what
  /// the device said it is, a setting that contradicts the stream. Rare by contract
  /// (a change, not every line); a sink may ignore it.
  virtual void note(LogLevel /*level*/, std::string_view /*message*/) {}
};

/// The runtime's context as a sink: emit() → SensorContext::emit, reject() →
/// SensorContext::parse_error, note() → SensorContext::log().
class SensorContextSink final : public MeasurementSink {
 public:
  explicit SensorContextSink(SensorContext& context) : context_(context) {}
  void emit(Measurement measurement) override { context_.emit(std::move(measurement)); }
  void reject(std::string_view what, std::string_view detail = {}) override { context_.parse_error(what, detail); }
  void note(LogLevel level, std::string_view message) override { context_.log().log(level, message); }

 private:
  SensorContext& context_;
};

}  // namespace sf
