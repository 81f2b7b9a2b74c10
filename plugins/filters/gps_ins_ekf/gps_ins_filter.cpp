#include "gps_ins_filter.hpp"

#include <cmath>
#include <string>

#include "initial_state.hpp"
#include "measurement_models.hpp"
#include "sf/chi_square.hpp"
#include "sf/geodesy.hpp"

namespace sf::ins {

namespace {

double gate(double probability, int dof) { return probability > 0 ? chi_square_quantile(probability, dof) : 0.0; }

double wrap_pi(double a) { return std::remainder(a, 2.0 * kPi); }

// NED metres → (φ, λ, h) for a covariance: R_llh = T R_ned Tᵀ (docs/gps_ins_ekf.md,
// "GPS update").
Matrix3 covariance_to_llh(const Matrix3& cov_ned, const Vector3& p_llh) {
  const Matrix3 T = metres_to_llh(p_llh);
  return T * cov_ned * T.transpose();
}

Vector3 llh_of(const GnssFix& f) { return {deg_to_rad(f.lat_deg), deg_to_rad(f.lon_deg), f.height_m}; }

// A stated covariance whose σ on some axis is below `floor` gets that axis
// raised to it (off-diagonal terms kept: raising a diagonal keeps R positive).
template <int M>
Eigen::Matrix<double, M, M> floored(Eigen::Matrix<double, M, M> R, double floor) {
  const double var = floor * floor;
  for (int i = 0; i < M; ++i) R(i, i) = std::max(R(i, i), var);
  return R;
}

TrackPolicy track_policy(const GpsInsConfig& c) {
  return {c.gps_inflate_after_s, c.gps_reset_after_s, c.innovation_window, c.gps_lost_nis_ratio};
}

}  // namespace

GpsInsFilter::GpsInsFilter(GpsInsConfig config, std::vector<FilterInput> inputs)
    : config_(std::move(config)),
      alignment_(config_.alignment_s),
      position_track_("gps_position", track_policy(config_)),
      velocity_track_("gps_velocity", track_policy(config_)),
      current_(config_.current_time_constant_s, config_.current_drift_mps_per_sqrt_s),
      constraints_(config_.vessel_constraints) {
  for (const auto& in : inputs) inputs_.emplace_back(in, config_);
  kf_.set_covariance_interval(config_.covariance_interval_s);
  gate_pos_ = gate(config_.gate_gps_position, 3);
  gate_vel_2d_ = gate(config_.gate_gps_velocity, 2);
  gate_vel_3d_ = gate(config_.gate_gps_velocity, 3);
  gate_heading_ = gate(config_.gate_heading, 1);
  gate_mag_ = gate(config_.gate_magnetometer, 3);
  gate_water_1d_ = gate(config_.gate_gps_velocity, 1);
  gate_constraints_2d_ = gate(config_.gate_vessel_constraints, 2);
  gate_constraints_3d_ = gate(config_.gate_vessel_constraints, 3);
  if (!config_.smoothing.record.empty()) {
    recorder_ = std::make_unique<SmoothingRecorder>(config_.smoothing.record, config_.smoothing.max_epoch_interval_s,
                                                    config_.smoothing.sample_interval_s);
    kf_.set_observer(recorder_.get());
  }
}

void GpsInsFilter::finish() {
  if (recorder_) recorder_->finish(kf_);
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
  // An update is applied at the filter's time, the measurement's or, for one a
  // little older, the last propagated to.
  if (recorder_) recorder_->set_time(std::max(t_ns_, m.header.t_valid_ns));
  if (const auto* s = m.get_if<ImuSample>()) {
    on_imu(index, m, *s, log);
    return aligned_ && index == primary_ && s->has_specific_force && s->has_angular_rate;
  }
  if (const auto* f = m.get_if<GnssFix>()) on_fix(index, m, *f, log);
  if (const auto* v = m.get_if<GnssVelocity>()) on_velocity(index, m, *v, log);
  if (const auto* a = m.get_if<Attitude>()) on_attitude(index, m, *a, log);
  if (const auto* w = m.get_if<WaterSpeed>()) on_water_speed(m, *w);
  return false;
}

bool GpsInsFilter::propagate_to(TimeNs t_ns) {
  if (t_ns <= t_ns_) return false;
  double remaining = ns_to_seconds(t_ns - t_ns_);
  if (remaining > 5 * config_.max_imu_step_s) ++counters_.imu_gaps;
  // A gap is bridged in short steps with the last sample held (a pure prediction).
  bool covariance_moved = false;
  while (remaining > 1e-12) {
    const double dt = std::min(remaining, config_.max_imu_step_s);
    covariance_moved = kf_.propagate(last_imu_, dt, config_.noise) || covariance_moved;
    remaining -= dt;
  }
  t_ns_ = t_ns;
  return covariance_moved;
}

void GpsInsFilter::on_imu(int index, const Measurement& m, const ImuSample& s, PluginLog& log) {
  const TimeNs t = m.header.t_valid_ns;
  if (s.mag_b_gauss) latest_mag_b_ = *s.mag_b_gauss;
  if (s.has_specific_force && s.has_angular_rate) {
    inputs_[index].is_imu = true;
    on_inertial(index, t, ImuInput{s.omega_b_rps, s.f_b_mps2}, log);
  }
  // A magnetometer is an aiding sensor, whichever sensor carries it and whether
  // or not its sample also has inertial data (a dataset's mag.csv has none).
  if (aligned_ && config_.use_magnetometer && s.mag_b_gauss && !inputs_[index].faulty) {
    propagate_to(t);
    on_magnetometer(index, t, *s.mag_b_gauss, log);
  }
}

void GpsInsFilter::on_inertial(int index, TimeNs t, const ImuInput& u, PluginLog& log) {
  Input& in = inputs_[index];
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
    // Checked when the covariance moved: reading it at every sample would
    // propagate it at every sample (ErrorStateKf::set_covariance_interval).
    const bool covariance_moved = propagate_to(t);
    if (covariance_moved && (!kf_.P().diagonal().allFinite() || (kf_.P().diagonal().array() <= 0).any())) {
      kf_.check_covariance();
      ++counters_.covariance_repairs;
      covariance_repaired_ns_ = t;
    }
    apply_vessel_constraints(t);
    if (recorder_) {
      if (covariance_moved) recorder_->after_propagation(kf_);
      recorder_->on_sample(t, kf_.x());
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
    if (recorder_) recorder_->close_epoch(kf_);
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
    if (recorder_) recorder_->restart(kf_);
    last_imu_ = u;
  } else {
    log.warn("IMU " + in.sensor + " disagrees with " + inputs_[primary_].sensor +
             " while the aiding sensors agree with the filter: " + in.sensor + " judged faulty and isolated");
    in.faulty = true;
  }
}

bool GpsInsFilter::dead_reckoning(TimeNs t) const {
  return last_gps_accept_ns_ == 0 || ns_to_seconds(t - last_gps_accept_ns_) > config_.dead_reckoning_after_s;
}

void GpsInsFilter::apply_vessel_constraints(TimeNs t) {
  const bool reckoning = dead_reckoning(t);
  // The published covariance, not P(): reading P() would propagate the
  // covariance at every sample (ErrorStateKf::set_covariance_interval).
  if (!reckoning) constraints_.learn(t, kf_.x(), kf_.P_at_last_step()(kPos + 2, kPos + 2));
  if (!constraints_.due(t, reckoning)) return;
  const VesselConstraints::PseudoMeasurement p = constraints_.measure(t, kf_.x());
  UpdateResult r;
  double gate = gate_constraints_3d_;
  if (p.dof == 3) {
    r = kf_.update<3>(p.innovation, p.H, p.R, gate, 1.0);
  } else {
    gate = gate_constraints_2d_;
    const Eigen::Matrix<double, 2, kErrorStates> H2 = p.H.topRows<2>();
    r = kf_.update<2>(Eigen::Vector2d(p.innovation.head<2>()), H2, Eigen::Matrix2d(p.R.topLeftCorner<2, 2>()), gate,
                      1.0);
  }
  if (!r.ok) return;
  if (r.accepted)
    ++counters_.fused_vessel_constraints;
  else
    ++counters_.rejected_vessel_constraints;
  health_.record({"vessel_constraints", r.nis, r.nis_stated, gate, r.dof, r.accepted, t, 1.0});
}

void GpsInsFilter::on_magnetometer(int index, TimeNs t, const Vector3& mag_b, PluginLog&) {
  Input& in = inputs_[index];
  const TimeNs period = static_cast<TimeNs>(1e9 / config_.magnetometer_rate_hz);
  if (t - in.last_magnetometer_ns < period) return;
  in.last_magnetometer_ns = t;
  const Linearised<3> h = magnetic_field(kf_.x(), config_.earth_field_ned_gauss);
  const double sigma = std::max(config_.sigma_magnetometer_gauss, config_.floor_magnetometer_gauss);
  const double scale = in.magnetometer_noise.value();
  const auto r = kf_.update<3>(mag_b - h.predicted, h.H, Matrix3::Identity() * sigma * sigma, gate_mag_, scale);
  if (!r.ok) return;
  if (r.accepted) {
    ++counters_.fused_magnetometer;
    in.magnetometer_noise.record(r.nis, r.dof);
  } else {
    ++counters_.rejected_magnetometer;
  }
  health_.record({"magnetometer", r.nis, r.nis_stated, gate_mag_, r.dof, r.accepted, t, scale});
}

void GpsInsFilter::on_water_speed(const Measurement& m, const WaterSpeed& w) {
  if (!aligned_) return;
  const TimeNs t = m.header.t_valid_ns;
  propagate_to(t);
  // (A log without a transverse axis is taken as moving along its bow through the water.)
  const Vector3 w_b(w.forward_mps, w.starboard_mps.value_or(0.0), 0.0);
  const bool gps_holds =
      last_gps_accept_ns_ > 0 && ns_to_seconds(t - last_gps_accept_ns_) <= config_.water_speed_after_gps_s;
  if (gps_holds) {
    // The filter's velocity is GPS's: the difference is the current. Fusing the log
    // as well would use the same fixes twice.
    current_.add(t, kf_.x().v_ned_mps - kf_.x().C_nb() * w_b);
    ++counters_.current_samples;
    return;
  }
  if (!current_.known()) return;  // an outage before the current was learnt: the log cannot be corrected
  const Linearised<2> h = water_velocity(kf_.x(), current_.mean());
  // R: the log's own noise and the current's uncertainty through ∂h/∂c = −Ĉ_bn.
  const Eigen::Matrix<double, 2, 3> dh_dc = -kf_.x().C_nb().transpose().topRows<2>();
  Eigen::Matrix2d R = Eigen::Matrix2d::Identity() * w.sigma_mps * w.sigma_mps +
                      dh_dc.leftCols<2>() * dh_dc.leftCols<2>().transpose() * current_.variance(t);
  UpdateResult r;
  if (w.starboard_mps) {
    r = kf_.update<2>(w_b.head<2>() - h.predicted, h.H, R, gate_vel_2d_, 1.0);
  } else {
    const Eigen::Matrix<double, 1, 1> nu(w_b.x() - h.predicted.x()), R1(R(0, 0));
    r = kf_.update<1>(nu, h.H.topRows<1>(), R1, gate_water_1d_, 1.0);
  }
  if (!r.ok) return;
  if (r.accepted)
    ++counters_.fused_water_speed;
  else
    ++counters_.rejected_water_speed;
  health_.record(
      {"water_speed", r.nis, r.nis_stated, r.dof == 2 ? gate_vel_2d_ : gate_water_1d_, r.dof, r.accepted, t, 1.0});
}

void GpsInsFilter::on_fix(int index, const Measurement& m, const GnssFix& f, PluginLog& log) {
  if (f.fix == FixType::none) return;
  Input& in = inputs_[index];
  in.is_gps = true;
  const TimeNs t = m.header.t_valid_ns;
  gps_.on_fix(index, t, f, !aligned_);
  if (!aligned_) return;
  propagate_to(t);
  const Linearised<3> h = gps_position(kf_.x(), in.mounting.lever_arm_b_m);
  Vector3 nu = llh_of(f) - h.predicted;
  nu.y() = wrap_pi(nu.y());
  const Matrix3 R = covariance_to_llh(floored<3>(f.cov_ned_m2, config_.floor_gps_position_m), kf_.x().p_llh);
  // An isolated receiver is still scored (gate 0 would apply it: use an
  // impossible gate instead) so that it can be declared healthy again.
  const double g = in.faulty ? 1e-300 : gate_pos_;
  const NoiseScale noise = in.position_noise;
  const UpdateResult r = kf_.update<3>(nu, h.H, R, g, noise.value());
  // The fault isolation compares receivers by what each claims.
  if (r.ok) in.position.add(r.nis_stated);
  if (r.accepted && !in.faulty) in.position_noise.record(r.nis, r.dof);
  review_aiding_faults(log);
  if (in.faulty || !r.ok) return;
  if (r.accepted) {
    ++counters_.fused_position;
    last_gps_accept_ns_ = t;
    if (!kf_.check_covariance()) {
      ++counters_.covariance_repairs;
      covariance_repaired_ns_ = t;
      log.error("covariance lost positive definiteness after a GPS update: repaired");
    }
  } else {
    ++counters_.rejected_position;
    log.debug("GPS position rejected at " + format_iso8601(t) + ": NIS " + std::to_string(r.nis) + " > gate " +
              std::to_string(gate_pos_));
  }
  const Vector3 nu_m = metres_to_llh(kf_.x().p_llh).inverse() * nu;
  review_gps_test(position_track_, "gps_position", t, r, gate_pos_, noise, nu_m, kPos, log);
}

void GpsInsFilter::review_gps_test(TrackMonitor& monitor, const char* kind, TimeNs t, const UpdateResult& r,
                                   double gate, const NoiseScale& noise, const Vector3& innovation, int block,
                                   PluginLog& log) {
  health_.record({kind, r.nis, r.nis_stated, gate, r.dof, r.accepted, t, noise.value()});
  const double radius = block == kPos ? config_.gps_glitch_radius_m : config_.gps_velocity_glitch_mps;
  const auto verdict = monitor.record(t, r.nis, r.dof, gate, r.accepted, innovation.head<2>().norm() <= radius);
  if (verdict.action == TrackMonitor::Action::restart) restart_from_gps_now(t, verdict.reason, log);
  if (verdict.action != TrackMonitor::Action::inflate) return;
  // Each axis's variance grows by its innovation squared, so that the next
  // test of the same error passes (S_ii ≥ ν_i², NIS ≤ dof).
  Vector3 add = innovation.cwiseAbs2();
  if (r.dof == 2) add.z() = 0;
  if (block == kPos) {
    const Matrix3 T = metres_to_llh(kf_.x().p_llh);
    add = (T * add.asDiagonal() * T.transpose()).diagonal();
  }
  kf_.P().block<3, 3>(block, block).diagonal() += add;
  ++counters_.gps_inflations;
  log.debug(std::string(kind) + " covariance inflated at " + format_iso8601(t) + ": " +
            std::to_string(innovation.head<2>().norm()) + " horizontal, within the glitch radius");
}

void GpsInsFilter::restart_from_gps_now(TimeNs t, const std::string& reason, PluginLog& log) {
  const auto& latest = gps_.fix();
  if (!latest || t - latest->t_ns > kNsPerSecond) return;  // nothing recent to restart from
  const RecentGps::Fix& fix = *latest;
  GpsRestart gps;
  gps.antenna_llh = llh_of(fix.fix);
  gps.fix_cov_ned_m2 = floored<3>(fix.fix.cov_ned_m2, config_.floor_gps_position_m);
  if (!fix.fix.has_height) {  // a 2-D fix: the height stays the filter's
    gps.antenna_llh.z() = gps_position(kf_.x(), inputs_[fix.input].mounting.lever_arm_b_m).predicted.z();
    gps.fix_cov_ned_m2.row(2).setZero();
    gps.fix_cov_ned_m2.col(2).setZero();
    gps.fix_cov_ned_m2(2, 2) = kf_.P()(kPos + 2, kPos + 2);
  }
  gps.lever_b_m = inputs_[fix.input].mounting.lever_arm_b_m;
  gps.fix_age_s = ns_to_seconds(t - fix.t_ns);
  gps.fallback_velocity_var = config_.init_sigma_velocity_mps * config_.init_sigma_velocity_mps;
  if (const RecentGps::Velocity* recent = gps_.velocity(t, kNsPerSecond)) {
    const GnssVelocity& v = recent->velocity;
    gps.v_ned_mps = v.v_ned_mps;
    gps.velocity_cov = floored<3>(v.cov_ned_m2ps2, config_.floor_gps_velocity_mps);
    if (!v.has_vertical) {  // speed and course only: the vertical velocity stays the filter's
      gps.v_ned_mps->z() = kf_.x().v_ned_mps.z();
      gps.velocity_cov(2, 2) = gps.fallback_velocity_var;
    }
  }
  RestartInflation add;
  const double srp = deg_to_rad(config_.init_sigma_roll_pitch_deg);
  add.attitude_ned_rad2 =
      Vector3(srp * srp, srp * srp, sigma_yaw_at_alignment_rad_ * sigma_yaw_at_alignment_rad_).asDiagonal();
  const double sg = deg_to_rad(config_.init_sigma_gyro_bias_dps);
  add.gyro_bias_var = sg * sg;
  add.accel_bias_var = config_.init_sigma_accel_bias_mps2 * config_.init_sigma_accel_bias_mps2;
  if (recorder_) recorder_->close_epoch(kf_);
  restart_from_gps(kf_, gps, add);
  if (recorder_) recorder_->restart(kf_);
  position_track_.clear();
  velocity_track_.clear();
  last_gps_accept_ns_ = t;
  ++counters_.gps_resets;
  health_.record_reset(t, reason);
  log.warn("lost track of the GPS at " + format_iso8601(t) + ", position and velocity restarted from it: " + reason);
}

void GpsInsFilter::on_velocity(int index, const Measurement& m, const GnssVelocity& v, PluginLog& log) {
  Input& in = inputs_[index];
  in.is_gps = true;
  const TimeNs t = m.header.t_valid_ns;
  gps_.on_velocity(t, v);
  if (!aligned_ || in.faulty) return;
  propagate_to(t);
  const Linearised<3> h = gps_velocity(kf_.x(), last_imu_.omega_b_rps, in.mounting.lever_arm_b_m);
  const Vector3 nu = v.v_ned_mps - h.predicted;
  const Matrix3 R = floored<3>(v.cov_ned_m2ps2, config_.floor_gps_velocity_mps);
  UpdateResult r;
  double gate = gate_vel_3d_;
  const NoiseScale noise = in.velocity_noise;
  if (v.has_vertical) {
    r = kf_.update<3>(nu, h.H, R, gate, noise.value());
  } else {
    gate = gate_vel_2d_;
    const Eigen::Matrix<double, 2, kErrorStates> H2 = h.H.topRows<2>();
    r = kf_.update<2>(Eigen::Vector2d(nu.head<2>()), H2, Eigen::Matrix2d(R.topLeftCorner<2, 2>()), gate, noise.value());
  }
  if (!r.ok) return;
  if (r.accepted) {
    ++counters_.fused_velocity;
    in.velocity_noise.record(r.nis, r.dof);
  } else {
    ++counters_.rejected_velocity;
  }
  review_gps_test(velocity_track_, "gps_velocity", t, r, gate, noise, nu, kVel, log);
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
  const double sigma = deg_to_rad(std::max(a.sigma_heading_deg, config_.floor_heading_deg));
  R(0) = sigma * sigma;
  const double scale = in.heading_noise.value();
  const UpdateResult r = kf_.update<1>(nu, h.H, R, in.faulty ? 1e-300 : gate_heading_, scale);
  if (r.ok) in.heading.add(r.nis_stated);
  if (!in.faulty && r.ok && !r.accepted) ++counters_.rejected_heading;
  if (!in.faulty && r.accepted) {
    ++counters_.fused_heading;
    in.heading_noise.record(r.nis, r.dof);
  }
  if (!in.faulty && r.ok) health_.record({"heading", r.nis, r.nis_stated, gate_heading_, r.dof, r.accepted, t, scale});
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

std::optional<GpsInsFilter::HeadingChoice> GpsInsFilter::initial_heading(TimeNs t,
                                                                         const RecentGps::Velocity* velocity) const {
  const bool any = config_.heading_source == "auto";
  if ((any || config_.heading_source == "compass") && latest_compass_rad_ &&
      t - latest_compass_rad_->first < 2 * kNsPerSecond)
    return HeadingChoice{latest_compass_rad_->second, deg_to_rad(5.0), "compass"};
  if ((any || config_.heading_source == "magnetometer") && config_.use_magnetometer && latest_mag_b_)
    return HeadingChoice{alignment_.magnetic_heading_rad(*latest_mag_b_) + config_.declination_rad, deg_to_rad(10.0),
                         "magnetometer"};
  if ((any || config_.heading_source == "gps_course") && velocity &&
      velocity->velocity.speed_mps >= config_.gps_course_min_speed_mps) {
    // The course's own uncertainty (large for one from noisy positions) on top
    // of how far the heading may be from the course.
    const GnssVelocity& v = velocity->velocity;
    const double sigma_course = std::sqrt(v.cov_ned_m2ps2.topLeftCorner<2, 2>().trace() / 2) / v.speed_mps;
    return HeadingChoice{course_of(v),
                         std::hypot(deg_to_rad(config_.sigma_gps_course_deg), std::min(sigma_course, 1.0)),
                         velocity->from_fixes ? "GPS course from successive fixes" : "GPS course"};
  }
  return std::nullopt;
}

void GpsInsFilter::try_initialise(TimeNs t, PluginLog& log) {
  const auto& fix = gps_.fix();
  if (!alignment_.levelled() || !fix) return;
  const RecentGps::Velocity* velocity = gps_.velocity(t, kNsPerSecond);
  const auto heading = initial_heading(t, velocity);
  if (!heading) return;
  sigma_yaw_at_alignment_rad_ = heading->sigma_rad;
  const InitialState start = initial_state(
      config_,
      {alignment_.roll_rad(), alignment_.pitch_rad(), heading->yaw_rad, heading->sigma_rad,
       alignment_.mean_specific_force(), alignment_.averaged_s(),
       velocity ? std::sqrt(velocity->velocity.cov_ned_m2ps2.topLeftCorner<2, 2>().trace()) : 0.0,
       alignment_.horizontal_scatter_mps2()},
      *fix, inputs_[fix->input].mounting.lever_arm_b_m, velocity ? velocity->velocity.v_ned_mps : Vector3::Zero(), t);
  kf_.initialise(start.x, start.P);
  t_ns_ = t;
  if (recorder_) recorder_->restart(kf_);
  aligned_ = true;
  last_gps_accept_ns_ = fix->t_ns;
  gps_.aligned();
  char text[200];
  std::snprintf(text, sizeof text, "aligned: roll %.2f°, pitch %.2f°, heading %.1f° from %s; IMU %s",
                rad_to_deg(alignment_.roll_rad()), rad_to_deg(alignment_.pitch_rad()),
                std::fmod(rad_to_deg(heading->yaw_rad) + 360.0, 360.0), heading->source,
                inputs_[primary_].sensor.c_str());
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
  s.cov = navigation_covariance(x, kf.P_at_last_step());
  s.status = kPositionValid | kVelocityValid | kAttitudeValid | kHeadingValid;
  if (dead_reckoning(t)) s.status |= kDeadReckoning;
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
  copy.set_observer(nullptr);
  double remaining = t > t_ns_ ? ns_to_seconds(t - t_ns_) : 0.0;
  while (remaining > 1e-12) {
    const double dt = std::min(remaining, config_.max_imu_step_s);
    copy.propagate(last_imu_, dt, config_.noise);
    remaining -= dt;
  }
  copy.bring_covariance_up_to_date();  // a prediction's covariance is at its time
  return make_state(copy, std::max(t, t_ns_));
}

}  // namespace sf::ins
