// Every analytic Jacobian of the GPS/INS EKF against central differences of the
// nonlinear model, block by block, at random states (docs/gps_ins_ekf.md, "How it
// is checked": relative error < 1e-6 per block).

#include <gtest/gtest.h>

#include <limits>
#include <random>

#include "measurement_models.hpp"
#include "navigation_equations.hpp"
#include "sf/geodesy.hpp"
#include "sf/mounting.hpp"

namespace sf::ins {
namespace {

struct RandomStates {
  std::mt19937_64 rng{42};
  std::uniform_real_distribution<double> u{-1.0, 1.0};

  NavState state() {
    NavState x;
    x.q_nb = Eigen::Quaterniond(u(rng), u(rng), u(rng), u(rng)).normalized();
    x.p_llh = {deg_to_rad(70.0 * u(rng)), kPi * u(rng), 1500.0 + 1500.0 * u(rng)};
    x.v_ned_mps = {20 * u(rng), 20 * u(rng), 5 * u(rng)};
    x.bias_gyro_rps = 0.01 * Vector3(u(rng), u(rng), u(rng));
    x.bias_accel_mps2 = 0.1 * Vector3(u(rng), u(rng), u(rng));
    x.scale_gyro = 0.01 * Vector3(u(rng), u(rng), u(rng));
    x.scale_accel = 0.01 * Vector3(u(rng), u(rng), u(rng));
    return x;
  }
  ImuInput input() {
    return {0.5 * Vector3(u(rng), u(rng), u(rng)), Vector3(2 * u(rng), 2 * u(rng), -9.8 + 2 * u(rng))};
  }
};

// The step used for each error component: big enough that rounding is negligible
// against the derivative, small enough that the model's curvature is too.
double step(int j) {
  if (j < kPos) return 1e-5;      // attitude, rad
  if (j < kPos + 2) return 1e-6;  // latitude, longitude, rad (≈ 6 m)
  if (j == kPos + 2) return 1.0;  // height, m
  if (j < kBg) return 1e-3;       // velocity, m/s
  return 1e-6;                    // biases, scale factors
}

// d/dt of the error Δx = x ⊖ x̂ when the true state is x = x̂ ⊕ Δx, both driven by u.
// Attitude: with C_nb = Ĉ_nb Exp([δα×]), δα̇ = J_r⁻¹(δα)(ω_B/N − Exp(δα)ᵀ ω̂_B/N),
// J_r⁻¹ ≈ I + ½[δα×] (its next term is second order and cancels in central differences).
ErrorVector error_rate(const NavState& x_hat, const ImuInput& u, const ErrorVector& dx) {
  const NavState x = apply_error(x_hat, dx);
  const StateRates r = state_rates(x, u), r_hat = state_rates(x_hat, u);
  ErrorVector rate = ErrorVector::Zero();
  const Vector3 a = dx.segment<3>(kAtt);
  const Matrix3 E = (x_hat.q_nb.conjugate() * x.q_nb).toRotationMatrix();
  rate.segment<3>(kAtt) = (Matrix3::Identity() + 0.5 * skew(a)) * (r.omega_nb_b - E.transpose() * r_hat.omega_nb_b);
  rate.segment<3>(kPos) = r.p_dot - r_hat.p_dot;
  rate.segment<3>(kVel) = r.v_dot - r_hat.v_dot;
  return rate;
}

void expect_blocks_match(const Eigen::MatrixXd& analytic, const Eigen::MatrixXd& numeric,
                         const std::vector<int>& row_blocks, const std::string& what) {
  for (std::size_t bi = 0; bi + 1 < row_blocks.size(); ++bi) {
    for (int bj = 0; bj < 7; ++bj) {
      const int r0 = row_blocks[bi], rn = row_blocks[bi + 1] - r0;
      const Eigen::MatrixXd a = analytic.block(r0, 3 * bj, rn, 3), n = numeric.block(r0, 3 * bj, rn, 3);
      const double scale = n.cwiseAbs().maxCoeff();
      const double error = (a - n).cwiseAbs().maxCoeff();
      if (scale > 1e-12) {
        EXPECT_LT(error / scale, 1e-6) << what << " block (" << bi << "," << bj << ")\nanalytic\n"
                                       << a << "\nnumeric\n"
                                       << n;
      } else {
        EXPECT_LT(error, 1e-12) << what << " block (" << bi << "," << bj << ") should be zero\n" << a;
      }
    }
  }
}

TEST(GpsInsJacobians, FMatchesCentralDifferencesOfTheNavigationEquations) {
  RandomStates random;
  for (int trial = 0; trial < 20; ++trial) {
    const NavState x = random.state();
    const ImuInput u = random.input();
    ErrorMatrix F;
    Eigen::Matrix<double, kErrorStates, kNoiseStates> G;
    error_dynamics(x, u, F, G);
    ErrorMatrix numeric;
    for (int j = 0; j < kErrorStates; ++j) {
      ErrorVector d = ErrorVector::Zero();
      d(j) = step(j);
      numeric.col(j) = (error_rate(x, u, d) - error_rate(x, u, -d)) / (2 * step(j));
    }
    expect_blocks_match(F, numeric, {0, 3, 6, 9, 21}, "F trial " + std::to_string(trial));
  }
}

TEST(GpsInsJacobians, GMatchesTheEffectOfSensorNoiseOnTheErrorRate) {
  // η_gv and η_av enter like an error of the measured rate and force of the true
  // system: ω̃ = … + η. The bias-walk columns (identity on β̇) are checked exactly.
  RandomStates random;
  for (int trial = 0; trial < 10; ++trial) {
    const NavState x = random.state();
    const ImuInput u = random.input();
    ErrorMatrix F;
    Eigen::Matrix<double, kErrorStates, kNoiseStates> G;
    error_dynamics(x, u, F, G);
    for (int j = 0; j < 3; ++j) {
      for (bool gyro : {true, false}) {
        const double h = 1e-5;
        ImuInput up = u, um = u;
        (gyro ? up.omega_b_rps : up.f_b_mps2)(j) -= h;  // the true input is ω̃ − η
        (gyro ? um.omega_b_rps : um.f_b_mps2)(j) += h;
        const StateRates rp = state_rates(x, up), rm = state_rates(x, um);
        Eigen::Matrix<double, 9, 1> numeric;
        numeric << (rp.omega_nb_b - rm.omega_nb_b) / (2 * h), (rp.p_dot - rm.p_dot) / (2 * h),
            (rp.v_dot - rm.v_dot) / (2 * h);
        const Eigen::Matrix<double, 9, 1> analytic = G.col(gyro ? j : 6 + j).head<9>();
        EXPECT_LT((analytic - numeric).cwiseAbs().maxCoeff(), 1e-8) << (gyro ? "gyro " : "accel ") << j;
      }
    }
    EXPECT_TRUE((G.block<3, 3>(kBg, 3) == Matrix3::Identity()));
    EXPECT_TRUE((G.block<3, 3>(kBa, 9) == Matrix3::Identity()));
  }
}

// Measurements are large (a velocity of 20 m/s) next to their position derivatives
// (1e-4 of it per radian, through the Earth's rate): rounding in the difference
// quotient needs a longer step in position, which their smoothness allows.
double measurement_step(int j) {
  if (j == kPos || j == kPos + 1) return 1e-4;  // ≈ 600 m
  if (j == kPos + 2) return 10.0;
  return step(j);
}

template <int M, class Model>
void check_measurement(const std::string& name, Model h) {
  RandomStates random;
  for (int trial = 0; trial < 20; ++trial) {
    const NavState x = random.state();
    const Linearised<M> lin = h(x);
    Eigen::Matrix<double, M, kErrorStates> numeric;
    for (int j = 0; j < kErrorStates; ++j) {
      ErrorVector d = ErrorVector::Zero();
      d(j) = measurement_step(j);
      Eigen::Matrix<double, M, 1> diff = h(apply_error(x, d)).predicted - h(apply_error(x, -d)).predicted;
      if constexpr (M == 1) diff(0) = std::remainder(diff(0), 2 * kPi);
      numeric.col(j) = diff / (2 * measurement_step(j));
    }
    std::vector<int> rows{0, M};
    expect_blocks_match(lin.H, numeric, rows, name + " trial " + std::to_string(trial));
  }
}

TEST(GpsInsJacobians, GpsPositionWithLeverArm) {
  check_measurement<3>("gps position", [](const NavState& x) { return gps_position(x, {1.5, -0.4, -1.2}); });
}

TEST(GpsInsJacobians, GpsVelocityWithLeverArm) {
  const Vector3 omega(0.2, -0.1, 0.3);
  check_measurement<3>("gps velocity", [&](const NavState& x) { return gps_velocity(x, omega, {1.5, -0.4, -1.2}); });
}

TEST(GpsInsJacobians, HeadingOfAMountedCompass) {
  const Matrix3 C_bs = dcm_from_rpy(deg_to_rad(2), deg_to_rad(-3), deg_to_rad(90));
  check_measurement<1>("heading", [&](const NavState& x) { return heading(x, C_bs); });
}

TEST(GpsInsJacobians, WaterVelocityInACurrent) {
  check_measurement<2>("water velocity", [](const NavState& x) { return water_velocity(x, {0.3, -0.5, 0.0}); });
}

TEST(GpsInsJacobians, SurfaceMotionInACurrent) {
  check_measurement<3>("surface motion", [](const NavState& x) { return surface_motion(x, {0.1, -0.15, 0.0}); });
}

TEST(GpsInsJacobians, MagneticField) {
  const Vector3 m_n = earth_field_ned(deg_to_rad(2.5), deg_to_rad(63), 0.47);
  check_measurement<3>("magnetometer", [&](const NavState& x) { return magnetic_field(x, m_n); });
}

// The published covariance by blocks against the dense J P₉ Jᵀ it stands for
// (J = T⁻¹ on δp, I on δv, C_nb on δα), to the rounding of the dense product
// (Higham's γ: a few units of 2⁻⁵³ times |J| |P| |J|ᵀ), and exactly symmetric.
TEST(GpsInsJacobians, ThePublishedCovarianceIsJPJtransposed) {
  RandomStates random;
  for (int trial = 0; trial < 20; ++trial) {
    const NavState x = random.state();
    ErrorMatrix A;
    for (int i = 0; i < kErrorStates; ++i)
      for (int j = 0; j < kErrorStates; ++j) A(i, j) = random.u(random.rng);
    // Scaled as a real P: radians² of latitude are (1e-7)² of the metres².
    const ErrorVector scale = (ErrorVector() << 1e-2, 1e-2, 1e-2, 1e-7, 1e-7, 1.0, Vector3::Constant(0.1),
                               ErrorVector::Constant(1e-3).tail<12>())
                                  .finished();
    const ErrorMatrix P = scale.asDiagonal() * (A * A.transpose()) * scale.asDiagonal();
    Eigen::Matrix<double, 9, 9> J = Eigen::Matrix<double, 9, 9>::Zero();
    J.block<3, 3>(0, 3) = metres_to_llh(x.p_llh).inverse();
    J.block<3, 3>(3, 6).setIdentity();
    J.block<3, 3>(6, 0) = x.C_nb();
    const Eigen::Matrix<double, 9, 9> dense = J * P.topLeftCorner<9, 9>() * J.transpose();
    const Eigen::Matrix<double, 9, 9> bound = 32 * std::numeric_limits<double>::epsilon() * J.cwiseAbs() *
                                              P.topLeftCorner<9, 9>().cwiseAbs() * J.cwiseAbs().transpose();
    const Eigen::Matrix<double, 9, 9> cov = navigation_covariance(x, P);
    EXPECT_TRUE(((cov - dense).cwiseAbs().array() <= bound.array()).all()) << "trial " << trial;
    EXPECT_EQ(cov, cov.transpose());
  }
}

}  // namespace
}  // namespace sf::ins
