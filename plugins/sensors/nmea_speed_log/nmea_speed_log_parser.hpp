#pragma once
// Speed-log sentences → sf::WaterSpeed (docs/nmea-speed-log.md). Pure: bytes and
// receive times in, measurements and rejections out through a MeasurementSink;
// no I/O, no clock, no logging.
//
// Sentences, from any talker (VW for a log): VBW (dual-ground/water speed: the
// longitudinal and transverse speeds through the water, with a validity flag) and
// VHW (water speed and heading: the forward speed through the water, with the
// heading the log was given). One measurement per reading: only one sentence type
// produces them (SpeedLogConfig::source), as a log sending both would otherwise
// count each speed twice.

#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "sf/measurement_sink.hpp"
#include "sf/nmea.hpp"
#include "sf/preferred_source.hpp"
#include "speed_log_config.hpp"

namespace sf {

class NmeaSpeedLogParser {
 public:
  /// `auto`: a source silent this long (receive time) gives way to the type that
  /// still arrives, preferred or not.
  static constexpr TimeNs kSourceSilentNs = 5 * kNsPerSecond;

  explicit NmeaSpeedLogParser(SpeedLogConfig config);

  void feed(std::span<const std::uint8_t> bytes, TimeNs t_receive_ns, MeasurementSink& sink);
  /// After a reconnect: drops a partial sentence (the chosen source stays).
  void reset() { framer_.reset(); }

  /// The sentence type producing measurements; nullopt while `auto` has seen none.
  std::optional<WaterSpeedSource> source() const { return source_.chosen(); }

 private:
  /// A speed through the water as one sentence states it, in m/s, before calibration.
  struct Reading {
    WaterSpeedSource source;
    double forward_mps;
    std::optional<double> starboard_mps;
    std::optional<double> heading_true_deg;
  };

  void on_sentence(const nmea::Sentence& s, TimeNs t_receive_ns, MeasurementSink& sink);
  std::optional<Reading> read_vbw(MeasurementSink& sink);
  std::optional<Reading> read_vhw(MeasurementSink& sink);
  std::optional<double> number(std::size_t field, MeasurementSink& sink);
  void emit(const Reading& reading, TimeNs t_receive_ns, MeasurementSink& sink);

  SpeedLogConfig config_;
  nmea::Framer framer_;
  std::vector<std::string_view> fields_;
  PreferredSource<WaterSpeedSource> source_;
};

}  // namespace sf
