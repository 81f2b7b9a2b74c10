#include "initial_state.hpp"

#include <cmath>

#include "measurement_models.hpp"
#include "navigation_equations.hpp"
#include "sf/geodesy.hpp"
#include "sf/mounting.hpp"

namespace sf::ins {

namespace {

// The levelling chose the tilt that makes the mean specific force vertical, so
// whatever accelerometer bias there is went into the tilt: the two errors are
// tied (g·δtilt + β_horizontal = 0), not independent as the initial σ alone
// would say. Applied as the measurement "the horizontal NED acceleration error
// is zero", through the velocity rows of F: it leaves the estimate as it is (the
// levelled state meets it) and gives the covariance that correlation. Its σ is
// what the vehicle's own motion may have left in the mean: the scatter of the
// horizontal specific force over the window (waves do not average out over a
// few seconds; on a calm mooring it is the sensor noise), and the mean
// acceleration it may have had: its speed now (beyond that speed's noise) over
// the window (a walker who set off during it).
void correlate_tilt_with_accel_bias(const InitialAttitude& a, InitialState& s) {
  if (a.levelling_s <= 0) return;
  ErrorMatrix F;
  Eigen::Matrix<double, kErrorStates, kNoiseStates> G;
  error_dynamics(s.x, ImuInput{Vector3::Zero(), a.levelled_f_b_mps2}, F, G);
  ErrorStateKf kf;
  kf.initialise(s.x, s.P);
  const Eigen::Matrix<double, 2, kErrorStates> H = F.block<2, kErrorStates>(kVel, 0);
  const double speed_change = std::max(0.0, s.x.v_ned_mps.head<2>().norm() - 2 * a.speed_sigma_mps) / a.levelling_s;
  // At least 1e-4 m/s² (an accelerometer's resolution), for a scatter-free input.
  const double var =
      std::max(a.horizontal_scatter_mps2 * a.horizontal_scatter_mps2 + speed_change * speed_change, 1e-8);
  kf.update<2>(Eigen::Vector2d::Zero(), H, Eigen::Matrix2d::Identity() * var, 0.0);
  s.P = kf.P();
}

}  // namespace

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
  correlate_tilt_with_accel_bias(a, out);
  return out;
}

}  // namespace sf::ins
