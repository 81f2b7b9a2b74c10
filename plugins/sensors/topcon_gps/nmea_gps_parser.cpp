#include "nmea_gps_parser.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "sf/geodesy.hpp"

namespace sf {

namespace {

using nmea_gps::Decoded;
using nmea_gps::PositionReport;

constexpr double kKnotsToMps = 1852.0 / 3600.0;
constexpr TimeNs kHalfDayNs = kNsPerDay / 2;
constexpr int kMinZdaYear = 1980;
constexpr int kMaxZdaYear = 2200;
/// A 2-D fix's vertical σ: nothing is known of its height.
constexpr double kNoHeightSigma_m = 1e4;

// Not "$" + std::string(body): GCC 12 warns on it (-Wrestrict, a false positive).
std::string text(std::string_view body) { return std::string("$").append(body); }

// The day that puts a time of day closest to a reference time.
TimeNs closest_dating(TimeNs time_of_day_ns, TimeNs reference_ns) {
  const TimeNs day_start = reference_ns - ((reference_ns % kNsPerDay) + kNsPerDay) % kNsPerDay;
  TimeNs t = day_start + time_of_day_ns;
  if (t - reference_ns > kHalfDayNs) t -= kNsPerDay;
  if (reference_ns - t > kHalfDayNs) t += kNsPerDay;
  return t;
}

}  // namespace

void NmeaGpsParser::feed(std::span<const std::uint8_t> bytes, TimeNs t_receive_ns, MeasurementSink& sink) {
  framer_.feed(
      bytes, [&](const nmea::Sentence& s) { on_sentence(s, t_receive_ns, sink); },
      [&](nmea::FrameError e, std::string_view raw) { sink.reject(nmea::to_string(e), raw); });
}

void NmeaGpsParser::on_sentence(const nmea::Sentence& s, TimeNs t_receive_ns, MeasurementSink& sink) {
  if (s.proprietary()) return;  // e.g. Topcon $PTPS…: no public description (docs/nmea-gps.md#proprietary-sentences)
  const std::string_view type = s.type();
  if (type == "GGA" || type == "GNS" || type == "GLL") {
    nmea::split_fields(s.body, fields_);
    on_position(type == "GGA"   ? nmea_gps::decode_gga(fields_)
                : type == "GNS" ? nmea_gps::decode_gns(fields_)
                                : nmea_gps::decode_gll(fields_),
                s, t_receive_ns, sink);
  } else if (type == "RMC") {
    on_rmc(s, t_receive_ns, sink);
  } else if (type == "GST") {
    on_gst(s, t_receive_ns, sink);
  } else if (type == "VTG") {
    on_vtg(s, t_receive_ns, sink);
  } else if (type == "GSA") {
    on_gsa(s);
  } else if (type == "ZDA") {
    on_zda(s, t_receive_ns, sink);
  } else if (type == "HDT" || type == "THS") {
    on_true_heading(s, t_receive_ns, sink);
  } else {
    return;  // GSV, GRS, …: nothing this plugin uses, and no part of an epoch's cycle
  }
  if (epoch_) epoch_->note(s.tag, t_receive_ns);
  close_if_complete(sink);
}

void NmeaGpsParser::close_if_complete(MeasurementSink& sink) {
  if (!epoch_ || !epoch_->has_position()) return;
  const int rank = static_cast<int>(epoch_->position().sentence);
  // Before any epoch has closed, a GNS or GGA is as good as it gets (an RMC may
  // be followed by its GGA); later, the best the stream has sent.
  const bool best = closed_epoch_ns_
                        ? rank == best_position_rank_ && (!combined_position_ || epoch_->position_is_combined())
                        : rank <= static_cast<int>(nmea_gps::PositionSentence::gga);
  if (best && (!epochs_have_statistics_ || epoch_->statistics())) close_epoch(sink);
}

FixEpoch* NmeaGpsParser::epoch_at(TimeNs tod, TimeNs t_receive_ns, MeasurementSink& sink) {
  last_epoch_ns_ = tod;
  if (epoch_ && epoch_->time_of_day_ns() == tod) return &*epoch_;
  if (epoch_) {
    // Closed by its successor: what it held is what the stream's epochs hold.
    epochs_have_statistics_ = epoch_->statistics().has_value();
    close_epoch(sink);
  }
  if (closed_epoch_ns_ == tod) return nullptr;  // its epoch is gone (a repeated burst)
  epoch_.emplace(tod, t_receive_ns);
  return &*epoch_;
}

void NmeaGpsParser::on_position(const Decoded<PositionReport>& d, const nmea::Sentence& s, TimeNs t_receive_ns,
                                MeasurementSink& sink) {
  if (d.error) return sink.reject(d.error, text(s.body));
  if (!d.value) return;  // no fix: not an error, nothing to add
  if (d.value->fix == FixType::simulation && !config_.accept_simulation) {
    if (!warned_simulation_)
      sink.note(LogLevel::warn, "the receiver reports simulated fixes: ignored (accept_simulation)");
    warned_simulation_ = true;
    return;
  }
  add_position(*d.value, s.tag, t_receive_ns, sink);
}

void NmeaGpsParser::add_position(const PositionReport& r, std::string_view tag, TimeNs t_receive_ns,
                                 MeasurementSink& sink) {
  const int rank = static_cast<int>(r.sentence);
  if (rank < best_position_rank_) {
    best_position_rank_ = rank;
    combined_position_ = false;
  }
  if (rank == best_position_rank_ && tag.starts_with("GN")) combined_position_ = true;
  if (FixEpoch* e = epoch_at(r.time_of_day_ns, t_receive_ns, sink)) e->add_position(r, tag);
}

void NmeaGpsParser::on_rmc(const nmea::Sentence& s, TimeNs t_receive_ns, MeasurementSink& sink) {
  nmea::split_fields(s.body, fields_);
  const auto d = nmea_gps::decode_rmc(fields_);
  if (d.error) return sink.reject(d.error, text(s.body));
  if (!d.value || !d.value->valid || !d.value->time_of_day_ns) return;  // V: no data, its date neither
  const nmea_gps::RmcReport& r = *d.value;
  // A fix of the previous epoch is dated before this date is learnt (it may
  // belong to the day before, at midnight).
  FixEpoch* epoch = epoch_at(*r.time_of_day_ns, t_receive_ns, sink);
  learn_date(*r.day, *r.time_of_day_ns, sink);
  // Its position only where it can matter: an epoch without a better one.
  const int rmc_rank = static_cast<int>(nmea_gps::PositionSentence::rmc);
  if (epoch && (!epoch->has_position() || static_cast<int>(epoch->position().sentence) > rmc_rank)) {
    const auto p = nmea_gps::rmc_position(fields_, r);
    if (p.error) return sink.reject(p.error, text(s.body));
    add_position(*p.value, s.tag, t_receive_ns, sink);
  }
  if (velocity_epoch_ns_ == r.time_of_day_ns) return;  // a repeated burst: one velocity per epoch
  velocity_epoch_ns_ = r.time_of_day_ns;
  emit_velocity("RMC", *r.speed_kn, r.course_deg, *r.day * kNsPerDay + *r.time_of_day_ns, t_receive_ns, sink);
}

void NmeaGpsParser::close_epoch(MeasurementSink& sink) {
  if (!epoch_) return;
  const FixEpoch epoch = std::move(*epoch_);
  epoch_.reset();
  closed_epoch_ns_ = epoch.time_of_day_ns();
  if (!epoch.has_position()) return;
  if (auto fix = fix_of(epoch, sink)) dispatch({epoch.time_of_day_ns(), epoch.last_receive_ns(), *fix}, sink);
}

std::pair<double, GeoidSource> NmeaGpsParser::separation_at(double lat_deg, double lon_deg) {
  if (config_.geoid_separation_m) return {*config_.geoid_separation_m, GeoidSource::configured};
  if (geoid_) return {geoid_->undulation_m(lat_deg, lon_deg), GeoidSource::model};
  return {0.0, GeoidSource::configured};
}

std::optional<GnssFix> NmeaGpsParser::fix_of(const FixEpoch& e, MeasurementSink& sink) {
  const PositionReport& p = e.position();
  GnssFix fix;
  fix.fix = p.fix;
  fix.lat_deg = p.lat_deg;
  fix.lon_deg = p.lon_deg;
  fix.satellites = e.satellites().value_or(0);
  fix.hdop = e.hdop().value_or(0.0);
  fix.sources = e.sources();
  report_fix_type(fix.fix, sink);
  fix.has_height = e.altitude_msl_m().has_value();
  if (fix.has_height) {
    fix.height_msl_m = *e.altitude_msl_m();
    if (e.geoid_separation_m()) {
      fix.height_m = fix.height_msl_m + *e.geoid_separation_m();
    } else {
      const auto [n, source] = separation_at(fix.lat_deg, fix.lon_deg);
      if (!geoid_ && !config_.geoid_separation_m && !warned_no_geoid_) {
        sink.note(LogLevel::warn,
                  "the receiver gives no geoid separation and no geoid model is loaded: "
                  "heights above MSL are taken as ellipsoidal");
        warned_no_geoid_ = true;
      }
      fix.height_m = fix.height_msl_m + n;
      fix.geoid = source;
    }
  } else {
    // 2-D: the last height known, with a σ that says it is not one.
    fix.height_m = last_height_m_.value_or(0.0);
    fix.height_msl_m = fix.height_m;
  }
  // A reported HDOP below 0.5 is not physical for a single receiver; floor it so a
  // glitch cannot make the filter overconfident.
  fix.cov_ned_m2 = covariance_from_dop(fix.fix, std::max(e.hdop().value_or(config_.default_hdop), 0.5));
  if (e.statistics()) {
    fix.cov_ned_m2 = *e.statistics();
    fix.cov_from_receiver = true;
  }
  if (!fix.has_height) {
    fix.cov_ned_m2.row(2).setZero();
    fix.cov_ned_m2.col(2).setZero();
    fix.cov_ned_m2(2, 2) = kNoHeightSigma_m * kNoHeightSigma_m;
  }
  // parse_double() takes any finite number, and 1e308 + 1e308 or (1e200)² is not one
  // (found with the fuzz target's checks): an infinite height or covariance would
  // poison the filters.
  if (!std::isfinite(fix.height_m) || !fix.cov_ned_m2.allFinite()) {
    sink.reject("fix with an out-of-range value", fix.sources);
    return std::nullopt;
  }
  if (fix.has_height) last_height_m_ = fix.height_m;
  return fix;
}

void NmeaGpsParser::dispatch(UndatedFix u, MeasurementSink& sink) {
  if (auto t = date_time_of_day(u.time_of_day_ns)) {
    emit_fix(u.fix, *t, u.t_receive_ns, sink);
    return;
  }
  undated_.push_back(u);
  if (undated_.size() > config_.max_undated_fixes) flush(sink);
}

Eigen::Matrix3d NmeaGpsParser::covariance_from_dop(FixType fix, double hdop) const {
  const double uere = config_.uere_m[static_cast<std::size_t>(fix)];
  const double sigma_h = hdop * uere / std::sqrt(2.0);
  const double sigma_v = (vdop_ ? *vdop_ : config_.vdop_over_hdop * hdop) * uere;
  return Eigen::Vector3d(sigma_h * sigma_h, sigma_h * sigma_h, sigma_v * sigma_v).asDiagonal();
}

void NmeaGpsParser::on_gst(const nmea::Sentence& s, TimeNs t_receive_ns, MeasurementSink& sink) {
  nmea::split_fields(s.body, fields_);
  if (fields_.size() < 9) return sink.reject("GST with too few fields", text(s.body));
  if (fields_[1].empty()) return;  // no time: no statistics
  const auto tod = nmea::parse_time_of_day(fields_[1]);
  if (!tod) return sink.reject("GST with a malformed time", text(s.body));
  FixEpoch* epoch = epoch_at(*tod, t_receive_ns, sink);
  // A GST for an epoch already gone: the stream sends them after the position,
  // so the next epochs wait for theirs.
  if (!epoch) epochs_have_statistics_ = true;
  const auto major = nmea::parse_double(fields_[3]), minor = nmea::parse_double(fields_[4]);
  const auto orientation = nmea::parse_double(fields_[5]);
  const auto sigma_lat = nmea::parse_double(fields_[6]), sigma_lon = nmea::parse_double(fields_[7]);
  const auto sigma_alt = nmea::parse_double(fields_[8]);
  if (!sigma_lat || !sigma_lon || !sigma_alt || !epoch) return;  // no statistics this epoch
  Eigen::Matrix3d cov =
      Eigen::Vector3d(*sigma_lat * *sigma_lat, *sigma_lon * *sigma_lon, *sigma_alt * *sigma_alt).asDiagonal();
  if (major && minor && orientation && *major > 0) {
    // σlat and σlon give the variances (receivers fill them more reliably than the
    // ellipse; gpsd's logs show ellipses inconsistent with them); the ellipse's
    // orientation and axis ratio give the north/east correlation they lose.
    const double a = deg_to_rad(*orientation);
    const Eigen::Vector2d along(std::cos(a), std::sin(a)), across(-std::sin(a), std::cos(a));
    const Eigen::Matrix2d ellipse =
        *major * *major * along * along.transpose() + *minor * *minor * across * across.transpose();
    const double rho = ellipse(0, 1) / std::sqrt(ellipse(0, 0) * ellipse(1, 1));
    if (std::isfinite(rho)) cov(0, 1) = cov(1, 0) = std::clamp(rho, -0.99, 0.99) * *sigma_lat * *sigma_lon;
  }
  // σ of 1e200 squares to infinity (found with the fuzz target's checks): no statistics.
  if (!cov.allFinite()) return sink.reject("GST with an out-of-range value", text(s.body));
  // A receiver claiming millimetres is never that good: floor at 1 cm.
  for (int i = 0; i < 3; ++i) cov(i, i) = std::max(cov(i, i), 1e-4);
  epoch->add_statistics(cov);
}

void NmeaGpsParser::on_gsa(const nmea::Sentence& s) {
  nmea::split_fields(s.body, fields_);
  if (fields_.size() < 18) return;
  if (auto vdop = nmea::parse_double(fields_[17]); vdop && *vdop > 0) vdop_ = *vdop;
}

void NmeaGpsParser::on_vtg(const nmea::Sentence& s, TimeNs t_receive_ns, MeasurementSink& sink) {
  nmea::split_fields(s.body, fields_);
  // NMEA 3.01+: cog,T,cog_mag,M,sog_kn,N,sog_kmh,K[,mode]; older: cog,cog_mag,sog_kn,sog_kmh
  // (told apart by field 2 being 'T', docs/nmea-gps.md#field-layouts). A receiver without a
  // fix sends the fields empty (the unit letters too) and mode N: no data.
  if (fields_.size() < 5) return sink.reject("VTG with too few fields", text(s.body));
  const bool modern = fields_.size() >= 9 && (fields_[2] == "T" || fields_[6] == "K" || fields_[4] == "N");
  if (modern && fields_.size() > 9 && fields_[9] == "N") return;  // mode N: not valid
  const auto course = nmea::parse_double(fields_[1]);
  const std::string_view speed_field = modern ? fields_[5] : fields_[3];
  if (speed_field.empty()) return;  // no speed: no data
  const auto speed_kn = nmea::parse_double(speed_field);
  if (!speed_kn || *speed_kn < 0) return sink.reject("VTG with a malformed speed", text(s.body));
  // VTG has no time: it belongs to the epoch of the sentences around it.
  std::optional<TimeNs> t;
  if (last_epoch_ns_ && day_) t = *day_ * kNsPerDay + *last_epoch_ns_;
  emit_velocity("VTG", *speed_kn, course, t, t_receive_ns, sink);
}

void NmeaGpsParser::on_true_heading(const nmea::Sentence& s, TimeNs t_receive_ns, MeasurementSink& sink) {
  // HDT: heading,T. THS (NMEA 4.1): heading,mode with mode A (autonomous) or D
  // (differential) valid; E (estimated), M (manual), S (simulator), V (not valid) not.
  const std::string_view type = s.type();
  if (heading_source_.empty()) heading_source_ = type;
  if (type != heading_source_) return;
  nmea::split_fields(s.body, fields_);
  if (fields_.size() < 3) return sink.reject(std::string(type) + " with too few fields", text(s.body));
  if (fields_[1].empty()) return;  // no heading solution (yet)
  if (type == "THS" && fields_[2] != "A" && fields_[2] != "D") return;
  const auto heading = nmea::parse_double(fields_[1]);
  if (!heading || *heading < 0 || *heading > 360)
    return sink.reject(std::string(type) + " with a malformed heading", text(s.body));
  // Untimed, like VTG: it belongs to the epoch of the sentences around it.
  if (!last_epoch_ns_ || !day_) return;
  Attitude a;
  a.heading_true_deg = std::fmod(*heading, 360.0);
  a.sigma_heading_deg = config_.sigma_heading_deg;
  Measurement m;
  m.header.t_valid_ns = *day_ * kNsPerDay + *last_epoch_ns_;
  m.header.t_receive_ns = t_receive_ns;
  m.data = a;
  sink.emit(std::move(m));
}

void NmeaGpsParser::emit_velocity(std::string_view source, double speed_kn, std::optional<double> course,
                                  std::optional<TimeNs> t_valid_ns, TimeNs t_receive_ns, MeasurementSink& sink) {
  if (config_.velocity_from == "none") return;
  if (config_.velocity_from == "auto" && velocity_source_.empty()) {
    velocity_source_ = source;
    sink.note(LogLevel::info, "velocity from " + velocity_source_);
  }
  const std::string_view wanted =
      config_.velocity_from == "auto" ? std::string_view(velocity_source_) : config_.velocity_from;
  if (source != wanted || !t_valid_ns) return;

  GnssVelocity v;
  v.speed_mps = speed_kn * kKnotsToMps;
  v.has_vertical = false;
  double var = config_.sigma_velocity_mps * config_.sigma_velocity_mps;
  if (course) {
    v.course_deg = std::fmod(std::fmod(*course, 360.0) + 360.0, 360.0);
    const double c = deg_to_rad(v.course_deg);
    v.v_ned_mps = {v.speed_mps * std::cos(c), v.speed_mps * std::sin(c), 0.0};
  } else {
    // Receivers leave the course empty when it is meaningless (nearly at rest):
    // the velocity is zero give or take the reported speed, in any direction.
    v.v_ned_mps.setZero();
    var += v.speed_mps * v.speed_mps;
  }
  // A speed of 1e200 kn squares to infinity (found with the fuzz target's checks).
  if (!std::isfinite(var)) return sink.reject(std::string(source) + " with an out-of-range speed");
  v.cov_ned_m2ps2 = Eigen::Vector3d(var, var, 0.0).asDiagonal();

  Measurement m;
  m.header.t_valid_ns = *t_valid_ns - config_.velocity_latency_ns;
  m.header.t_receive_ns = t_receive_ns;
  m.data = v;
  sink.emit(std::move(m));
}

void NmeaGpsParser::on_zda(const nmea::Sentence& s, TimeNs t_receive_ns, MeasurementSink& sink) {
  nmea::split_fields(s.body, fields_);
  if (fields_.size() < 5) return sink.reject("ZDA with too few fields", text(s.body));
  // A receiver without time sends the fields empty ($GPZDA,,,,,00,00): no data.
  if (fields_[1].empty() && fields_[2].empty() && fields_[3].empty() && fields_[4].empty()) return;
  const auto tod = nmea::parse_time_of_day(fields_[1]);
  const auto dd = nmea::parse_int(fields_[2]);
  const auto mm = nmea::parse_int(fields_[3]);
  const auto yyyy = nmea::parse_int(fields_[4]);
  std::optional<std::int64_t> day;
  // Years from the GPS epoch to 2200 only: a garbled year such as 0226 (found by
  // fuzzing) made day × kNsPerDay overflow TimeNs, which ends in 2262.
  if (dd && mm && yyyy && *yyyy >= kMinZdaYear && *yyyy <= kMaxZdaYear) day = days_from_civil(*yyyy, *mm, *dd);
  if (!tod || !day) return sink.reject("ZDA with a malformed time or date", text(s.body));
  // A fix of the previous epoch is dated before this one's date is learnt (it
  // may belong to the day before, at midnight).
  epoch_at(*tod, t_receive_ns, sink);
  learn_date(*day, *tod, sink);
}

void NmeaGpsParser::learn_date(std::int64_t day, TimeNs time_of_day_ns, MeasurementSink& sink) {
  day_ = day;
  last_time_of_day_ns_ = time_of_day_ns;
  const TimeNs reference = day * kNsPerDay + time_of_day_ns;
  // Fixes that arrived before the first date: each belongs to the day that puts it
  // nearest this dated time (a fix just before midnight belongs to the day before).
  while (!undated_.empty()) {
    UndatedFix u = undated_.front();
    undated_.pop_front();
    emit_fix(u.fix, closest_dating(u.time_of_day_ns, reference), u.t_receive_ns, sink);
  }
}

std::optional<TimeNs> NmeaGpsParser::date_time_of_day(TimeNs time_of_day_ns) {
  if (!day_) return std::nullopt;
  // Each time of day belongs to the day that puts it nearest the last dated
  // one: falling back by more than half a day, midnight has passed; jumping on
  // by more than half a day, the date was moved on by a glitch (an epoch dated
  // an hour ahead across midnight) and this one belongs to the day before.
  if (time_of_day_ns + kHalfDayNs < last_time_of_day_ns_)
    ++*day_;
  else if (time_of_day_ns > last_time_of_day_ns_ + kHalfDayNs)
    --*day_;
  last_time_of_day_ns_ = time_of_day_ns;
  return *day_ * kNsPerDay + time_of_day_ns;
}

void NmeaGpsParser::flush(MeasurementSink& sink) {
  close_epoch(sink);
  if (undated_.empty()) return;
  if (!warned_host_dating_) {
    sink.note(LogLevel::warn, "no RMC or ZDA sentence gives the date: dating fixes from the host clock");
    warned_host_dating_ = true;
  }
  while (!undated_.empty()) {
    UndatedFix u = undated_.front();
    undated_.pop_front();
    const TimeNs t = closest_dating(u.time_of_day_ns, u.t_receive_ns);
    emit_fix(u.fix, t, u.t_receive_ns, sink);
    // Later fixes follow this dating at once, rolling over at midnight.
    day_ = t / kNsPerDay;
    last_time_of_day_ns_ = u.time_of_day_ns;
  }
}

void NmeaGpsParser::emit_fix(GnssFix fix, TimeNs t_valid_ns, TimeNs t_receive_ns, MeasurementSink& sink) {
  Measurement m;
  m.header.t_valid_ns = t_valid_ns;
  m.header.t_receive_ns = t_receive_ns;
  m.data = std::move(fix);
  sink.emit(std::move(m));
}

void NmeaGpsParser::report_fix_type(FixType fix, MeasurementSink& sink) {
  if (last_fix_type_ == fix) return;
  if (last_fix_type_) {
    sink.note(LogLevel::info,
              "fix type " + std::string(to_string(*last_fix_type_)) + " → " + std::string(to_string(fix)));
  } else {
    sink.note(LogLevel::info, "first fix type: " + std::string(to_string(fix)));
  }
  last_fix_type_ = fix;
}

}  // namespace sf
