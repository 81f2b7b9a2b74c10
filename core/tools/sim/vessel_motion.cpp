#include "sim/vessel_motion.hpp"

#include <cmath>

#include "sf/geodesy.hpp"
#include "sf/mounting.hpp"

namespace sf::sim {

namespace {

// (φ̇, λ̇) of a NED velocity at a latitude and height.
Eigen::Vector2d lat_lon_rate(double lat, double h, const Eigen::Vector3d& v) {
  return {v.x() / (wgs84::meridian_radius_m(lat) + h),
          v.y() / ((wgs84::prime_vertical_radius_m(lat) + h) * std::cos(lat))};
}

}  // namespace

VesselMotion::VesselMotion(LawnmowerConfig path, WaveConfig waves, double lat0_deg, double lon0_deg, double h_m,
                           const Eigen::Vector3d& current_ned_mps)
    : track_(path),
      waves_(waves),
      h_m_(h_m),
      current_ne_(current_ned_mps.head<2>()),
      lat_(deg_to_rad(lat0_deg)),
      lon_(deg_to_rad(lon0_deg)) {
  evaluate(0.0);
}

double VesselMotion::height_at(double t) const {
  return h_m_ + waves_.heave_amplitude_m * std::sin(2 * kPi * t / waves_.heave_period_s);
}

// A helmsman (or autopilot) holding a line over ground in a current points the
// bow up-current: the velocity through the water, v − c, is along the bow, so
// the heading leads the course by atan2(−c_cross, s − c_along) for a speed s
// over ground. The crab grows in with speed (s² / (s² + 0.5²)): a boat at rest
// keeps the track's heading, and the angle never passes atan2's cut (s ≫ |c| in
// the turns). What the crab leaves across the bow at speed (6 % of it at 2 m/s)
// is leeway.
double VesselMotion::heading_at(double t) const {
  const TrueMotion m = track_.at(t);
  const double s = m.v_ned_mps.head<2>().norm();
  const Eigen::Vector2d dir(std::cos(m.yaw_rad), std::sin(m.yaw_rad));
  const Eigen::Vector2d right(-dir.y(), dir.x());
  const double crab = std::atan2(-current_ne_.dot(right), s - current_ne_.dot(dir));
  return m.yaw_rad + crab * s * s / (s * s + 0.25);
}

const TrueState& VesselMotion::advance_to(double t_s) {
  const double t0 = t_;
  const TrueState start = state_;
  integrate_to(0.5 * (t0 + t_s));
  evaluate(0.5 * (t0 + t_s));
  const TrueState mid = state_;
  integrate_to(t_s);
  evaluate(t_s);
  if (t_s > t0) {
    state_.imu_omega_b_rps = (start.omega_ib_b_rps + 4.0 * mid.omega_ib_b_rps + state_.omega_ib_b_rps) / 6.0;
    state_.imu_f_b_mps2 = (start.f_b_mps2 + 4.0 * mid.f_b_mps2 + state_.f_b_mps2) / 6.0;
  }
  return state_;
}

void VesselMotion::integrate_to(double t_s) {
  // RK4 on (φ, λ) driven by the track's velocity, in steps of ≤ 10 ms.
  while (t_ < t_s - 1e-12) {
    const double dt = std::min(0.01, t_s - t_);
    auto v_at = [&](double t) { return track_.at(t).v_ned_mps; };
    const double h0 = height_at(t_), h_mid = height_at(t_ + 0.5 * dt), h1 = height_at(t_ + dt);
    const Eigen::Vector2d k1 = lat_lon_rate(lat_, h0, v_at(t_));
    const Eigen::Vector2d k2 = lat_lon_rate(lat_ + 0.5 * dt * k1.x(), h_mid, v_at(t_ + 0.5 * dt));
    const Eigen::Vector2d k3 = lat_lon_rate(lat_ + 0.5 * dt * k2.x(), h_mid, v_at(t_ + 0.5 * dt));
    const Eigen::Vector2d k4 = lat_lon_rate(lat_ + dt * k3.x(), h1, v_at(t_ + dt));
    const Eigen::Vector2d d = dt / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4);
    lat_ += d.x();
    lon_ += d.y();
    t_ += dt;
  }
}

