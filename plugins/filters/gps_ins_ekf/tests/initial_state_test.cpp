// The state the filter starts from: the levelling ties the tilt to the
// accelerometer bias in its covariance, as tightly as the levelling was quiet.

#include <gtest/gtest.h>

#include "initial_state.hpp"
#include "measurement_models.hpp"
#include "sf/geodesy.hpp"

namespace sf::ins {
namespace {

InitialState level_at_rest(double scatter_mps2, const Vector3& v_ned = Vector3::Zero()) {
  GpsInsConfig c;  // σ tilt 2°, σ accelerometer bias 0.1 m/s²
  RecentGps::Fix fix;
  fix.fix.lat_deg = 46.5;
  fix.fix.lon_deg = 6.6;
  fix.fix.height_m = 400;
  fix.fix.cov_ned_m2 = Matrix3::Identity();
  InitialAttitude a;
  a.yaw_rad = deg_to_rad(30);
  a.sigma_yaw_rad = deg_to_rad(5);
  a.levelled_f_b_mps2 = {0, 0, -9.806};
  a.levelling_s = 5;
  a.horizontal_scatter_mps2 = scatter_mps2;
  a.speed_sigma_mps = 0.05;
  return initial_state(c, a, fix, Vector3::Zero(), v_ned, 0);
}

// Correlation of the body-x tilt error (roll about x) with the y accelerometer
// bias: a level body's roll error δα_x tilts gravity into −y by g·δα_x, which a
// y bias of −g·δα_x would cancel exactly.
double roll_to_y_bias_correlation(const ErrorMatrix& P) {
  return P(kAtt, kBa + 1) / std::sqrt(P(kAtt, kAtt) * P(kBa + 1, kBa + 1));
}

TEST(GpsInsInitialState, AQuietLevellingTiesTheTiltToTheAccelerometerBias) {
  // Given a levelling on a calm mooring (only the accelerometers' noise),
  const InitialState s = level_at_rest(0.008);
  // then the combination the levelling measured, g·δα_x ± β_y, is known to the
  // levelling's precision while each part keeps its prior: the two are almost
  // fully correlated.
  EXPECT_GT(std::abs(roll_to_y_bias_correlation(s.P)), 0.99);
  EXPECT_GT(std::sqrt(s.P(kBa + 1, kBa + 1)), 0.05);
  // and the state itself is the levelled one (the constraint is met there).
  EXPECT_NEAR(Eigen::AngleAxisd(s.x.q_nb).angle(), deg_to_rad(30), 1e-12);
}

TEST(GpsInsInitialState, ALevellingInWavesOrOnTheMoveTiesThemLoosely) {
  // Given the specific force scattered by 0.5 m/s² (waves, a walker) or a vehicle
  // that set off during the levelling,
  const InitialState in_waves = level_at_rest(0.5), moving = level_at_rest(0.008, Vector3(2, 0, 0));
  // then the correlation is weak, and the covariance still a covariance.
  EXPECT_LT(std::abs(roll_to_y_bias_correlation(in_waves.P)), 0.5);
  EXPECT_LT(std::abs(roll_to_y_bias_correlation(moving.P)), 0.5);
  for (const InitialState* s : {&in_waves, &moving}) {
    ErrorStateKf kf;
    kf.initialise(s->x, s->P);
    EXPECT_TRUE(kf.check_covariance());
  }
}

}  // namespace
}  // namespace sf::ins
