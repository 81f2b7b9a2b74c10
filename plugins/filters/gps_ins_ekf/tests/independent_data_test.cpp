// The navigation equations against an independent simulator's physics
// (../shared/data/dev_survey_mems: Aceinna gnss-ins-sim, whose README states
// its conventions): from the true state at each truth row, our state rates
// driven by its IMU rows must reproduce the true velocity and attitude 0.05 s
// later, to its sensors' noise. A convention our own simulator shares with the
// filter (a frame transposed, the Earth's rate of the wrong sign, an IMU row's
// time meaning the other end of its interval) passes our own tests and fails
// here.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "evaluation/csv_table.hpp"
#include "navigation_equations.hpp"
#include "sf/geodesy.hpp"
#include "sf/mounting.hpp"

namespace sf::ins {
namespace {

const std::filesystem::path kData = SEAFUSE_SHARED_DATA "/dev_survey_mems";

struct Residuals {
  Vector3 mean = Vector3::Zero(), rms = Vector3::Zero();
};

class IndependentStrapdown : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    ASSERT_TRUE(std::filesystem::exists(kData)) << kData << ": the independent datasets are missing";
    imu_ = new CsvTable(CsvTable::load(kData / "imu.csv", {"t_s", "ax", "ay", "az", "gx", "gy", "gz"}));
    truth_ = new CsvTable(CsvTable::load(kData / "truth.csv", {"t_s", "lat_deg", "lon_deg", "h_m", "vn", "ve", "vd",
                                                               "roll_deg", "pitch_deg", "yaw_deg"}));
  }
  static void TearDownTestSuite() {
    delete imu_;
    delete truth_;
  }

  // The README's turn-on biases of this run; its Gauss–Markov part stays in.
  static NavState truth_at(std::size_t k) {
    const CsvTable& t = *truth_;
    const auto v = [&](const char* name) { return t.at(k, t.column(name)); };
    NavState x;
    x.p_llh = {deg_to_rad(v("lat_deg")), deg_to_rad(v("lon_deg")), v("h_m")};
    x.v_ned_mps = {v("vn"), v("ve"), v("vd")};
    x.q_nb = Eigen::Quaterniond(
        dcm_from_rpy(deg_to_rad(v("roll_deg")), deg_to_rad(v("pitch_deg")), deg_to_rad(v("yaw_deg"))));
    x.bias_gyro_rps = Vector3(-0.0915077, 0.0967160, -0.0624064) * (kPi / 180);
    x.bias_accel_mps2 = {-0.1548915, -0.1227769, 0.1192973};
    return x;
  }
  static ImuInput imu_row(std::size_t i) {
    const CsvTable& t = *imu_;
    const auto v = [&](const char* name) { return t.at(i, t.column(name)); };
    return {{v("gx"), v("gy"), v("gz")}, {v("ax"), v("ay"), v("az")}};
  }

  // Over every 0.05 s between truth rows from 65 s on (under way), the five IMU
  // rows that open at the first row's time (the simulator integrates forward).
  template <class Residual>
  static Residuals over_the_survey(Residual residual) {
    Residuals r;
    int n = 0;
    for (std::size_t k = 1300; k + 1 < truth_->rows(); ++k) {
      const Vector3 e = residual(truth_at(k), truth_at(k + 1), 5 * k);
      r.mean += e;
      r.rms += e.cwiseAbs2();
      ++n;
    }
    r.mean /= n;
    r.rms = (r.rms / n).cwiseSqrt();
    return r;
  }

  static inline CsvTable* imu_ = nullptr;
  static inline CsvTable* truth_ = nullptr;
};

TEST_F(IndependentStrapdown, TheVelocityRateIsTheTrueAccelerationToTheAccelerometersNoise) {
  // When the velocity rate of the navigation equations is averaged over each
  // 0.05 s and compared with the true velocity's change,
  const Residuals r = over_the_survey([](const NavState& x0, const NavState& x1, std::size_t i) {
    Vector3 v_dot = Vector3::Zero();
    for (std::size_t j = 0; j < 5; ++j) v_dot += state_rates(j < 3 ? x0 : x1, imu_row(i + j)).v_dot / 5;
    return Vector3(v_dot - (x1.v_ned_mps - x0.v_ned_mps) / 0.05);
  });
  // then the residual is the accelerometers' noise: white 8.3e-3 m/s² per row,
  // 3.7e-3 over five rows, and a mean within twice the 1e-3 m/s² Gauss–Markov
  // bias the README states (with the turn-on biases removed).
  for (int a = 0; a < 3; ++a) {
    EXPECT_LT(std::abs(r.mean(a)), 2e-3) << "axis " << a;
    EXPECT_NEAR(r.rms(a), 8.3e-3 / std::sqrt(5.0), 0.2 * 8.3e-3 / std::sqrt(5.0)) << "axis " << a;
  }
}

TEST_F(IndependentStrapdown, TheAttitudeRateIsTheTrueRotationToTheGyrosNoise) {
  // When the attitude is integrated over each 0.05 s from the true attitude and
  // compared with the true attitude at its end (body-frame residual rate),
  const Residuals r = over_the_survey([](const NavState& x0, const NavState& x1, std::size_t i) {
    NavState x = x0;
    for (std::size_t j = 0; j < 5; ++j)
      x.q_nb =
          (x.q_nb * quaternion_from_rotation_vector(state_rates(x, imu_row(i + j)).omega_nb_b * 0.01)).normalized();
    const Eigen::AngleAxisd aa(Eigen::Quaterniond(x1.q_nb.conjugate() * x.q_nb));
    return Vector3(aa.angle() * aa.axis() / 0.05);
  });
  // then the residual is the gyros' noise (1.16e-3 rad/s per row, 5.2e-4 over
  // five) with a mean within twice their 10 °/h Gauss–Markov bias (9.7e-5 rad/s);
  // the Earth's rate, which the rows include, is 7.3e-5 rad/s.
  for (int a = 0; a < 3; ++a) {
    EXPECT_LT(std::abs(r.mean(a)), 9.7e-5) << "axis " << a;
    EXPECT_NEAR(r.rms(a), 1.16e-3 / std::sqrt(5.0), 0.2 * 1.16e-3 / std::sqrt(5.0)) << "axis " << a;
  }
}

}  // namespace
}  // namespace sf::ins
