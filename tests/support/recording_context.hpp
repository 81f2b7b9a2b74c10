#pragma once
// A SensorContext that keeps what a plugin hands over, for parser tests; it is
// also a MeasurementSink, so a parser written against the sink is tested with it
// unchanged (a rejection is a parse error, a note a log line).

#include <map>
#include <string>
#include <vector>

#include "sf/measurement_sink.hpp"
#include "sf/sensor_plugin.hpp"

namespace sf::test {

class RecordingLog : public PluginLog {
 public:
  void log(LogLevel, std::string_view message) override { lines.emplace_back(message); }
  std::vector<std::string> lines;
};

class RecordingContext : public SensorContext, public MeasurementSink {
 public:
  void emit(Measurement m) override {
    m.header.sensor = "test";
    m.header.seq = measurements.size();
    measurements.push_back(std::move(m));
  }
  void write(std::span<const std::uint8_t> bytes) override { written.emplace_back(bytes.begin(), bytes.end()); }
  void parse_error(std::string_view what, std::string_view detail) override {
    ++errors[std::string(what)];
    error_details.emplace_back(detail);
  }
  PluginLog& log() override { return log_; }
  void reject(std::string_view what, std::string_view detail = {}) override { parse_error(what, detail); }
  void note(LogLevel level, std::string_view message) override { log_.log(level, message); }

  template <class T>
  std::vector<T> all() const {
    std::vector<T> out;
    for (const auto& m : measurements)
      if (const T* p = m.get_if<T>()) out.push_back(*p);
    return out;
  }
  int error_count() const {
    int n = 0;
    for (const auto& [k, v] : errors) n += v;
    return n;
  }

  std::vector<Measurement> measurements;
  std::map<std::string, int> errors;
  std::vector<std::string> error_details;
  std::vector<std::vector<std::uint8_t>> written;
  RecordingLog log_;
};

inline std::span<const std::uint8_t> bytes_of(std::string_view s) {
  return {reinterpret_cast<const std::uint8_t*>(s.data()), s.size()};
}

}  // namespace sf::test