void VesselMotion::evaluate(double t) {
  const TrueMotion m = track_.at(t);
  TrueState& s = state_;
  s.t_s = t;
  const double h = height_at(t);
  s.p_llh = {lat_, lon_, h};
  // Heave: h = h̄ + A sin(ω t), so v_D = −A ω cos(ω t) and a_D = A ω² sin(ω t).
  const double wh = 2 * kPi / waves_.heave_period_s, ah = waves_.heave_amplitude_m;
  Eigen::Vector3d a_ned = m.a_ned_mps2;
  s.v_ned_mps = m.v_ned_mps;
  s.v_ned_mps.z() = -ah * wh * std::cos(wh * t);
  a_ned.z() = ah * wh * wh * std::sin(wh * t);

  const double wr = 2 * kPi / waves_.roll_period_s, wp = 2 * kPi / waves_.pitch_period_s;
  const double ar = deg_to_rad(waves_.roll_amplitude_deg), ap = deg_to_rad(waves_.pitch_amplitude_deg);
  const double roll = ar * std::sin(wr * t), roll_rate = ar * wr * std::cos(wr * t);
  const double pitch = ap * std::sin(wp * t + 1.0), pitch_rate = ap * wp * std::cos(wp * t + 1.0);
  // The crab's rate by central difference: the heading is smooth (the track's
  // curvature steps only at a turn's ends), and over ±0.1 ms the truncation,
  // h² ψ‴ / 6, is below 1e-9 rad/s.
  constexpr double kStep = 1e-4;
  const double yaw = std::remainder(heading_at(t), 2 * kPi);
  const double yaw_rate = std::remainder(heading_at(t + kStep) - heading_at(t - kStep), 2 * kPi) / (2 * kStep);
  s.rpy_rad = {roll, pitch, yaw};
  s.C_nb = dcm_from_rpy(roll, pitch, yaw);
  // Z-Y-X Euler rates to the body rate.
  const double sr = std::sin(roll), cr = std::cos(roll), sp = std::sin(pitch), cp = std::cos(pitch);
  s.omega_nb_b_rps = {roll_rate - yaw_rate * sp, pitch_rate * cr + yaw_rate * sr * cp,
                      -pitch_rate * sr + yaw_rate * cr * cp};

  // Earth and transport rates, and the specific force from the navigation equation
  // v̇ = C_nb f + g − (2ω_ie + ω_en) × v (the vector form of the velocity equations in
  // docs/gps_ins_ekf.md, "Propagation").
  const double M = wgs84::meridian_radius_m(lat_) + h;
  const double N = wgs84::prime_vertical_radius_m(lat_) + h;
  const Eigen::Vector3d& v = s.v_ned_mps;
  const Eigen::Vector3d omega_ie(wgs84::kEarthRate_rps * std::cos(lat_), 0.0, -wgs84::kEarthRate_rps * std::sin(lat_));
  const Eigen::Vector3d omega_en(v.y() / N, -v.x() / M, -v.y() * std::tan(lat_) / N);
  const Eigen::Matrix3d C_bn = s.C_nb.transpose();
  s.omega_ib_b_rps = s.omega_nb_b_rps + C_bn * (omega_ie + omega_en);
  const Eigen::Vector3d g(0.0, 0.0, wgs84::normal_gravity_mps2(lat_, h));
  const Eigen::Vector3d f_n = a_ned - g + (2.0 * omega_ie + omega_en).cross(v);
  s.f_b_mps2 = C_bn * f_n;
  s.imu_omega_b_rps = s.omega_ib_b_rps;
  s.imu_f_b_mps2 = s.f_b_mps2;
}

}  // namespace sf::sim
