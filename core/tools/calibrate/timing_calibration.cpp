#include "calibrate/timing_calibration.hpp"

#include <array>
#include <cmath>
#include <memory>

#include <fmt/format.h>

#include "sf/geodesy.hpp"

namespace sf::calibrate {

// A named namespace, not an anonymous one: TimingCalibrator::Impl holds a
// SignalBuilder, and a member of an exported class may not have internal linkage.
namespace timing_detail {

// The low-pass on the specific force that finds "down" in the IMU's axes
// through the waves' roll and pitch.
constexpr double kGravityFilterS = 1.0;

// The signals the three estimates need, built as the dataset streams past.
struct Signals {
  Series gyro_yaw;                   ///< the yaw rate about the vertical, integrated (rad), at IMU stamps
  Series fix_n, fix_e;               ///< the antenna's positions (m), at fix times
  Series int_vn, int_ve;             ///< the GPS velocity integrated (m), at velocity stamps, with the velocity as rate
  Series course;                     ///< course over ground (rad, unwrapped), at velocity stamps
  std::vector<double> course_speed;  ///< the ground speed of each course sample (m/s)
  /// The antenna's velocity across the bow from the boat's rotation, (ω × l)_y
  /// (m/s), at IMU stamps.
  Series lever_across;
  /// The crab a steady current c gives the course: χ − ψ ≈ (−c_n sin χ + c_e cos χ) / v,
  /// per course sample (−sin χ / v, cos χ / v); c is fitted with the shift.
  std::vector<std::array<double, 2>> crab;
  Series heading;  ///< the compass's true heading (rad, unwrapped)
};

class SignalBuilder {
 public:
  SignalBuilder(double min_speed_mps, const Eigen::Vector3d& lever_arm_b_m)
      : min_speed_mps_(min_speed_mps), lever_arm_b_m_(lever_arm_b_m) {}

  void add(const Measurement& m) {
    const double t = ns_to_seconds(m.header.t_valid_ns);
    if (const auto* imu = m.get_if<ImuSample>()) add_imu(t, *imu);
    if (const auto* fix = m.get_if<GnssFix>()) add_fix(t, *fix);
    if (const auto* v = m.get_if<GnssVelocity>()) add_velocity(t, *v);
    if (const auto* a = m.get_if<Attitude>()) append_angle(s.heading, t, deg_to_rad(a->heading_true_deg));
  }

  Signals s;

 private:
  void add_imu(double t, const ImuSample& imu) {
    if (!imu.has_angular_rate) return;
    if (s.gyro_yaw.size() == 0) {
      gravity_ = imu.has_specific_force ? Eigen::Vector3d(-imu.f_b_mps2) : Eigen::Vector3d::UnitZ();
      s.gyro_yaw.add(t, 0.0);
      return;
    }
    const double dt = t - s.gyro_yaw.t.back();
    if (dt <= 0) return;
    s.lever_across.add(t, imu.omega_b_rps.cross(lever_arm_b_m_).y());
    if (imu.has_specific_force) gravity_ += std::min(1.0, dt / kGravityFilterS) * (-imu.f_b_mps2 - gravity_);
    // The sample covers the interval that ends at its time.
    const double yaw_rate = imu.omega_b_rps.dot(gravity_.normalized());
    s.gyro_yaw.add(t, s.gyro_yaw.value.back() + yaw_rate * dt);
  }

  void add_fix(double t, const GnssFix& fix) {
    if (!plane_) plane_ = std::make_unique<LocalTangentPlane>(fix.lat_deg, fix.lon_deg, fix.height_m);
    const Eigen::Vector3d ned = plane_->ned_from_lla_deg(fix.lat_deg, fix.lon_deg, fix.height_m);
    s.fix_n.add(t, ned.x());
    s.fix_e.add(t, ned.y());
  }

