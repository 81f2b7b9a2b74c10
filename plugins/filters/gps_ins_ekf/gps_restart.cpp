#include "gps_restart.hpp"

#include "measurement_models.hpp"

namespace sf::ins {

void restart_from_gps(ErrorStateKf& kf, const GpsRestart& gps, const RestartInflation& inflation) {
  NavState& x = kf.x();
  ErrorMatrix& P = kf.P();
  const Matrix3 T = metres_to_llh(gps.antenna_llh);
  const Vector3 v = gps.v_ned_mps.value_or(x.v_ned_mps);
  x.p_llh = gps.antenna_llh + T * (v * gps.fix_age_s - x.C_nb() * gps.lever_b_m);
  if (gps.v_ned_mps) x.v_ned_mps = *gps.v_ned_mps;

  for (int b : {kPos, kVel}) {
    P.middleRows<3>(b).setZero();
    P.middleCols<3>(b).setZero();
  }
  Matrix3 pos_m2 = gps.fix_cov_ned_m2;
  if (gps.v_ned_mps) pos_m2 += gps.velocity_cov * gps.fix_age_s * gps.fix_age_s;
  P.block<3, 3>(kPos, kPos) = T * pos_m2 * T.transpose();
  P.block<3, 3>(kVel, kVel) =
      gps.v_ned_mps ? gps.velocity_cov : Matrix3(Matrix3::Identity() * gps.fallback_velocity_var);
  // Adding a positive semi-definite block keeps P positive definite.
  const Matrix3 C_bn = x.C_nb().transpose();
  P.block<3, 3>(kAtt, kAtt) += C_bn * inflation.attitude_ned_rad2 * C_bn.transpose();
  P.block<3, 3>(kBg, kBg).diagonal().array() += inflation.gyro_bias_var;
  P.block<3, 3>(kBa, kBa).diagonal().array() += inflation.accel_bias_var;
}

}  // namespace sf::ins
