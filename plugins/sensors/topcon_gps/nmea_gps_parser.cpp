#include "nmea_gps_parser.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "sf/geodesy.hpp"

namespace sf {

namespace {

constexpr double kKnotsToMps = 1852.0 / 3600.0;
constexpr TimeNs kHalfDayNs = kNsPerDay / 2;
constexpr int kMinZdaYear = 1980;
constexpr int kMaxZdaYear = 2200;

std::string text(std::string_view body) { return "$" + std::string(body); }

// The day that puts a time of day closest to a reference time.
TimeNs closest_dating(TimeNs time_of_day_ns, TimeNs reference_ns) {
  const TimeNs day_start = reference_ns - ((reference_ns % kNsPerDay) + kNsPerDay) % kNsPerDay;
  TimeNs t = day_start + time_of_day_ns;
  if (t - reference_ns > kHalfDayNs) t -= kNsPerDay;
  if (reference_ns - t > kHalfDayNs) t += kNsPerDay;
  return t;
}

}  // namespace

void NmeaGpsParser::feed(std::span<const std::uint8_t> bytes, TimeNs t_receive_ns,
                         SensorContext& context) {
  framer_.feed(
      bytes, [&](const nmea::Sentence& s) { on_sentence(s, t_receive_ns, context); },
      [&](nmea::FrameError e, std::string_view raw) {
        context.parse_error(nmea::to_string(e), raw);
      });
}

void NmeaGpsParser::on_sentence(const nmea::Sentence& s, TimeNs t_receive_ns,
                                SensorContext& context) {
  const std::string_view type = s.type();
  if (s.proprietary()) return;  // e.g. Topcon $PTPS…: no public description (protocols.md §A.4)
  if (type == "GGA") return on_gga(s, t_receive_ns, context);
  if (type == "GST") return on_gst(s, context);
  if (type == "RMC") return on_rmc(s, t_receive_ns, context);
  if (type == "VTG") return on_vtg(s, t_receive_ns, context);
  if (type == "GSA") return on_gsa(s);
  if (type == "ZDA") return on_zda(s, t_receive_ns, context);
  if (type == "HDT" || type == "THS") return on_true_heading(s, t_receive_ns, context);
  // Other sentences (GSV, GLL, GRS…) carry nothing this plugin uses.
}

Eigen::Matrix3d NmeaGpsParser::covariance_from_dop(FixType fix, double hdop) const {
  const double uere = config_.uere_m[static_cast<std::size_t>(fix)];
  const double sigma_h = hdop * uere / std::sqrt(2.0);
  const double sigma_v = (vdop_ ? *vdop_ : config_.vdop_over_hdop * hdop) * uere;
  return Eigen::Vector3d(sigma_h * sigma_h, sigma_h * sigma_h, sigma_v * sigma_v).asDiagonal();
}

void NmeaGpsParser::on_gga(const nmea::Sentence& s, TimeNs t_receive_ns, SensorContext& context) {
  nmea::split_fields(s.body, fields_);
  if (fields_.size() < 15) return context.parse_error("GGA with too few fields", text(s.body));
  const auto quality = nmea::parse_int(fields_[6]);
  if (!quality || *quality < 0 || *quality > 8)
    return context.parse_error("GGA with a bad fix quality", text(s.body));
  const auto fix_type = static_cast<FixType>(*quality);
  report_fix_type(fix_type, context);
  if (fix_type == FixType::none) return;  // no position: not an error, nothing to emit

  const auto tod = nmea::parse_time_of_day(fields_[1]);
  const auto lat = nmea::parse_latitude(fields_[2], fields_[3]);
  const auto lon = nmea::parse_longitude(fields_[4], fields_[5]);
  const auto alt = nmea::parse_double(fields_[9]);
  if (!tod || !lat || !lon || !alt)
    return context.parse_error("GGA with a missing or malformed time, position or altitude",
                               text(s.body));
  GnssFix fix;
  fix.fix = fix_type;
  fix.lat_deg = *lat;
  fix.lon_deg = *lon;
  fix.height_msl_m = *alt;
  const auto separation = nmea::parse_double(fields_[11]);
  fix.height_m = *alt + (separation ? *separation : config_.geoid_separation_m);
  fix.satellites = nmea::parse_int(fields_[7]).value_or(0);
  const auto hdop = nmea::parse_double(fields_[8]);
  fix.hdop = hdop.value_or(0.0);
  // A reported HDOP below 0.5 is not physical for a single receiver; floor it so a
  // glitch cannot make the filter overconfident.
  fix.cov_ned_m2 = covariance_from_dop(fix_type, std::max(hdop.value_or(config_.default_hdop), 0.5));
  // parse_double() takes any finite number, and 1e308 + 1e308 or (1e200)² is not one
  // (found with the fuzz target's checks): an infinite height or covariance would
  // poison the filters.
  if (!std::isfinite(fix.height_m) || !fix.cov_ned_m2.allFinite())
    return context.parse_error("GGA with an out-of-range value", text(s.body));

  new_epoch(*tod, context);
  UndatedFix complete{*tod, t_receive_ns, fix};
  if (last_gst_ && last_gst_->time_of_day_ns == *tod) {  // GST came first this epoch
    complete.fix.cov_ned_m2 = last_gst_->cov_ned_m2;
    complete.fix.cov_from_receiver = true;
  } else if (gst_seen_) {
    awaiting_gst_ = complete;
    return;
  }
  dispatch(complete, context);
}

void NmeaGpsParser::dispatch(UndatedFix u, SensorContext& context) {
  if (auto t = date_time_of_day(u.time_of_day_ns)) {
    emit_fix(u.fix, *t, u.t_receive_ns, context);
    return;
  }
  undated_.push_back(u);
  if (undated_.size() > config_.max_undated_fixes) flush(context);
}

void NmeaGpsParser::new_epoch(TimeNs time_of_day_ns, SensorContext& context) {
  last_epoch_ns_ = time_of_day_ns;
  if (awaiting_gst_ && awaiting_gst_->time_of_day_ns != time_of_day_ns) {
    UndatedFix u = *awaiting_gst_;
    awaiting_gst_.reset();
    dispatch(u, context);
  }
}

void NmeaGpsParser::on_gst(const nmea::Sentence& s, SensorContext& context) {
  nmea::split_fields(s.body, fields_);
  if (fields_.size() < 9) return context.parse_error("GST with too few fields", text(s.body));
  const auto tod = nmea::parse_time_of_day(fields_[1]);
  if (!tod) return context.parse_error("GST with a malformed time", text(s.body));
  new_epoch(*tod, context);
  const auto major = nmea::parse_double(fields_[3]), minor = nmea::parse_double(fields_[4]);
  const auto orientation = nmea::parse_double(fields_[5]);
  const auto sigma_lat = nmea::parse_double(fields_[6]), sigma_lon = nmea::parse_double(fields_[7]);
  const auto sigma_alt = nmea::parse_double(fields_[8]);
  if (!sigma_lat || !sigma_lon || !sigma_alt) return;  // no statistics this epoch
  Eigen::Matrix3d cov = Eigen::Vector3d(*sigma_lat * *sigma_lat, *sigma_lon * *sigma_lon,
                                        *sigma_alt * *sigma_alt)
                            .asDiagonal();
  if (major && minor && orientation && *major > 0) {
    // σlat and σlon give the variances (receivers fill them more reliably than the
    // ellipse; gpsd's logs show ellipses inconsistent with them); the ellipse's
    // orientation and axis ratio give the north/east correlation they lose.
    const double a = deg_to_rad(*orientation);
    const Eigen::Vector2d along(std::cos(a), std::sin(a)), across(-std::sin(a), std::cos(a));
    const Eigen::Matrix2d ellipse = *major * *major * along * along.transpose() +
                                    *minor * *minor * across * across.transpose();
    const double rho = ellipse(0, 1) / std::sqrt(ellipse(0, 0) * ellipse(1, 1));
    if (std::isfinite(rho)) cov(0, 1) = cov(1, 0) = std::clamp(rho, -0.99, 0.99) * *sigma_lat * *sigma_lon;
  }
  // σ of 1e200 squares to infinity (found with the fuzz target's checks): no statistics.
  if (!cov.allFinite()) return context.parse_error("GST with an out-of-range value", text(s.body));
  // A receiver claiming millimetres is never that good: floor at 1 cm.
  for (int i = 0; i < 3; ++i) cov(i, i) = std::max(cov(i, i), 1e-4);
  if (!gst_seen_) context.log().info("receiver sends GST: fix covariance from its error statistics");
  gst_seen_ = true;
  last_gst_ = ErrorStatistics{*tod, cov};
  if (awaiting_gst_ && awaiting_gst_->time_of_day_ns == *tod) {
    UndatedFix u = *awaiting_gst_;
    awaiting_gst_.reset();
    u.fix.cov_ned_m2 = cov;
    u.fix.cov_from_receiver = true;
    dispatch(u, context);
  }
}

void NmeaGpsParser::on_gsa(const nmea::Sentence& s) {
  nmea::split_fields(s.body, fields_);
  if (fields_.size() < 18) return;
  if (auto vdop = nmea::parse_double(fields_[17]); vdop && *vdop > 0) vdop_ = *vdop;
}

void NmeaGpsParser::on_rmc(const nmea::Sentence& s, TimeNs t_receive_ns, SensorContext& context) {
  nmea::split_fields(s.body, fields_);
  if (fields_.size() < 10) return context.parse_error("RMC with too few fields", text(s.body));
  const auto tod = nmea::parse_time_of_day(fields_[1]);
  const auto day = nmea::parse_date_ddmmyy(fields_[9]);
  // A fix of the previous epoch still waiting for its GST is dated before this
  // sentence's date is learnt (it may be the day before, at midnight).
  if (tod) new_epoch(*tod, context);
  if (tod && day) learn_date(*day, *tod, context);
  if (fields_[2] != "A") return;  // V: the receiver says the data is not valid
  // FAA mode N (NMEA 2.3+) also means "not valid".
  if (fields_.size() > 12 && fields_[12] == "N") return;
  const auto speed_kn = nmea::parse_double(fields_[7]);
  if (!tod || !day || !speed_kn || *speed_kn < 0)
    return context.parse_error("RMC with a missing or malformed time, date or speed", text(s.body));
  emit_velocity("RMC", *speed_kn, nmea::parse_double(fields_[8]), *day * kNsPerDay + *tod,
                t_receive_ns, context);
}

void NmeaGpsParser::on_vtg(const nmea::Sentence& s, TimeNs t_receive_ns, SensorContext& context) {
  nmea::split_fields(s.body, fields_);
  // NMEA 3.01+: cog,T,cog_mag,M,sog_kn,N,sog_kmh,K[,mode]; older: cog,cog_mag,sog_kn,sog_kmh
  // (told apart by field 2 being 'T', protocols.md §A.3).
  std::optional<double> course, speed_kn;
  if (fields_.size() >= 9 && fields_[2] == "T") {
    if (fields_.size() > 9 && fields_[9] == "N") return;  // mode N: not valid
    course = nmea::parse_double(fields_[1]);
    speed_kn = nmea::parse_double(fields_[5]);
  } else if (fields_.size() >= 5) {
    course = nmea::parse_double(fields_[1]);
    speed_kn = nmea::parse_double(fields_[3]);
  } else {
    return context.parse_error("VTG with too few fields", text(s.body));
  }
  if (!speed_kn || *speed_kn < 0) return context.parse_error("VTG without speed", text(s.body));
  // VTG has no time: it belongs to the epoch of the sentences around it.
  std::optional<TimeNs> t;
  if (last_epoch_ns_ && day_) t = *day_ * kNsPerDay + *last_epoch_ns_;
  emit_velocity("VTG", *speed_kn, course, t, t_receive_ns, context);
}

void NmeaGpsParser::on_true_heading(const nmea::Sentence& s, TimeNs t_receive_ns, SensorContext& context) {
  // HDT: heading,T. THS (NMEA 4.1): heading,mode with mode A (autonomous) or D
  // (differential) valid; E (estimated), M (manual), S (simulator), V (not valid) not.
  const std::string_view type = s.type();
  if (heading_source_.empty()) heading_source_ = type;
  if (type != heading_source_) return;
  nmea::split_fields(s.body, fields_);
  if (fields_.size() < 3) return context.parse_error(std::string(type) + " with too few fields", text(s.body));
  if (fields_[1].empty()) return;  // no heading solution (yet)
  if (type == "THS" && fields_[2] != "A" && fields_[2] != "D") return;
  const auto heading = nmea::parse_double(fields_[1]);
  if (!heading || *heading < 0 || *heading > 360)
    return context.parse_error(std::string(type) + " with a malformed heading", text(s.body));
  // Untimed, like VTG: it belongs to the epoch of the sentences around it.
  if (!last_epoch_ns_ || !day_) return;
  Attitude a;
  a.heading_true_deg = std::fmod(*heading, 360.0);
  a.sigma_heading_deg = config_.sigma_heading_deg;
  Measurement m;
  m.header.t_valid_ns = *day_ * kNsPerDay + *last_epoch_ns_;
  m.header.t_receive_ns = t_receive_ns;
  m.data = a;
  context.emit(std::move(m));
}

void NmeaGpsParser::emit_velocity(std::string_view source, double speed_kn,
                                  std::optional<double> course, std::optional<TimeNs> t_valid_ns,
                                  TimeNs t_receive_ns, SensorContext& context) {
  if (config_.velocity_from == "none") return;
  if (config_.velocity_from == "auto" && velocity_source_.empty()) {
    velocity_source_ = source;
    context.log().info("velocity from " + velocity_source_);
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
  if (!std::isfinite(var))
    return context.parse_error(std::string(source) + " with an out-of-range speed");
  v.cov_ned_m2ps2 = Eigen::Vector3d(var, var, 0.0).asDiagonal();

  Measurement m;
  m.header.t_valid_ns = *t_valid_ns;
  m.header.t_receive_ns = t_receive_ns;
  m.data = v;
  context.emit(std::move(m));
}

void NmeaGpsParser::on_zda(const nmea::Sentence& s, TimeNs, SensorContext& context) {
  nmea::split_fields(s.body, fields_);
  if (fields_.size() < 5) return context.parse_error("ZDA with too few fields", text(s.body));
  const auto tod = nmea::parse_time_of_day(fields_[1]);
  const auto dd = nmea::parse_int(fields_[2]);
  const auto mm = nmea::parse_int(fields_[3]);
  const auto yyyy = nmea::parse_int(fields_[4]);
  std::optional<std::int64_t> day;
  // Years from the GPS epoch to 2200 only: a garbled year such as 0226 (found by
  // fuzzing) made day × kNsPerDay overflow TimeNs, which ends in 2262.
  if (dd && mm && yyyy && *yyyy >= kMinZdaYear && *yyyy <= kMaxZdaYear)
    day = days_from_civil(*yyyy, *mm, *dd);
  if (!tod || !day) return context.parse_error("ZDA with a malformed time or date", text(s.body));
  new_epoch(*tod, context);
  learn_date(*day, *tod, context);
}

void NmeaGpsParser::learn_date(std::int64_t day, TimeNs time_of_day_ns, SensorContext& context) {
  day_ = day;
  last_time_of_day_ns_ = time_of_day_ns;
  const TimeNs reference = day * kNsPerDay + time_of_day_ns;
  // Fixes that arrived before the first date: each belongs to the day that puts it
  // nearest this dated time (a fix just before midnight belongs to the day before).
  while (!undated_.empty()) {
    UndatedFix u = undated_.front();
    undated_.pop_front();
    emit_fix(u.fix, closest_dating(u.time_of_day_ns, reference), u.t_receive_ns, context);
  }
}

std::optional<TimeNs> NmeaGpsParser::date_time_of_day(TimeNs time_of_day_ns) {
  if (!day_) return std::nullopt;
  // Time of day falling back by more than half a day: midnight has passed.
  if (time_of_day_ns + kHalfDayNs < last_time_of_day_ns_) ++*day_;
  last_time_of_day_ns_ = time_of_day_ns;
  return *day_ * kNsPerDay + time_of_day_ns;
}

void NmeaGpsParser::flush(SensorContext& context) {
  if (awaiting_gst_) {
    UndatedFix u = *awaiting_gst_;
    awaiting_gst_.reset();
    dispatch(u, context);  // may land in undated_, handled below
    if (undated_.empty()) return;
  }
  if (undated_.empty()) return;
  if (!warned_host_dating_) {
    context.log().warn("no RMC or ZDA sentence gives the date: dating fixes from the host clock");
    warned_host_dating_ = true;
  }
  while (!undated_.empty()) {
    UndatedFix u = undated_.front();
    undated_.pop_front();
    const TimeNs t = closest_dating(u.time_of_day_ns, u.t_receive_ns);
    emit_fix(u.fix, t, u.t_receive_ns, context);
    // Later fixes follow this dating at once, rolling over at midnight.
    day_ = t / kNsPerDay;
    last_time_of_day_ns_ = u.time_of_day_ns;
  }
}

void NmeaGpsParser::emit_fix(GnssFix fix, TimeNs t_valid_ns, TimeNs t_receive_ns,
                             SensorContext& context) {
  Measurement m;
  m.header.t_valid_ns = t_valid_ns;
  m.header.t_receive_ns = t_receive_ns;
  m.data = fix;
  context.emit(std::move(m));
}

void NmeaGpsParser::report_fix_type(FixType fix, SensorContext& context) {
  if (last_fix_type_ == fix) return;
  if (last_fix_type_) {
    context.log().info("fix type " + std::string(to_string(*last_fix_type_)) + " → " +
                       std::string(to_string(fix)));
  } else {
    context.log().info("first fix type: " + std::string(to_string(fix)));
  }
  last_fix_type_ = fix;
}

}  // namespace sf