  void add_velocity(double t, const GnssVelocity& v) {
    const double vn = v.v_ned_mps.x(), ve = v.v_ned_mps.y();
    if (s.int_vn.size() == 0) {
      s.int_vn.add(t, 0.0, vn);
      s.int_ve.add(t, 0.0, ve);
    } else if (t > s.int_vn.t.back()) {
      const double dt = t - s.int_vn.t.back();
      s.int_vn.add(t, s.int_vn.value.back() + 0.5 * (last_vn_ + vn) * dt, vn);
      s.int_ve.add(t, s.int_ve.value.back() + 0.5 * (last_ve_ + ve) * dt, ve);
    }
    last_vn_ = vn;
    last_ve_ = ve;
    const double speed = std::hypot(vn, ve);
    if (speed < min_speed_mps_) return;
    const double chi = std::atan2(ve, vn);
    if (!append_angle(s.course, t, chi)) return;
    s.course_speed.push_back(speed);
    s.crab.push_back({-std::sin(chi) / speed, std::cos(chi) / speed});
  }

  // An angle continued from the series' last value (no jump at north).
  static bool append_angle(Series& series, double t, double angle) {
    if (series.size() > 0 && t <= series.t.back()) return false;
    const double v =
        series.size() == 0 ? angle : series.value.back() + std::remainder(angle - series.value.back(), 2 * kPi);
    series.add(t, v);
    return true;
  }

