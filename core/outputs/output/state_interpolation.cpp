#include "output/state_interpolation.hpp"

#include <cmath>

#include "sf/geodesy.hpp"

namespace sf {

FusedState interpolate_states(const FusedState& a, const FusedState& b, TimeNs t) {
  if (b.t_ns <= a.t_ns) return b;
  const double w = static_cast<double>(t - a.t_ns) / static_cast<double>(b.t_ns - a.t_ns);
  FusedState s = a;
  s.t_ns = t;
  s.lat_deg = a.lat_deg + w * (b.lat_deg - a.lat_deg);
  s.lon_deg = a.lon_deg + w * std::remainder(b.lon_deg - a.lon_deg, 360.0);
  s.height_m = a.height_m + w * (b.height_m - a.height_m);
  s.v_ned_mps = a.v_ned_mps + w * (b.v_ned_mps - a.v_ned_mps);
  s.q_nb = a.q_nb.slerp(w, b.q_nb);
  s.cov = a.cov + w * (b.cov - a.cov);
  s.status = a.status | b.status;
  s.faulty_inputs = a.faulty_inputs | b.faulty_inputs;
  return s;
}

FusedState carried_back(const FusedState& s, TimeNs t_ns) {
  const double dt = ns_to_seconds(s.t_ns - t_ns);  // ≥ 0: back in time
  FusedState out = s;
  out.t_ns = t_ns;
  const Eigen::Vector3d back_ned = -s.v_ned_mps * dt;
  const double lat = deg_to_rad(s.lat_deg);
  out.lat_deg += rad_to_deg(back_ned.x() / (wgs84::meridian_radius_m(lat) + s.height_m));
  out.lon_deg += rad_to_deg(back_ned.y() / ((wgs84::prime_vertical_radius_m(lat) + s.height_m) * std::cos(lat)));
  out.height_m -= back_ned.z();
  // p(t) = p(t1) − v·dt: the covariance through J = [I, −dt·I, 0; 0, I, 0; 0, 0, I]
  // (constant velocity; the acceleration over dt is not modelled).
  Eigen::Matrix<double, 9, 9> J = Eigen::Matrix<double, 9, 9>::Identity();
  J.block<3, 3>(0, 3) = -dt * Eigen::Matrix3d::Identity();
  out.cov = J * s.cov * J.transpose();
  return out;
}

}  // namespace sf
