#include "gps_ins_filter.hpp"

#include <cmath>
#include <string>

#include "measurement_models.hpp"
#include "sf/chi_square.hpp"
#include "sf/geodesy.hpp"

namespace sf::ins {

namespace {

double gate(double probability, int dof) {
  return probability > 0 ? chi_square_quantile(probability, dof) : 0.0;
}

double wrap_pi(double a) { return std::remainder(a, 2.0 * kPi); }

// NED metres → (φ, λ, h) for a covariance: R_llh = T R_ned Tᵀ (seed-model.md §3).
Matrix3 covariance_to_llh(const Matrix3& cov_ned, const Vector3& p_llh) {
  const Matrix3 T = metres_to_llh(p_llh);
  return T * cov_ned * T.transpose();
}

Vector3 llh_of(const GnssFix& f) { return {deg_to_rad(f.lat_deg), deg_to_rad(f.lon_deg), f.height_m}; }

}  // namespace

GpsInsFilter::GpsInsFilter(GpsInsConfig config, std::vector<FilterInput> inputs)
    : config_(std::move(config)), alignment_(config_.alignment_s) {
  for (const auto& in : inputs) inputs_.emplace_back(in, config_.innovation_window);
  gate_pos_ = gate(config_.gate_gps_position, 3);
  gate_vel_2d_ = gate(config_.gate_gps_velocity, 2);
  gate_vel_3d_ = gate(config_.gate_gps_velocity, 3);
  gate_heading_ = gate(config_.gate_heading, 1);
  gate_mag_ = gate(config_.gate_magnetometer, 3);
}

int GpsInsFilter::index_of(std::string_view sensor) const {
  for (std::size_t i = 0; i < inputs_.size(); ++i)
    if (inputs_[i].sensor == sensor) return static_cast<int>(i);
  return -1;
}

std::uint32_t GpsInsFilter::faulty_inputs() const {
  std::uint32_t mask = 0;
  for (std::size_t i = 0; i < inputs_.size() && i < 32; ++i)
    if (inputs_[i].faulty) mask |= 1u << i;
  return mask;
}

bool GpsInsFilter::process(const Measurement& m, PluginLog& log) {
  const int index = index_of(m.header.sensor);
  if (index < 0) return false;
  if (const auto* s = m.get_if<ImuSample>()) {
    on_imu(index, m, *s, log);
    return aligned_ && index == primary_ && s->has_specific_force && s->has_angular_rate;
  }
  if (const auto* f = m.get_if<GnssFix>()) on_fix(index, m, *f, log);
  if (const auto* v = m.get_if<GnssVelocity>()) on_velocity(index, m, *v, log);
  if (const auto* a = m.get_if<Attitude>()) on_attitude(index, m, *a, log);
  return false;
}

void GpsInsFilter::propagate_to(TimeNs t_ns) {
  if (t_ns <= t_ns_) return;
  double remaining = ns_to_seconds(t_ns - t_ns_);
  if (remaining > 5 * config_.max_imu_step_s) ++counters_.imu_gaps;
  // A gap is bridged in short steps with the last sample held (a pure prediction).
  while (remaining > 1e-12) {
    const double dt = std::min(remaining, config_.max_imu_step_s);
    kf_.propagate(last_imu_, dt, config_.noise);
    remaining -= dt;
  }
  t_ns_ = t_ns;
}

void GpsInsFilter::on_imu(int index, const Measurement& m, const ImuSample& s, PluginLog& log) {
  Input& in = inputs_[index];
  in.is_imu = true;
  const TimeNs t = m.header.t_valid_ns;
  if (s.mag_b_gauss) latest_mag_b_ = *s.mag_b_gauss;
  if (!s.has_specific_force || !s.has_angular_rate) return;
  const ImuInput u{s.omega_b_rps, s.f_b_mps2};

  if (!aligned_) {
    if (primary_ < 0 || index < primary_) {
      if (primary_ >= 0) alignment_.reset();
      primary_ = index;  // the first IMU in the vessel file's order leads
    }
    if (index != primary_) return;
    alignment_.add_imu(t, u.f_b_mps2);
    last_imu_ = u;
    t_ns_ = t;
    try_initialise(t, log);
    return;
  }

  if (index == primary_) {
    // The sample closes the interval that ends at its time (zero-order hold).
    last_imu_ = u;
    propagate_to(t);
    if (config_.use_magnetometer && s.mag_b_gauss) on_magnetometer(index, t, *s.mag_b_gauss, log);
    if (!kf_.P().diagonal().allFinite() || (kf_.P().diagonal().array() <= 0).any()) {
      kf_.check_covariance();
      ++counters_.covariance_repairs;
      covariance_repaired_ns_ = t;
    }
    return;
  }

  // A secondary IMU: compared with the primary, never fused.
  if (in.faulty) return;
  if (!in.imu_check) {
    // The difference of two IMUs' samples has √2 times one IMU's noise per sample,
    // at the 100 Hz these devices run at.
    const double rate_hz = 100.0;
    in.imu_check.emplace(std::sqrt(2.0 * rate_hz) * config_.noise.gyro_noise_rps_rthz,
                         std::sqrt(2.0 * rate_hz) * config_.noise.accel_noise_mps2_rthz, 100);
  }
  // Raw against raw: the residual is the two IMUs' bias difference plus noise,
  // independent of how the filter's own bias estimates move.
  in.imu_check->add(t, u.omega_b_rps - last_imu_.omega_b_rps, u.f_b_mps2 - last_imu_.f_b_mps2);
  if (!in.imu_check->disagree()) return;
  if (aiding_abnormal()) {
    // The aiding sensors disagree with a filter driven by the primary: it is the
    // primary that is wrong. Its bias estimates do not belong to the new IMU.
    log.warn("IMU " + inputs_[primary_].sensor + " disagrees with " + in.sensor +
             " and with the aiding sensors: judged faulty, switching to " + in.sensor);
    inputs_[primary_].faulty = true;
    primary_ = index;
    ++counters_.imu_switches;
    kf_.x().bias_gyro_rps.setZero();
    kf_.x().bias_accel_mps2.setZero();
    ErrorMatrix& P = kf_.P();
    for (int b : {kBg, kBa}) {
      P.middleRows<3>(b).setZero();
      P.middleCols<3>(b).setZero();
    }
    const double sg = deg_to_rad(config_.init_sigma_gyro_bias_dps);
    P.block<3, 3>(kBg, kBg).diagonal().setConstant(sg * sg);
    P.block<3, 3>(kBa, kBa).diagonal().setConstant(config_.init_sigma_accel_bias_mps2 *
                                                    config_.init_sigma_accel_bias_mps2);
    last_imu_ = u;
  } else {
    log.warn("IMU " + in.sensor + " disagrees with " + inputs_[primary_].sensor +
             " while the aiding sensors agree with the filter: " + in.sensor +
             " judged faulty and isolated");
    in.faulty = true;
  }
}

void GpsInsFilter::on_magnetometer(int index, TimeNs t, const Vector3& mag_b, PluginLog&) {
  Input& in = inputs_[index];
  const TimeNs period = static_cast<TimeNs>(1e9 / config_.magnetometer_rate_hz);
  if (t - in.last_magnetometer_ns < period) return;
  in.last_magnetometer_ns = t;
  const Linearised<3> h = magnetic_field(kf_.x(), config_.earth_field_ned_gauss);
  const double var = config_.sigma_magnetometer_gauss * config_.sigma_magnetometer_gauss;
  const auto r = kf_.update<3>(mag_b - h.predicted, h.H, Matrix3::Identity() * var, gate_mag_);
  if (r.ok && !r.accepted) ++counters_.rejected_magnetometer;
  if (r.ok) health_.record("magnetometer", r.nis, gate_mag_, r.accepted, t);
}

void GpsInsFilter::on_fix(int index, const Measurement& m, const GnssFix& f, PluginLog& log) {
  if (f.fix == FixType::none) return;
  Input& in = inputs_[index];
  in.is_gps = true;
  const TimeNs t = m.header.t_valid_ns;
  if (!aligned_) {
    latest_fix_ = Latest{t, f, index};
    return;
  }
  propagate_to(t);
  const Linearised<3> h = gps_position(kf_.x(), in.mounting.lever_arm_b_m);
  Vector3 nu = llh_of(f) - h.predicted;
  nu.y() = wrap_pi(nu.y());
  const Matrix3 R = covariance_to_llh(f.cov_ned_m2, kf_.x().p_llh);
  // An isolated receiver is still scored (gate 0 would apply it: use an
  // impossible gate instead) so that it can be declared healthy again.
  const double g = in.faulty ? 1e-300 : gate_pos_;
  const UpdateResult r = kf_.update<3>(nu, h.H, R, g);
  if (r.ok) in.position.add(r.nis);
  review_aiding_faults(log);
  if (in.faulty) return;
  if (r.ok) health_.record("gps_position", r.nis, gate_pos_, r.accepted, t);
  if (r.accepted) {
    last_gps_accept_ns_ = t;
    gps_rejecting_since_.reset();
    if (!kf_.check_covariance()) {
      ++counters_.covariance_repairs;
      covariance_repaired_ns_ = t;
      log.error("covariance lost positive definiteness after a GPS update: repaired");
    }
    return;
  }
  ++counters_.rejected_position;
  if (!gps_rejecting_since_) gps_rejecting_since_ = t;
  if (ns_to_seconds(t - *gps_rejecting_since_) >= config_.gps_reset_after_s) {
    reset_position_to_fix(f, in.mounting.lever_arm_b_m, log);
    gps_rejecting_since_.reset();
    last_gps_accept_ns_ = t;
  }
}

void GpsInsFilter::reset_position_to_fix(const GnssFix& f, const Vector3& lever_b, PluginLog& log) {
  NavState& x = kf_.x();
  const Vector3 antenna = llh_of(f);
  x.p_llh = antenna - metres_to_llh(antenna) * (x.C_nb() * lever_b);
  ErrorMatrix& P = kf_.P();
  P.middleRows<3>(kPos).setZero();
  P.middleCols<3>(kPos).setZero();
  P.block<3, 3>(kPos, kPos) = covariance_to_llh(f.cov_ned_m2, x.p_llh);
  ++counters_.gps_resets;
  log.warn("every fix rejected for " + std::to_string(config_.gps_reset_after_s) +
           " s: position restarted from GPS");
}

void GpsInsFilter::on_velocity(int index, const Measurement& m, const GnssVelocity& v, PluginLog& log) {
  Input& in = inputs_[index];
  in.is_gps = true;
  const TimeNs t = m.header.t_valid_ns;
  if (!aligned_) {
    latest_velocity_ = {t, v};
    return;
  }
  if (in.faulty) return;
  propagate_to(t);
  const Linearised<3> h = gps_velocity(kf_.x(), last_imu_.omega_b_rps, in.mounting.lever_arm_b_m);
  const Vector3 nu = v.v_ned_mps - h.predicted;
  UpdateResult r;
  if (v.has_vertical) {
    r = kf_.update<3>(nu, h.H, v.cov_ned_m2ps2, gate_vel_3d_);
  } else {
    const Eigen::Matrix<double, 2, kErrorStates> H2 = h.H.topRows<2>();
    r = kf_.update<2>(Eigen::Vector2d(nu.head<2>()), H2, Eigen::Matrix2d(v.cov_ned_m2ps2.topLeftCorner<2, 2>()),
                      gate_vel_2d_);
  }
  if (r.ok && !r.accepted) ++counters_.rejected_velocity;
  if (r.ok) health_.record("gps_velocity", r.nis, v.has_vertical ? gate_vel_3d_ : gate_vel_2d_, r.accepted, t);
  (void)log;
}

void GpsInsFilter::on_attitude(int index, const Measurement& m, const Attitude& a, PluginLog& log) {
  Input& in = inputs_[index];
  in.is_compass = true;
  const TimeNs t = m.header.t_valid_ns;
  const double measured = deg_to_rad(a.heading_true_deg);
  if (!aligned_) {
    // The sensor's heading, less its mounting yaw, is the body's (small tilts of
    // the mounting aside).
    latest_compass_rad_ = {t, wrap_pi(measured - deg_to_rad(in.mounting.rpy_deg.z()))};
    return;
  }
  propagate_to(t);
  const Linearised<1> h = heading(kf_.x(), in.C_bs);
  Eigen::Matrix<double, 1, 1> nu, R;
  nu(0) = wrap_pi(measured - h.predicted(0));
  const double sigma = deg_to_rad(a.sigma_heading_deg);
  R(0) = sigma * sigma;
  const UpdateResult r = kf_.update<1>(nu, h.H, R, in.faulty ? 1e-300 : gate_heading_);
  if (r.ok) in.heading.add(r.nis);
  if (!in.faulty && r.ok && !r.accepted) ++counters_.rejected_heading;
  if (!in.faulty && r.ok) health_.record("heading", r.nis, gate_heading_, r.accepted, t);
  review_aiding_faults(log);
}

bool GpsInsFilter::aiding_abnormal() const {
  for (const Input& in : inputs_) {
    if (in.faulty) continue;
    if (in.position.abnormal() || in.heading.abnormal()) return true;
  }
  return false;
}

void GpsInsFilter::review_aiding_faults(PluginLog& log) {
  // A kind's sensor is isolated only while another of its kind is healthy.
  for (bool gps : {true, false}) {
    int healthy = 0;
    for (const Input& in : inputs_) {
      if ((gps ? in.is_gps : in.is_compass) && !(gps ? in.position : in.heading).abnormal()) ++healthy;
    }
    for (Input& in : inputs_) {
      if (!(gps ? in.is_gps : in.is_compass)) continue;
      const bool abnormal = (gps ? in.position : in.heading).abnormal();
      if (!in.faulty && abnormal && healthy > 0) {
        in.faulty = true;
        log.warn(in.sensor + ": innovations inconsistent with the filter and with the other " +
                 (gps ? "GPS receivers" : "heading sensors") + ": judged faulty and isolated");
      } else if (in.faulty && !abnormal) {
        in.faulty = false;
        log.info(in.sensor + ": consistent again, fused again");
      }
    }
  }
}

void GpsInsFilter::try_initialise(TimeNs t, PluginLog& log) {
  if (!alignment_.levelled() || !latest_fix_) return;
  std::optional<double> yaw;
  double sigma_yaw = 0;
  std::string source;
  const bool want_any = config_.heading_source == "auto";
  if ((want_any || config_.heading_source == "compass") && latest_compass_rad_ &&
      t - latest_compass_rad_->first < 2 * kNsPerSecond) {
    yaw = latest_compass_rad_->second;
    sigma_yaw = deg_to_rad(5.0);
    source = "compass";
  } else if ((want_any || config_.heading_source == "magnetometer") && config_.use_magnetometer &&
             latest_mag_b_) {
    yaw = alignment_.magnetic_heading_rad(*latest_mag_b_) + config_.declination_rad;
    sigma_yaw = deg_to_rad(10.0);
    source = "magnetometer";
  } else if ((want_any || config_.heading_source == "gps_course") && latest_velocity_ &&
             latest_velocity_->second.speed_mps >= config_.gps_course_min_speed_mps &&
             t - latest_velocity_->first < kNsPerSecond) {
    yaw = deg_to_rad(latest_velocity_->second.course_deg);
    sigma_yaw = deg_to_rad(config_.sigma_gps_course_deg);
    source = "GPS course";
  }
  if (!yaw) return;

  NavState x;
  x.q_nb = Eigen::Quaterniond(dcm_from_rpy(alignment_.roll_rad(), alignment_.pitch_rad(), wrap_pi(*yaw)));
  const Latest& fix = *latest_fix_;
  const Vector3 antenna = llh_of(fix.fix);
  const Vector3 lever = inputs_[fix.input].mounting.lever_arm_b_m;
  Vector3 v = Vector3::Zero();
  if (latest_velocity_ && t - latest_velocity_->first < kNsPerSecond) v = latest_velocity_->second.v_ned_mps;
  // The fix may be up to one GPS period older than now: carry it forward.
  const double age = ns_to_seconds(t - fix.t_ns);
  x.p_llh = antenna + metres_to_llh(antenna) * (v * age - x.C_nb() * lever);
  x.v_ned_mps = v;

  ErrorMatrix P = ErrorMatrix::Zero();
  const double srp = deg_to_rad(config_.init_sigma_roll_pitch_deg);
  // Roll/pitch/yaw uncertainties are about NED axes; δα is in the body frame.
  const Matrix3 att_n = Vector3(srp * srp, srp * srp, sigma_yaw * sigma_yaw).asDiagonal();
  const Matrix3 C_bn = x.C_nb().transpose();
  P.block<3, 3>(kAtt, kAtt) = C_bn * att_n * C_bn.transpose();
  Matrix3 pos_m = fix.fix.cov_ned_m2;
  pos_m.diagonal().array() += (v * age).squaredNorm() + 0.25;  // carried forward, lever arm
  P.block<3, 3>(kPos, kPos) = covariance_to_llh(pos_m, x.p_llh);
  const double sv = config_.init_sigma_velocity_mps;
  P.block<3, 3>(kVel, kVel).diagonal().setConstant(sv * sv);
  const double sg = deg_to_rad(config_.init_sigma_gyro_bias_dps);
  P.block<3, 3>(kBg, kBg).diagonal().setConstant(sg * sg);
  P.block<3, 3>(kBa, kBa).diagonal().setConstant(config_.init_sigma_accel_bias_mps2 * config_.init_sigma_accel_bias_mps2);
  P.block<3, 3>(kKg, kKg).diagonal().setConstant(config_.init_sigma_gyro_scale * config_.init_sigma_gyro_scale);
  P.block<3, 3>(kKa, kKa).diagonal().setConstant(config_.init_sigma_accel_scale * config_.init_sigma_accel_scale);
  kf_.initialise(x, P);
  t_ns_ = t;
  aligned_ = true;
  last_gps_accept_ns_ = fix.t_ns;
  char text[160];
  std::snprintf(text, sizeof text, "aligned: roll %.2f°, pitch %.2f°, heading %.1f° from %s; IMU %s",
                rad_to_deg(alignment_.roll_rad()), rad_to_deg(alignment_.pitch_rad()),
                std::fmod(rad_to_deg(*yaw) + 360.0, 360.0), source.c_str(), inputs_[primary_].sensor.c_str());
  log.info(text);
}

FusedState GpsInsFilter::make_state(const ErrorStateKf& kf, TimeNs t) const {
  const NavState& x = kf.x();
  FusedState s;
  s.t_ns = t;
  s.lat_deg = rad_to_deg(x.p_llh.x());
  s.lon_deg = rad_to_deg(std::remainder(x.p_llh.y(), 2 * kPi));
  s.height_m = x.p_llh.z();
  s.v_ned_mps = x.v_ned_mps;
  s.q_nb = x.q_nb;
  const Vector3 rpy = rpy_from_dcm(x.C_nb());
  s.rpy_deg = {rad_to_deg(rpy.x()), rad_to_deg(rpy.y()), std::fmod(rad_to_deg(rpy.z()) + 360.0, 360.0)};
  // [pos NED m, vel, attitude error in NED] = J [δα, δp, δv] with pos = T⁻¹ δp and ψ = C_nb δα.
  Eigen::Matrix<double, 9, 9> J = Eigen::Matrix<double, 9, 9>::Zero();
  J.block<3, 3>(0, 3) = metres_to_llh(x.p_llh).inverse();
  J.block<3, 3>(3, 6).setIdentity();
  J.block<3, 3>(6, 0) = x.C_nb();
  s.cov = J * kf.P().topLeftCorner<9, 9>() * J.transpose();
  s.status = kPositionValid | kVelocityValid | kAttitudeValid | kHeadingValid;
  if (ns_to_seconds(t - last_gps_accept_ns_) > config_.dead_reckoning_after_s) s.status |= kDeadReckoning;
  s.faulty_inputs = faulty_inputs();
  if (s.faulty_inputs) s.status |= kSensorFault;
  if (covariance_repaired_ns_ >= 0 && t - covariance_repaired_ns_ < kNsPerSecond) s.status |= kCovarianceRepaired;
  return s;
}

std::optional<FusedState> GpsInsFilter::state() const {
  if (!aligned_) return std::nullopt;
  return make_state(kf_, t_ns_);
}

std::optional<FusedState> GpsInsFilter::predict(TimeNs t) const {
  if (!aligned_) return std::nullopt;
  ErrorStateKf copy = kf_;
  double remaining = t > t_ns_ ? ns_to_seconds(t - t_ns_) : 0.0;
  while (remaining > 1e-12) {
    const double dt = std::min(remaining, config_.max_imu_step_s);
    copy.propagate(last_imu_, dt, config_.noise);
    remaining -= dt;
  }
  return make_state(copy, std::max(t, t_ns_));
}

}  // namespace sf::ins