  double min_speed_mps_;
  Eigen::Vector3d lever_arm_b_m_;
  Eigen::Vector3d gravity_ = Eigen::Vector3d::UnitZ();
  std::unique_ptr<LocalTangentPlane> plane_;
  double last_vn_ = 0, last_ve_ = 0;
};

// The course of the reference point: the antenna's, less the swing of the mast
// across the bow (u / v radians for u m/s to starboard), the rates read at the
// IMU's stamp for each course time (t + the IMU's offset).
Series reference_course(const Signals& s, double imu_offset_s) {
  Series course = s.course;
  if (s.lever_across.size() < 2) return course;
  std::size_t j = 0;
  for (std::size_t i = 0; i < course.size(); ++i) {
    const double t = course.t[i] + imu_offset_s;
    while (j + 1 < s.lever_across.size() && s.lever_across.t[j + 1] < t) ++j;
    const double across = s.lever_across.value[std::min(j + 1, s.lever_across.size() - 1)];
    course.value[i] -= across / s.course_speed[i];
  }
  return course;
}

// A compass lag from its shift against the gyro and the IMU's own offset
// (independent estimates: their variances add).
ShiftEstimate compass_from(const ShiftEstimate& against_gyro, const ShiftEstimate& imu) {
  ShiftEstimate e = against_gyro;
  e.shift_s = imu.shift_s - against_gyro.shift_s;
  e.sigma_s = std::hypot(imu.sigma_s, against_gyro.sigma_s);
  e.found = against_gyro.found && imu.found;
  return e;
}

}  // namespace timing_detail

using namespace timing_detail;

struct TimingCalibrator::Impl {
  explicit Impl(const TimingOptions& o) : options(o), builder(o.min_speed_mps, o.gps_lever_arm_b_m) {}
  TimingOptions options;
  SignalBuilder builder;
  TimingCalibration c;
  double t_first = 0, t_last = 0;
};

TimingCalibrator::TimingCalibrator(const TimingOptions& options) : impl_(std::make_unique<Impl>(options)) {}
TimingCalibrator::~TimingCalibrator() = default;

void TimingCalibrator::add(const Measurement& m) {
  TimingCalibration& c = impl_->c;
  const double t = ns_to_seconds(m.header.t_valid_ns);
  if (c.imu_samples + c.fixes + c.velocities + c.headings == 0) impl_->t_first = t;
  impl_->t_last = t;
  switch (m.kind()) {
    case MeasurementKind::imu: c.imu_samples += m.get_if<ImuSample>()->has_angular_rate; break;
    case MeasurementKind::gnss_fix: ++c.fixes; break;
    case MeasurementKind::gnss_velocity: ++c.velocities; break;
    case MeasurementKind::attitude: ++c.headings; break;
    default: break;
  }
  impl_->builder.add(m);
}

TimingCalibration calibrate_timing(DatasetReader& reader, const TimingOptions& options) {
  TimingCalibrator calibrator(options);
  while (auto m = reader.next()) calibrator.add(*m);
  return calibrator.finish();
}

TimingCalibration TimingCalibrator::finish() {
  const TimingOptions& options = impl_->options;
  TimingCalibration c = impl_->c;
  c.duration_s = impl_->t_last - impl_->t_first;
  Signals& s = impl_->builder.s;

  if (s.int_vn.size() > 1 && s.fix_n.size() > 1) {
    const ShiftChannel position[] = {{&s.fix_n, &s.int_vn}, {&s.fix_e, &s.int_ve}};
    c.gps_velocity_lag = estimate_shift(position, options.shift);
  }
  // The course is the GPS velocity's: dated at its true time before it is
  // matched to the gyro.
  if (c.gps_velocity_lag && c.gps_velocity_lag->found)
    for (double& t : s.course.t) t -= c.gps_velocity_lag->shift_s;
  if (s.gyro_yaw.size() > 1 && s.course.size() > 1) {
    // The mast's swing is read at the IMU's offset, which is what is sought:
    // from none, twice (each pass's error is the last one's times the swing's
    // small share of the course).
    double offset = 0;
    for (int pass = 0; pass < 3; ++pass) {
      const Series course = reference_course(s, offset);
      const ShiftChannel channel[] = {{&course, &s.gyro_yaw, &s.crab}};
      c.imu_offset = estimate_shift(channel, options.shift);
      if (!c.imu_offset->found) break;
      offset = c.imu_offset->shift_s;
    }
  }
  if (s.gyro_yaw.size() > 1 && s.heading.size() > 1 && c.imu_offset) {
    const ShiftChannel heading[] = {{&s.heading, &s.gyro_yaw}};
    c.compass_lag = compass_from(estimate_shift(heading, options.shift), *c.imu_offset);
  }
  return c;
}

namespace {

std::string figure(const std::optional<ShiftEstimate>& e) {
  if (!e) return "no data";
  if (!e->found) return fmt::format("not found ({} segments of {} samples)", e->segments, e->samples);
  return fmt::format("{:+7.1f} ms ± {:5.1f} ms ({:3} segments, residual {:.3g})", e->shift_s * 1e3, e->sigma_s * 1e3,
                     e->segments, e->residual_rms);
}

void vessel_line(std::FILE* out, const std::optional<ShiftEstimate>& e, const std::string& sensor, const char* param,
                 const char* what) {
  if (!e || !e->found || sensor.empty()) return;
  fmt::print(out, "  {}: add {:+.0f} to params.{} ({})\n", sensor, e->shift_s * 1e3, param, what);
}

}  // namespace

void print_timing(const TimingCalibration& c, const DatasetMapping& mapping, std::FILE* out) {
  fmt::print(out, "Timing of {:.0f} s of data: {} IMU samples, {} fixes, {} velocities, {} headings.\n", c.duration_s,
             c.imu_samples, c.fixes, c.velocities, c.headings);
  fmt::print(out,
             "Each offset is a sensor's time stamp minus the true time of what it reports (positive: late),\n"
             "against the GPS positions; ± is 1σ (jackknife over blocks of the survey).\n\n");
  fmt::print(out, "  GPS velocity   {}   positions against the integrated velocity\n", figure(c.gps_velocity_lag));
  fmt::print(out, "  IMU            {}   course over ground against the integrated yaw rate\n", figure(c.imu_offset));
  fmt::print(out, "  compass        {}   heading against the integrated yaw rate\n", figure(c.compass_lag));
  fmt::print(out, "\nIn the vessel file (each plugin takes latency_ms off its stamps):\n");
  vessel_line(out, c.imu_offset, mapping.imu, "latency_ms",
              "microstrain_gx2; its default is the reply's transmission time");
  vessel_line(out, c.compass_lag, mapping.heading, "latency_ms", "nmea_compass");
  vessel_line(out, c.gps_velocity_lag, mapping.gps, "velocity_latency_ms", "topcon_gps: the velocity only");
}

}  // namespace sf::calibrate
