#pragma once
// Digital-compass sentences → sf::Attitude (docs/compass.md). Pure: bytes and
// receive times in, measurements and error reports out through a MeasurementSink;
// no I/O, no clock.
//
// Formats: NMEA HDG, HDT, HDM and XDR PITCH/ROLL from any talker; Honeywell
// HMR3000 $PTNTHPR; OceanServer OS5000 "$C…P…R…T…*cc". One measurement per
// heading epoch: only one heading sentence type (CompassConfig::heading_from)
// produces measurements, because a compass sending HDG + HDT + HDM for one epoch
// would otherwise count the same heading three times in a filter.
//
// Conventions: headings in degrees clockwise from north, [0, 360); declination,
// variation and deviation east positive (true = magnetic + declination, magnetic =
// compass + deviation). Pitch and roll are passed through in the device's own sign
// convention.

#include <cstdint>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "compass_config.hpp"
#include "sf/measurement_sink.hpp"
#include "sf/nmea.hpp"

namespace sf {

class NmeaCompassParser {
 public:
  /// XDR pitch/roll arriving at most this long (receive time) before a heading are
  /// attached to it.
  static constexpr TimeNs kXdrMaxAgeNs = kNsPerSecond / 2;

  explicit NmeaCompassParser(CompassConfig config);

  void feed(std::span<const std::uint8_t> bytes, TimeNs t_receive_ns, MeasurementSink& sink);
  /// After a reconnect: drops a partial sentence and pending XDR pitch/roll (the
  /// chosen heading source stays).
  void reset();

  /// The sentence type producing measurements; nullopt while `auto` has not seen one.
  std::optional<HeadingSource> heading_source() const { return selected_; }

 private:
  /// A heading as one sentence gives it, before any correction.
  struct HeadingReading {
    HeadingSource source;
    double heading_deg;                   ///< magnetic (compass) heading, or true for HDT
    std::optional<double> deviation_deg;  ///< HDG's own field
    std::optional<double> variation_deg;  ///< HDG's own field
    std::optional<double> pitch_deg;
    std::optional<double> roll_deg;
  };
  struct PendingAngle {
    double value_deg;
    TimeNs t_receive_ns;
  };

  void on_sentence(const nmea::Sentence& s, TimeNs t_receive_ns, MeasurementSink& sink);
  void on_hdg(const nmea::Sentence& s, TimeNs t_receive_ns, MeasurementSink& sink);
  void on_hdt_or_hdm(const nmea::Sentence& s, HeadingSource source, TimeNs t_receive_ns, MeasurementSink& sink);
  void on_xdr(const nmea::Sentence& s, TimeNs t_receive_ns, MeasurementSink& sink);
  void on_ptnthpr(const nmea::Sentence& s, TimeNs t_receive_ns, MeasurementSink& sink);
  void on_os5000(const nmea::Sentence& s, TimeNs t_receive_ns, MeasurementSink& sink);
  void on_heading(const HeadingReading& reading, TimeNs t_receive_ns, MeasurementSink& sink);
  double heading_true_deg(const HeadingReading& reading, MeasurementSink& sink);
  std::optional<double> take_xdr(std::optional<PendingAngle>& pending, TimeNs t_receive_ns);

  CompassConfig config_;
  nmea::Framer framer_;
  std::vector<std::string_view> fields_;
  std::optional<HeadingSource> selected_;
  std::optional<PendingAngle> xdr_pitch_;
  std::optional<PendingAngle> xdr_roll_;
  bool warned_no_declination_ = false;
  bool warned_ptnthpr_status_ = false;
};

}  // namespace sf
