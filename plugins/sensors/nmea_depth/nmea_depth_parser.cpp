#include "nmea_depth_parser.hpp"

#include <cmath>
#include <cstdio>
#include <string>

namespace sf {

namespace {

constexpr double kMetresPerFoot = 0.3048;
constexpr double kMetresPerFathom = 1.8288;  // 6 feet

std::string text(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.2f m", v);
  return buffer;
}

}  // namespace

NmeaDepthParser::NmeaDepthParser(DepthConfig config)
    : config_(config), framer_(config.require_checksum), source_(config.source, kSourceSilentNs) {}

void NmeaDepthParser::reset() {
  framer_.reset();
  last_dbt_.reset();
  last_dbs_.reset();
}

void NmeaDepthParser::feed(std::span<const std::uint8_t> bytes, TimeNs t_receive_ns, MeasurementSink& sink) {
  framer_.feed(
      bytes, [&](const nmea::Sentence& s) { on_sentence(s, t_receive_ns, sink); },
      [&](nmea::FrameError error, std::string_view line) { sink.reject(nmea::to_string(error), line); });
}

void NmeaDepthParser::on_sentence(const nmea::Sentence& s, TimeNs t_receive_ns, MeasurementSink& sink) {
  if (s.proprietary()) return;
  nmea::split_fields(s.body, fields_);
  const std::string_view type = s.type();
  std::optional<Reading> reading;
  if (type == "DPT")
    reading = read_dpt(sink);
  else if (type == "DBT")
    reading = read_three_units(DepthSource::dbt, sink);
  else if (type == "DBS")
    reading = read_three_units(DepthSource::dbs, sink);
  else if (type == "MTW")
    return on_water_temperature(t_receive_ns, sink);
  else
    return;  // another instrument's sentence on a shared bus
  if (!reading) return;
  learn_draft(*reading, t_receive_ns);
  if (source_.take(reading->source, t_receive_ns)) emit_sounding(*reading, t_receive_ns, sink);
}

// $--DPT,depth_m,offset_m[,max_range_m]
std::optional<NmeaDepthParser::Reading> NmeaDepthParser::read_dpt(MeasurementSink& sink) {
  const std::string_view depth = fields_.size() > 1 ? fields_[1] : std::string_view{};
  if (depth.empty()) {
    sink.reject("no bottom (empty depth)", "DPT");
    return std::nullopt;
  }
  Reading r{DepthSource::dpt, 0.0, std::nullopt, std::nullopt};
  const auto d = nmea::parse_double(depth);
  if (!d) {
    sink.reject("malformed depth field", depth);
    return std::nullopt;
  }
  r.depth_m = *d;
  if (fields_.size() > 2 && !fields_[2].empty()) {
    r.offset_m = nmea::parse_double(fields_[2]);
    if (!r.offset_m) {
      sink.reject("malformed DPT offset field", fields_[2]);
      return std::nullopt;
    }
  }
  if (fields_.size() > 3 && !fields_[3].empty()) r.max_range_m = nmea::parse_double(fields_[3]);
  return r;
}

// $--DBT,feet,f,metres,M,fathoms,F (DBS the same): metres when sent, else the others converted.
std::optional<NmeaDepthParser::Reading> NmeaDepthParser::read_three_units(DepthSource source, MeasurementSink& sink) {
  struct Unit {
    std::size_t field;
    char letter;
    double metres;
  };
  for (const Unit u : {Unit{3, 'M', 1.0}, Unit{1, 'f', kMetresPerFoot}, Unit{5, 'F', kMetresPerFathom}}) {
    if (fields_.size() <= u.field || fields_[u.field].empty()) continue;
    const std::string_view letter = fields_.size() > u.field + 1 ? fields_[u.field + 1] : std::string_view{};
    // The letter is what tells the units apart: a value beside another letter is
    // not the unit its position says.
    if (!letter.empty() && letter.front() != u.letter) {
      sink.reject("depth unit letter not where the sentence puts it", letter);
      return std::nullopt;
    }
    const auto v = nmea::parse_double(fields_[u.field]);
    if (!v) {
      sink.reject("malformed depth field", fields_[u.field]);
      return std::nullopt;
    }
    return Reading{source, *v * u.metres, std::nullopt, std::nullopt};
  }
  sink.reject("no bottom (empty depth)", to_string(source));
  return std::nullopt;
}

// $--MTW,temperature,C
void NmeaDepthParser::on_water_temperature(TimeNs t_receive_ns, MeasurementSink& sink) {
  if (fields_.size() < 2 || fields_[1].empty()) return sink.reject("no water temperature (empty)", "MTW");
  const auto t = nmea::parse_double(fields_[1]);
  if (!t || fields_.size() < 3 || fields_[2] != "C") {
    sink.reject("malformed MTW (temperature, C)", fields_.size() > 1 ? fields_[1] : "");
    return;
  }
  Measurement m;
  m.header.t_receive_ns = t_receive_ns;
  m.header.t_valid_ns = t_receive_ns - config_.latency_ns;
  m.data = Quantity{"water_temperature", "degC", {*t}, {}};
  sink.emit(std::move(m));
}

void NmeaDepthParser::learn_draft(const Reading& r, TimeNs t_receive_ns) {
  if (r.source == DepthSource::dpt) {
    // A positive offset is the transducer's depth below the waterline; a negative
    // one the keel's distance below the transducer, which says nothing of it.
    if (r.offset_m && *r.offset_m > 0.0) stream_draft_m_ = *r.offset_m;
    return;
  }
  auto& mine = r.source == DepthSource::dbt ? last_dbt_ : last_dbs_;
  const auto& other = r.source == DepthSource::dbt ? last_dbs_ : last_dbt_;
  mine = Timed{r.depth_m, t_receive_ns};
  if (other && std::abs(t_receive_ns - other->t_receive_ns) <= kSamePingNs) {
    const double draft = last_dbs_->depth_m - last_dbt_->depth_m;
    if (draft >= 0.0) stream_draft_m_ = draft;
  }
}

void NmeaDepthParser::emit_sounding(const Reading& r, TimeNs t_receive_ns, MeasurementSink& sink) {
  double below_transducer = r.depth_m;
  if (r.source == DepthSource::dbs) {
    const auto draft = draft_m();
    if (!draft) {
      sink.reject("DBS without a draft (set draft_m: the depth below the transducer is unknown)", text(r.depth_m));
      return;
    }
    below_transducer -= *draft;
  }
  if (!(below_transducer >= config_.min_depth_m)) {
    sink.reject("shallower than min_depth_m (no bottom lock, or inside the blanking distance)", text(below_transducer));
    return;
  }
  if (r.max_range_m && *r.max_range_m > 0.0 && below_transducer > *r.max_range_m) {
    sink.reject("deeper than the range the sounder states", text(below_transducer));
    return;
  }
  Measurement m;
  m.header.t_receive_ns = t_receive_ns;
  m.header.t_valid_ns = t_receive_ns - config_.latency_ns;
  m.data = DepthSounding{below_transducer, std::hypot(config_.sigma_m, config_.sigma_fraction * below_transducer),
                         draft_m()};
  sink.emit(std::move(m));
}

}  // namespace sf
