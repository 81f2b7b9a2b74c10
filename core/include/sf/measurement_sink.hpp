#pragma once
/// @file
/// Where a plugin's parser puts what it makes of the bytes: measurements, and the
/// lines it could not use with the reason. A parser written against this small
/// interface does no I/O and no logging, so a test feeds it bytes and reads back
/// exactly what it emitted; the plugin glue hands it a SensorContextSink.

#include <string_view>

#include "sf/measurement.hpp"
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
};

/// The runtime's context as a sink: emit() → SensorContext::emit, reject() →
/// SensorContext::parse_error.
class SensorContextSink final : public MeasurementSink {
 public:
  explicit SensorContextSink(SensorContext& context) : context_(context) {}
  void emit(Measurement measurement) override { context_.emit(std::move(measurement)); }
  void reject(std::string_view what, std::string_view detail = {}) override { context_.parse_error(what, detail); }

 private:
  SensorContext& context_;
};

}  // namespace sf
