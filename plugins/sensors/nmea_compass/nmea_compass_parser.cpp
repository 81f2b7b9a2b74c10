#include "nmea_compass_parser.hpp"

#include <string>
#include <utility>

namespace sf {

namespace {

// Plausibility limits that catch garbage, not physics: some sensors report pitch
// over ±180°, and the XDR example in docs/compass.md §3.3 has PITCH 171.
constexpr double kMaxHeadingDeg = 360.0;  // 360.0 itself is a rounded 359.95…; wrapped to 0
constexpr double kMaxTiltDeg = 180.0;
constexpr double kMaxVariationDeg = 180.0;

// Not "$" + std::string(body): GCC 12 warns on it (-Wrestrict, a false positive).
std::string text(std::string_view body) { return std::string("$").append(body); }

bool is_upper(char c) { return c >= 'A' && c <= 'Z'; }
bool is_lower(char c) { return c >= 'a' && c <= 'z'; }
bool starts_number(char c) { return (c >= '0' && c <= '9') || c == '-' || c == '+' || c == '.'; }

// Empty fields mean "no data" (docs/compass.md §2): `out` stays empty and the field
// counts as good. A field that is present must be a number in [lo, hi].
bool read_number(std::string_view field, double lo, double hi, std::optional<double>& out) {
  out.reset();
  if (field.empty()) return true;
  const auto value = nmea::parse_double(field);
  if (!value || *value < lo || *value > hi) return false;
  out = *value;
  return true;
}

// A magnitude and its E/W letter (HDG deviation and variation, docs/compass.md §3.1): east
// positive. A negative magnitude is refused: its intended side cannot be told.
bool read_east_west(std::string_view value, std::string_view letter, std::optional<double>& out) {
  if (!read_number(value, 0.0, kMaxVariationDeg, out)) return false;
  if (!out) return true;
  if (letter == "E") return true;
  if (letter == "W") {
    out = -*out;
    return true;
  }
  return false;
}

// HMR3000 status letters (docs/compass.md §4.2; HMR3000 manual, HPR sentence): L low alarm,
// M low warning, N normal, O high warning, P high alarm, C tuning.
bool is_status(std::string_view s) {
  return s.size() == 1 && std::string_view("LMNOPC").find(s[0]) != std::string_view::npos;
}
bool is_alarm(std::string_view s) { return s == "L" || s == "P"; }

// The OS5000 "$C" line has no commas and starts with the heading tag followed by a
// number (docs/compass.md §5), which no NMEA tag does.
bool is_os5000_line(std::string_view body) {
  return body.size() >= 2 && body[0] == 'C' && starts_number(body[1]) && body.find(',') == std::string_view::npos;
}

}  // namespace

NmeaCompassParser::NmeaCompassParser(CompassConfig config)
    : config_(std::move(config)), framer_(config_.require_checksum), selected_(config_.heading_from) {}

void NmeaCompassParser::feed(std::span<const std::uint8_t> bytes, TimeNs t_receive_ns, MeasurementSink& sink) {
  framer_.feed(
      bytes, [&](const nmea::Sentence& s) { on_sentence(s, t_receive_ns, sink); },
      [&](nmea::FrameError e, std::string_view raw) { sink.reject(nmea::to_string(e), raw); });
}

void NmeaCompassParser::reset() {
  framer_.reset();
  xdr_pitch_.reset();
  xdr_roll_.reset();
}

void NmeaCompassParser::on_sentence(const nmea::Sentence& s, TimeNs t_receive_ns, MeasurementSink& sink) {
  if (is_os5000_line(s.body)) return on_os5000(s, t_receive_ns, sink);
  if (s.tag == "PTNTHPR") return on_ptnthpr(s, t_receive_ns, sink);
  // Other proprietary sentences ($PTNTCCD, $PTNTRCD, $OHPR…) and short tags carry
  // nothing used here.
  if (s.proprietary() || s.tag.size() != 5) return;
  // Any talker (HC, HE, TI, SD, GP…): match on the type (docs/nmea-gps.md#talker-ids).
  const std::string_view type = s.type();
  if (type == "HDG") return on_hdg(s, t_receive_ns, sink);
  if (type == "HDT") return on_hdt_or_hdm(s, HeadingSource::hdt, t_receive_ns, sink);
  if (type == "HDM") return on_hdt_or_hdm(s, HeadingSource::hdm, t_receive_ns, sink);
  if (type == "XDR") return on_xdr(s, t_receive_ns, sink);
}

void NmeaCompassParser::on_hdg(const nmea::Sentence& s, TimeNs t_receive_ns, MeasurementSink& sink) {
  // 1 sensor heading · 2–3 deviation,E/W · 4–5 variation,E/W (docs/compass.md §3.1).
  nmea::split_fields(s.body, fields_);
  if (fields_.size() < 6) return sink.reject("HDG with too few fields", text(s.body));
  std::optional<double> sensor_deg, deviation_deg, variation_deg;
  if (!read_number(fields_[1], 0.0, kMaxHeadingDeg, sensor_deg) ||
      !read_east_west(fields_[2], fields_[3], deviation_deg) || !read_east_west(fields_[4], fields_[5], variation_deg))
    return sink.reject("HDG with a malformed field", text(s.body));
  if (!sensor_deg) return;  // no heading this epoch: nothing to emit, not an error
  on_heading({HeadingSource::hdg, *sensor_deg, deviation_deg, variation_deg, {}, {}}, t_receive_ns, sink);
}

void NmeaCompassParser::on_hdt_or_hdm(const nmea::Sentence& s, HeadingSource source, TimeNs t_receive_ns,
                                      MeasurementSink& sink) {
  // `$--HDT,x.x,T` / `$--HDM,x.x,M` (docs/compass.md §3.2).
  const bool is_hdt = source == HeadingSource::hdt;
  const std::string type(s.type());
  nmea::split_fields(s.body, fields_);
  if (fields_.size() < 3) return sink.reject(type + " with too few fields", text(s.body));
  std::optional<double> heading_deg;
  const std::string_view unit = fields_[2];
  if (!read_number(fields_[1], 0.0, kMaxHeadingDeg, heading_deg) || !(unit.empty() || unit == (is_hdt ? "T" : "M")))
    return sink.reject(type + " with a malformed field", text(s.body));
  // The HMR3000 sends HDT with a null heading while no variation is programmed
  // (docs/compass.md §4.1): no data, not an error.
  if (!heading_deg) return;
  on_heading({source, *heading_deg, {}, {}, {}, {}}, t_receive_ns, sink);
}

void NmeaCompassParser::on_xdr(const nmea::Sentence& s, TimeNs t_receive_ns, MeasurementSink& sink) {
  // Repeated (type, value, unit, name) quadruplets (docs/compass.md §3.3); only angles named
  // PITCH and ROLL are used, the HMR3000's MAGX… and any other transducer are skipped.
  nmea::split_fields(s.body, fields_);
  if (fields_.size() < 5 || (fields_.size() - 1) % 4 != 0)
    return sink.reject("XDR with an incomplete quadruplet", text(s.body));
  std::optional<double> pitch_deg, roll_deg;
  for (std::size_t q = 1; q + 3 < fields_.size(); q += 4) {
    const std::string_view type = fields_[q], value = fields_[q + 1], unit = fields_[q + 2], name = fields_[q + 3];
    if (name != "PITCH" && name != "ROLL") continue;
    // Type A = angle, unit D = degrees; the HMR3000 in mil mode would not be NMEA
    // (its manual allows only degrees for XDR pitch and roll).
    if (type != "A" || (!value.empty() && unit != "D"))
      return sink.reject("XDR pitch or roll that is not an angle in degrees", text(s.body));
    // A null value: the HMR3000 could not measure it (saturated): no data.
    if (!read_number(value, -kMaxTiltDeg, kMaxTiltDeg, name == "PITCH" ? pitch_deg : roll_deg))
      return sink.reject("XDR with a malformed pitch or roll", text(s.body));
  }
  if (pitch_deg) xdr_pitch_ = PendingAngle{*pitch_deg, t_receive_ns};
  if (roll_deg) xdr_roll_ = PendingAngle{*roll_deg, t_receive_ns};
}

void NmeaCompassParser::on_ptnthpr(const nmea::Sentence& s, TimeNs t_receive_ns, MeasurementSink& sink) {
  // heading, magnetic status, pitch, pitch status, roll, roll status (docs/compass.md §4.2).
  nmea::split_fields(s.body, fields_);
  if (fields_.size() < 7) return sink.reject("PTNTHPR with too few fields", text(s.body));
  const std::string_view status[3] = {fields_[2], fields_[4], fields_[6]};
  for (const auto st : status) {
    if (!is_status(st)) return sink.reject("PTNTHPR with a malformed field", text(s.body));
  }
  // Any alarm nulls the heading as well as the affected field (HMR3000 manual, HPR
  // sentence: "If any of the three status fields indicates alarm, then the heading
  // field will be null"; examples in its §3.12): no heading to use in this sentence.
  if (is_alarm(status[0]) || is_alarm(status[1]) || is_alarm(status[2]))
    return sink.reject("PTNTHPR alarm", text(s.body));
  std::optional<double> heading_deg, pitch_deg, roll_deg;
  if (!read_number(fields_[1], 0.0, kMaxHeadingDeg, heading_deg) ||
      !read_number(fields_[3], -kMaxTiltDeg, kMaxTiltDeg, pitch_deg) ||
      !read_number(fields_[5], -kMaxTiltDeg, kMaxTiltDeg, roll_deg))
    return sink.reject("PTNTHPR with a malformed field", text(s.body));
  if (!heading_deg) return;
  // The HPR heading is "corrected for deviation and variation when these factors are
  // programmed in the EEPROM" (HMR3000 manual): it is taken as magnetic, so a compass
  // with its variation programmed needs declination_deg: 0.
  // Warnings (M, O) and tuning (C): the device still sends its heading, and keeping
  // it is right: the field is near a limit, not past it. They are not counted as
  // parse errors, because parse_error() means "input the plugin could not use" and
  // a health monitor reading those counts would see a disturbed but working compass
  // as a broken link. One log line tells the operator the compass is disturbed.
  const bool disturbed = status[0] != "N" || status[1] != "N" || status[2] != "N";
  if (disturbed && !warned_ptnthpr_status_) {
    sink.note(LogLevel::warn,
              "PTNTHPR status warning (magnetic field or tilt near its limit, or "
              "tuning): its headings are still used. " +
                  text(s.body));
    warned_ptnthpr_status_ = true;
  }
  on_heading({HeadingSource::ptnthpr, *heading_deg, {}, {}, pitch_deg, roll_deg}, t_receive_ns, sink);
}

void NmeaCompassParser::on_os5000(const nmea::Sentence& s, TimeNs t_receive_ns, MeasurementSink& sink) {
  // `C<hdg>P<pitch>R<roll>T<temp>[D…][M…Mx…My…Mz…][A…Ax…Ay…Az…]` (docs/compass.md §5): read by tag,
  // since the fields present depend on the compass's configuration. A tag is an
  // upper-case letter and optional lower-case axis letters; its value runs to the
  // next letter.
  const std::string_view body = s.body;
  std::optional<double> heading_deg, pitch_deg, roll_deg;
  std::size_t i = 0;
  while (i < body.size()) {
    if (!is_upper(body[i])) return sink.reject("OS5000 line with a malformed field", text(body));
    std::size_t tag_end = i + 1;
    while (tag_end < body.size() && is_lower(body[tag_end])) ++tag_end;
    std::size_t value_end = tag_end;
    while (value_end < body.size() && !is_upper(body[value_end]) && !is_lower(body[value_end])) ++value_end;
    const std::string_view tag = body.substr(i, tag_end - i);
    const auto value = nmea::parse_double(body.substr(tag_end, value_end - tag_end));
    i = value_end;
    std::optional<double>* target = tag == "C"   ? &heading_deg
                                    : tag == "P" ? &pitch_deg
                                    : tag == "R" ? &roll_deg
                                                 : nullptr;
    const double limit = tag == "C" ? kMaxHeadingDeg : kMaxTiltDeg;
    const double lower = tag == "C" ? 0.0 : -kMaxTiltDeg;
    // Every OS5000 value is a number (T °C, D depth, M mG, A g); one that is not means
    // a corrupt line.
    if (!value || (target && (target->has_value() || *value < lower || *value > limit)))
      return sink.reject("OS5000 line with a malformed field", text(body));
    if (target) *target = *value;
  }
  if (!heading_deg) return;  // unreachable: is_os5000_line() saw the C tag first
  // Heading "corrected for Declination if one is entered" (OS5000 manual p. 11): with
  // none entered in the compass, it is magnetic, as assumed here.
  on_heading({HeadingSource::os5000, *heading_deg, {}, {}, pitch_deg, roll_deg}, t_receive_ns, sink);
}

void NmeaCompassParser::on_heading(const HeadingReading& reading, TimeNs t_receive_ns, MeasurementSink& sink) {
  if (!selected_) {
    selected_ = reading.source;
    sink.note(LogLevel::info, "heading from " + std::string(to_string(reading.source)) +
                                  " sentences (the first heading sentence seen); other heading "
                                  "sentences are ignored");
  }
  if (reading.source != *selected_) return;

  Attitude attitude;
  attitude.heading_true_deg = heading_true_deg(reading, sink);
  attitude.sigma_heading_deg = config_.sigma_heading_deg;
  attitude.sigma_roll_pitch_deg = config_.sigma_roll_pitch_deg;
  // A sentence's own pitch and roll win over XDR; XDR values are used once at most.
  const auto xdr_pitch_deg = take_xdr(xdr_pitch_, t_receive_ns);
  const auto xdr_roll_deg = take_xdr(xdr_roll_, t_receive_ns);
  attitude.pitch_deg = reading.pitch_deg ? reading.pitch_deg : xdr_pitch_deg;
  attitude.roll_deg = reading.roll_deg ? reading.roll_deg : xdr_roll_deg;

  Measurement m;
  m.header.t_valid_ns = t_receive_ns - config_.latency_ns;
  m.header.t_receive_ns = t_receive_ns;
  m.data = attitude;
  sink.emit(std::move(m));
}

double NmeaCompassParser::heading_true_deg(const HeadingReading& reading, MeasurementSink& sink) {
  if (reading.source == HeadingSource::hdt) return wrap_360_deg(reading.heading_deg);
  // magnetic = compass + deviation; true = magnetic + variation, east positive
  // (docs/compass.md §8). HDG's own deviation field wins over the configured table.
  const double deviation_deg =
      reading.deviation_deg ? *reading.deviation_deg : config_.deviation_table.correction_deg(reading.heading_deg);
  double declination_deg = 0.0;
  if (config_.declination_deg) {
    declination_deg = *config_.declination_deg;
  } else if (reading.variation_deg) {
    declination_deg = *reading.variation_deg;
  } else if (!warned_no_declination_) {
    sink.note(LogLevel::warn,
              "no declination_deg configured and the compass sends no variation: magnetic headings "
              "are used as true (declination 0)");
    warned_no_declination_ = true;
  }
  return wrap_360_deg(reading.heading_deg + deviation_deg + declination_deg);
}

std::optional<double> NmeaCompassParser::take_xdr(std::optional<PendingAngle>& pending, TimeNs t_receive_ns) {
  std::optional<double> value;
  if (pending) {
    const TimeNs age_ns = t_receive_ns - pending->t_receive_ns;
    if (age_ns >= 0 && age_ns <= kXdrMaxAgeNs) value = pending->value_deg;
  }
  pending.reset();
  return value;
}

}  // namespace sf
