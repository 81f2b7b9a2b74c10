#include "initial_state.hpp"

#include <cmath>

#include "measurement_models.hpp"
#include "sf/geodesy.hpp"
#include "sf/mounting.hpp"

namespace sf::ins {

InitialState initial_state(const GpsInsConfig& c, const InitialAttitude& a, const RecentGps::Fix& fix,
                           const Vector3& lever, const Vector3& v, TimeNs now) {
  InitialState out;
  NavState& x = out.x;
  x.q_nb = Eigen::Quaterniond(dcm_from_rpy(a.roll_rad, a.pitch_rad, std::remainder(a.yaw_rad, 2 * kPi)));
  const Vector3 antenna(deg_to_rad(fix.fix.lat_deg), deg_to_rad(fix.fix.lon_deg), fix.fix.height_m);
  const double age = ns_to_seconds(now - fix.t_ns);
  x.p_llh = antenna + metres_to_llh(antenna) * (v * age - x.C_nb() * lever);
  x.v_ned_mps = v;

  ErrorMatrix& P = out.P;
  P.setZero();
  const double srp = deg_to_rad(c.init_sigma_roll_pitch_deg);
  // Roll/pitch/yaw uncertainties are about NED axes; δα is in the body frame.
  const Matrix3 att_n = Vector3(srp * srp, srp * srp, a.sigma_yaw_rad * a.sigma_yaw_rad).asDiagonal();
  const Matrix3 C_bn = x.C_nb().transpose();
  P.block<3, 3>(kAtt, kAtt) = C_bn * att_n * C_bn.transpose();
  Matrix3 pos_m = fix.fix.cov_ned_m2;
  pos_m.diagonal().array() += (v * age).squaredNorm() + 0.25;  // carried forward, lever arm
  const Matrix3 T = metres_to_llh(x.p_llh);
  P.block<3, 3>(kPos, kPos) = T * pos_m * T.transpose();
  const auto set = [&](int block, double sigma) { P.block<3, 3>(block, block).diagonal().setConstant(sigma * sigma); };
  set(kVel, c.init_sigma_velocity_mps);
  set(kBg, deg_to_rad(c.init_sigma_gyro_bias_dps));
  set(kBa, c.init_sigma_accel_bias_mps2);
  set(kKg, c.init_sigma_gyro_scale);
  set(kKa, c.init_sigma_accel_scale);
  return out;
}

}  // namespace sf::ins
