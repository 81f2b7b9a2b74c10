// The simulator's truth against its own ideal IMU: the readings VesselMotion
// gives, integrated by the filter's mechanisation from the true initial state,
// must follow the true trajectory. This is what makes the simulated surveys a
// test of the filter at all: a heave whose acceleration the accelerometers do
// not feel, or a crab whose turn the gyro does not see, would be a convention
// the filter could never meet.

#include <gtest/gtest.h>

#include <cmath>

#include "error_state_kf.hpp"
#include "sf/geodesy.hpp"
#include "sf/mounting.hpp"
#include "sim/vessel_motion.hpp"

namespace sf::ins {
namespace {

NavState nav_state_of(const sim::TrueState& s) {
  NavState x;
  x.p_llh = s.p_llh;
  x.v_ned_mps = s.v_ned_mps;
  x.q_nb = Eigen::Quaterniond(s.C_nb);
  return x;
}

// Over 120 s of a line, a half-circle turn and the next line, at 100 Hz, with
// waves, 0.15 m of heave and a 0.16 m/s current the boat crabs into.
//
// What integration alone leaves: each reading is the interval's mean (Simpson's
// rule), held over the 10 ms before it, so what remains is second order in dt
// (coning and sculling of the wave motion, ~ω θ dt² per step) and the turns'
// ends, where the track's yaw rate steps: Simpson's weights (1/6, 4/6, 1/6)
// misplace up to a third of the step within its interval, 0.2 rad/s × 10 ms / 3
// = 0.04° at each of the four ends in this run. A velocity error of 1 cm/s, a
// height error of 5 cm, 0.5 m of position and 0.15° of attitude bound that. The faults this test is for are far larger:
// point samples instead of means were 2.7 mm/s² of acceleration on rolling waves (0.32 m/s over the run); heave missing
// from the accelerometers is a 0.19 m/s swing of vertical velocity; the crab's rate missing from the gyro is the crab
// itself, 4-5°, in every turn.
TEST(SimMotion, TheIdealImuIntegratedByTheMechanisationFollowsTheTruth) {
  sim::LawnmowerConfig path;
  path.line_length_m = 100.0;
  path.still_s = 5.0;
  sim::WaveConfig waves;
  ASSERT_GT(waves.heave_amplitude_m, 0.0);
  const Eigen::Vector3d current(0.05, 0.15, 0.0);
  sim::VesselMotion motion(path, waves, 46.49, 6.62, 421.5, current);

  ErrorStateKf kf;
  kf.initialise(nav_state_of(motion.state()), ErrorMatrix::Identity() * 1e-6);
  kf.set_covariance_interval(1.0);  // the mean is what is checked
  const ImuNoise noise;
  const double dt = 0.01;
  double worst_velocity = 0, worst_height = 0, worst_horizontal = 0, worst_attitude = 0, largest_crab = 0;
  for (int k = 1; k <= 12000; ++k) {
    const sim::TrueState& s = motion.advance_to(k * dt);
    kf.propagate(ImuInput{s.imu_omega_b_rps, s.imu_f_b_mps2}, dt, noise);
    const NavState& x = kf.x();
    worst_velocity = std::max(worst_velocity, (x.v_ned_mps - s.v_ned_mps).norm());
    worst_height = std::max(worst_height, std::abs(x.p_llh.z() - s.p_llh.z()));
    const double north = (x.p_llh.x() - s.p_llh.x()) * wgs84::meridian_radius_m(s.p_llh.x());
    const double east =
        (x.p_llh.y() - s.p_llh.y()) * wgs84::prime_vertical_radius_m(s.p_llh.x()) * std::cos(s.p_llh.x());
    worst_horizontal = std::max(worst_horizontal, std::hypot(north, east));
    const Eigen::AngleAxisd error(Eigen::Matrix3d(x.C_nb() * s.C_nb.transpose()));
    worst_attitude = std::max(worst_attitude, std::abs(error.angle()));
    // The crab is real: the bow is off the course over ground.
    if (s.v_ned_mps.head<2>().norm() > 1.5) {
      const double course = std::atan2(s.v_ned_mps.y(), s.v_ned_mps.x());
      largest_crab = std::max(largest_crab, std::abs(std::remainder(s.rpy_rad.z() - course, 2 * kPi)));
    }
  }
  EXPECT_LT(worst_velocity, 0.01);
  EXPECT_LT(worst_height, 0.05);
  EXPECT_LT(worst_horizontal, 0.5);
  EXPECT_LT(worst_attitude, deg_to_rad(0.15));
  EXPECT_GT(largest_crab, deg_to_rad(3.0));
}

}  // namespace
}  // namespace sf::ins
