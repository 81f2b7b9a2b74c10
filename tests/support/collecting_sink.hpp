#pragma once
// A MeasurementSink that keeps what a parser emitted and counts its rejections by
// reason: what a parser test reads back.

#include <map>
#include <string>
#include <vector>

#include "sf/measurement_sink.hpp"

namespace sf::test {

struct CollectingSink final : MeasurementSink {
  void emit(Measurement m) override { measurements.push_back(std::move(m)); }
  void reject(std::string_view what, std::string_view) override { ++rejected[std::string(what)]; }
  void note(LogLevel, std::string_view message) override { notes.emplace_back(message); }
  /// The payloads of type T, in the order emitted.
  template <class T>
  std::vector<T> all() const {
    std::vector<T> out;
    for (const auto& m : measurements)
      if (const auto* p = m.get_if<T>()) out.push_back(*p);
    return out;
  }
  std::vector<Measurement> measurements;
  std::map<std::string, int> rejected;
  std::vector<std::string> notes;
};

}  // namespace sf::test
