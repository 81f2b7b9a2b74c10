#include "nmea_speed_log_parser.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace sf {

namespace {

constexpr double kMpsPerKnot = 1852.0 / 3600.0;
constexpr double kMpsPerKmh = 1000.0 / 3600.0;

}  // namespace

NmeaSpeedLogParser::NmeaSpeedLogParser(SpeedLogConfig config)
    : config_(config), framer_(config.require_checksum), source_(config.source, kSourceSilentNs) {}

void NmeaSpeedLogParser::feed(std::span<const std::uint8_t> bytes, TimeNs t_receive_ns, MeasurementSink& sink) {
  framer_.feed(
      bytes, [&](const nmea::Sentence& s) { on_sentence(s, t_receive_ns, sink); },
      [&](nmea::FrameError error, std::string_view line) { sink.reject(nmea::to_string(error), line); });
}

void NmeaSpeedLogParser::on_sentence(const nmea::Sentence& s, TimeNs t_receive_ns, MeasurementSink& sink) {
  if (s.proprietary()) return;
  nmea::split_fields(s.body, fields_);
  std::optional<Reading> reading;
  if (s.type() == "VBW")
    reading = read_vbw(sink);
  else if (s.type() == "VHW")
    reading = read_vhw(sink);
  else
    return;  // another instrument's sentence on a shared bus
  if (reading && source_.take(reading->source, t_receive_ns)) emit(*reading, t_receive_ns, sink);
}

// A field that must be a number: nullopt (rejected, counted) when it is not.
std::optional<double> NmeaSpeedLogParser::number(std::size_t field, MeasurementSink& sink) {
  const auto v = nmea::parse_double(fields_[field]);
  if (!v) sink.reject("malformed speed or heading field", fields_[field]);
  return v;
}

// $--VBW,long_water_kn,trans_water_kn,A,long_ground_kn,trans_ground_kn,A[,…]
std::optional<NmeaSpeedLogParser::Reading> NmeaSpeedLogParser::read_vbw(MeasurementSink& sink) {
  if (fields_.size() >= 4 && !fields_[3].empty() && fields_[3] != "A") {
    sink.reject("water speed flagged invalid (status not A)", fields_[3]);
    return std::nullopt;
  }
  if (fields_.size() < 4 || fields_[1].empty() || fields_[3].empty()) {
    sink.reject("no water speed (empty)", "VBW");
    return std::nullopt;
  }
  Reading r{WaterSpeedSource::vbw, 0.0, std::nullopt, std::nullopt};
  const auto forward = number(1, sink);
  if (!forward) return std::nullopt;
  r.forward_mps = *forward * kMpsPerKnot;
  if (!fields_[2].empty()) {
    const auto across = number(2, sink);
    if (!across) return std::nullopt;
    r.starboard_mps = *across * kMpsPerKnot;
  }
  return r;
}

// $--VHW,heading_true,T,heading_magnetic,M,speed_kn,N,speed_kmh,K: knots when sent, else km/h.
std::optional<NmeaSpeedLogParser::Reading> NmeaSpeedLogParser::read_vhw(MeasurementSink& sink) {
  fields_.resize(std::max<std::size_t>(fields_.size(), 9));  // missing trailing fields read as empty
  // The letters tell the fields apart: a value beside another letter is not what its position says.
  for (const auto& [field, letter] : {std::pair{2, "T"}, std::pair{4, "M"}, std::pair{6, "N"}, std::pair{8, "K"}}) {
    if (!fields_[field].empty() && fields_[field] != letter) {
      sink.reject("unit letter not where the sentence puts it", fields_[field]);
      return std::nullopt;
    }
  }
  Reading r{WaterSpeedSource::vhw, 0.0, std::nullopt, std::nullopt};
  if (!fields_[5].empty()) {
    const auto knots = number(5, sink);
    if (!knots) return std::nullopt;
    r.forward_mps = *knots * kMpsPerKnot;
  } else if (!fields_[7].empty()) {
    const auto kmh = number(7, sink);
    if (!kmh) return std::nullopt;
    r.forward_mps = *kmh * kMpsPerKmh;
  } else {
    sink.reject("no water speed (empty)", "VHW");
    return std::nullopt;
  }
  if (!fields_[1].empty()) {
    const auto heading = number(1, sink);
    if (!heading) return std::nullopt;
    if (!(*heading >= 0.0 && *heading < 360.0)) {
      sink.reject("heading not in [0, 360)", fields_[1]);
      return std::nullopt;
    }
    r.heading_true_deg = *heading;
  }
  return r;
}

void NmeaSpeedLogParser::emit(const Reading& r, TimeNs t_receive_ns, MeasurementSink& sink) {
  WaterSpeed w;
  w.forward_mps = config_.calibration_factor * r.forward_mps;
  if (r.starboard_mps) w.starboard_mps = config_.calibration_factor * *r.starboard_mps;
  w.heading_true_deg = r.heading_true_deg;
  const double speed = std::hypot(w.forward_mps, w.starboard_mps.value_or(0.0));
  w.sigma_mps = std::hypot(config_.sigma_mps, config_.sigma_fraction * speed);
  Measurement m;
  m.header.t_receive_ns = t_receive_ns;
  m.header.t_valid_ns = t_receive_ns - config_.latency_ns;
  m.data = w;
  sink.emit(std::move(m));
}

}  // namespace sf
