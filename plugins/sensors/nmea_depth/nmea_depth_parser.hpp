#pragma once
// Echo-sounder sentences → sf::DepthSounding (docs/nmea-depth.md). Pure: bytes
// and receive times in, measurements and rejections out through a
// MeasurementSink; no I/O, no clock, no logging.
//
// Sentences, from any talker (SD for a sounder): DPT (depth below the
// transducer, the transducer's offset, optionally the range in use), DBT (depth
// below the transducer in feet, metres and fathoms), DBS (depth below the
// surface, same fields), and MTW (water temperature, emitted as a Quantity).
// One sounding per ping: only one depth sentence type produces soundings
// (DepthConfig::source), because a sounder sending DPT + DBT for one ping would
// otherwise count each depth twice.

#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "depth_config.hpp"
#include "sf/measurement_sink.hpp"
#include "sf/nmea.hpp"
#include "sf/preferred_source.hpp"

namespace sf {

class NmeaDepthParser {
 public:
  /// A DBS and a DBT received this close together belong to one ping: their
  /// difference is the transducer's draft.
  static constexpr TimeNs kSamePingNs = kNsPerSecond / 2;
  /// `auto`: a source silent this long (receive time) gives way to the type that
  /// still arrives, preferred or not.
  static constexpr TimeNs kSourceSilentNs = 5 * kNsPerSecond;

  explicit NmeaDepthParser(DepthConfig config);

  void feed(std::span<const std::uint8_t> bytes, TimeNs t_receive_ns, MeasurementSink& sink);
  /// After a reconnect: drops a partial sentence and the half of a DBS/DBT pair
  /// (the chosen source stays: the same sounder is back).
  void reset();

  /// The sentence type producing soundings; nullopt while `auto` has seen none.
  std::optional<DepthSource> source() const { return source_.chosen(); }
  /// The draft soundings carry: the configured one, else what the stream told.
  std::optional<double> draft_m() const { return config_.draft_m ? config_.draft_m : stream_draft_m_; }
  /// The draft the stream itself states (DPT offset, DBS − DBT), whatever is configured.
  std::optional<double> stream_draft_m() const { return stream_draft_m_; }

 private:
  /// A depth as one sentence states it.
  struct Reading {
    DepthSource source;
    double depth_m;                     ///< below the transducer (DPT, DBT) or the surface (DBS)
    std::optional<double> offset_m;     ///< DPT: + transducer to waterline, − to keel
    std::optional<double> max_range_m;  ///< DPT: the range scale in use
  };
  struct Timed {
    double depth_m;
    TimeNs t_receive_ns;
  };

  void on_sentence(const nmea::Sentence& s, TimeNs t_receive_ns, MeasurementSink& sink);
  std::optional<Reading> read_dpt(MeasurementSink& sink);
  std::optional<Reading> read_three_units(DepthSource source, MeasurementSink& sink);
  void on_water_temperature(TimeNs t_receive_ns, MeasurementSink& sink);
  void learn_draft(const Reading& reading, TimeNs t_receive_ns);
  void emit_sounding(const Reading& reading, TimeNs t_receive_ns, MeasurementSink& sink);

  DepthConfig config_;
  nmea::Framer framer_;
  std::vector<std::string_view> fields_;
  PreferredSource<DepthSource> source_;
  std::optional<double> stream_draft_m_;
  std::optional<Timed> last_dbt_, last_dbs_;
};

}  // namespace sf
