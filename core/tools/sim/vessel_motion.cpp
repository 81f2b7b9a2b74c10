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

VesselMotion::VesselMotion(LawnmowerConfig path, WaveConfig waves, double lat0_deg, double lon0_deg, double h_m)
    : track_(path), waves_(waves), h_m_(h_m), lat_(deg_to_rad(lat0_deg)), lon_(deg_to_rad(lon0_deg)) {
  evaluate(0.0);
}

const TrueState& VesselMotion::advance_to(double t_s) {
  // RK4 on (φ, λ) driven by the track's velocity, in steps of ≤ 10 ms.
  while (t_ < t_s - 1e-12) {
    const double dt = std::min(0.01, t_s - t_);
    auto v_at = [&](double t) { return track_.at(t).v_ned_mps; };
    const Eigen::Vector2d k1 = lat_lon_rate(lat_, h_m_, v_at(t_));
    const Eigen::Vector2d k2 = lat_lon_rate(lat_ + 0.5 * dt * k1.x(), h_m_, v_at(t_ + 0.5 * dt));
    const Eigen::Vector2d k3 = lat_lon_rate(lat_ + 0.5 * dt * k2.x(), h_m_, v_at(t_ + 0.5 * dt));
    const Eigen::Vector2d k4 = lat_lon_rate(lat_ + dt * k3.x(), h_m_, v_at(t_ + dt));
    const Eigen::Vector2d d = dt / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4);
    lat_ += d.x();
    lon_ += d.y();
    t_ += dt;
  }
  evaluate(t_s);
  return state_;
}

void VesselMotion::evaluate(double t) {
  const TrueMotion m = track_.at(t);
  TrueState& s = state_;
  s.t_s = t;
  s.p_llh = {lat_, lon_, h_m_};
  s.v_ned_mps = m.v_ned_mps;

  const double wr = 2 * kPi / waves_.roll_period_s, wp = 2 * kPi / waves_.pitch_period_s;
  const double ar = deg_to_rad(waves_.roll_amplitude_deg), ap = deg_to_rad(waves_.pitch_amplitude_deg);
  const double roll = ar * std::sin(wr * t), roll_rate = ar * wr * std::cos(wr * t);
  const double pitch = ap * std::sin(wp * t + 1.0), pitch_rate = ap * wp * std::cos(wp * t + 1.0);
  const double yaw = m.yaw_rad, yaw_rate = m.yaw_rate_rps;
  s.rpy_rad = {roll, pitch, yaw};
  s.C_nb = dcm_from_rpy(roll, pitch, yaw);
  // Z-Y-X Euler rates to the body rate.
  const double sr = std::sin(roll), cr = std::cos(roll), sp = std::sin(pitch), cp = std::cos(pitch);
  s.omega_nb_b_rps = {roll_rate - yaw_rate * sp, pitch_rate * cr + yaw_rate * sr * cp,
                      -pitch_rate * sr + yaw_rate * cr * cp};

  // Earth and transport rates, and the specific force from the navigation equation
  // v̇ = C_nb f + g − (2ω_ie + ω_en) × v (the vector form of the velocity equations in
  // docs/gps_ins_ekf.md, "Propagation").
  const double M = wgs84::meridian_radius_m(lat_) + h_m_;
  const double N = wgs84::prime_vertical_radius_m(lat_) + h_m_;
  const Eigen::Vector3d& v = s.v_ned_mps;
  const Eigen::Vector3d omega_ie(wgs84::kEarthRate_rps * std::cos(lat_), 0.0, -wgs84::kEarthRate_rps * std::sin(lat_));
  const Eigen::Vector3d omega_en(v.y() / N, -v.x() / M, -v.y() * std::tan(lat_) / N);
  const Eigen::Matrix3d C_bn = s.C_nb.transpose();
  s.omega_ib_b_rps = s.omega_nb_b_rps + C_bn * (omega_ie + omega_en);
  const Eigen::Vector3d g(0.0, 0.0, wgs84::normal_gravity_mps2(lat_, h_m_));
  const Eigen::Vector3d f_n = m.a_ned_mps2 - g + (2.0 * omega_ie + omega_en).cross(v);
  s.f_b_mps2 = C_bn * f_n;
}

}  // namespace sf::sim
