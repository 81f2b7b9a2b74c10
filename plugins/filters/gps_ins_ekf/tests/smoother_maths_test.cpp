// The smoother's maths against what it must equal: the backward recursion
// against the batch least-squares solution of a linear system (the smoothed
// estimate of every epoch given all measurements, and its covariance), the
// transition the filter records against central differences of its own
// propagation, and the record's files against what was written.

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <vector>

#include "error_state_kf.hpp"
#include "navigation_equations.hpp"
#include "rts_smoother.hpp"
#include "sf/geodesy.hpp"

namespace sf::ins {
namespace {

constexpr int n = kErrorStates;
using DynamicMatrix = Eigen::MatrixXd;

class TempBase {
 public:
  explicit TempBase(const std::string& name)
      : dir_(std::filesystem::temp_directory_path() / ("sf-smoother-" + name + "-" + std::to_string(::getpid()))) {
    std::filesystem::create_directories(dir_);
  }
  ~TempBase() { std::filesystem::remove_all(dir_); }
  std::filesystem::path base() const { return dir_ / "record"; }

 private:
  std::filesystem::path dir_;
};

// A linear Gauss–Markov system shaped as the filter's error state: Φ differs
// from the identity in its top nine rows only, every state has process noise
// and each epoch measures three random combinations of them.
struct LinearSystem {
  std::vector<ErrorMatrix> phi, Q;
  std::vector<Eigen::Matrix<double, 3, n>> H;
  std::vector<Eigen::Vector3d> z;
  ErrorMatrix P0;
  Eigen::Matrix3d R = 0.05 * Eigen::Matrix3d::Identity();
};

LinearSystem random_system(int epochs) {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> g;
  const auto random = [&](int rows, int cols) {
    DynamicMatrix m(rows, cols);
    for (int i = 0; i < rows; ++i)
      for (int j = 0; j < cols; ++j) m(i, j) = g(rng);
    return m;
  };
  LinearSystem s;
  const DynamicMatrix A = random(n, n);
  s.P0 = A * A.transpose() / n + ErrorMatrix::Identity();
  for (int k = 0; k < epochs; ++k) {
    ErrorMatrix phi = ErrorMatrix::Identity();
    phi.topRows<9>() += 0.1 * random(9, n);
    const DynamicMatrix B = random(n, n);
    s.phi.push_back(phi);
    s.Q.push_back(0.01 * B * B.transpose() / n + 1e-3 * ErrorMatrix::Identity());
    s.H.push_back(random(3, n));
    s.z.push_back(random(3, 1));
  }
  return s;
}

// The Kalman filter over the system, each epoch written as the GPS/INS filter
// writes it (x_post is not used by the recursion: the filtered means are
// returned instead), with one sample at each epoch's time.
std::vector<ErrorVector> filter_and_record(const LinearSystem& s, const std::filesystem::path& base) {
  SmoothingRecordWriter writer(base);
  std::vector<ErrorVector> filtered;
  ErrorVector x = ErrorVector::Zero();
  ErrorMatrix P = s.P0;
  for (std::size_t k = 0; k < s.z.size(); ++k) {
    SmoothingEpoch e;
    e.t_ns = static_cast<TimeNs>(k + 1) * kNsPerSecond;
    e.segment_start = k == 0;
    if (k > 0) {
      x = s.phi[k] * x;
      P = s.phi[k] * P * s.phi[k].transpose() + s.Q[k];
    }
    e.phi = s.phi[k].topRows<9>();
    e.P_prior = P;
    const Eigen::Matrix3d S = s.H[k] * P * s.H[k].transpose() + s.R;
    const Eigen::Matrix<double, n, 3> K = P * s.H[k].transpose() * S.inverse();
    e.dx = K * (s.z[k] - s.H[k] * x);
    x += e.dx;
    P = (ErrorMatrix::Identity() - K * s.H[k]) * P;
    P = (0.5 * (P + P.transpose())).eval();
    e.P_post = P;
    writer.write(e);
    writer.write(SmoothingSample{e.t_ns, static_cast<std::int64_t>(k), NavState{}});
    filtered.push_back(x);
  }
  writer.flush();
  return filtered;
}

TEST(RtsSmoother, EqualsTheBatchLeastSquaresSolutionOfALinearSystem) {
  // Given 25 epochs of a 21-state linear system,
  const int epochs = 25;
  const LinearSystem s = random_system(epochs);
  TempBase tmp("batch");
  const std::vector<ErrorVector> filtered = filter_and_record(s, tmp.base());

  // the batch solution minimises the prior, dynamics and measurement terms over
  // all epochs at once: its information matrix Λ and vector η.
  const int N = n * epochs;
  DynamicMatrix Lambda = DynamicMatrix::Zero(N, N);
  Eigen::VectorXd eta = Eigen::VectorXd::Zero(N);
  Lambda.block<n, n>(0, 0) += s.P0.inverse();
  for (int k = 0; k < epochs; ++k) {
    const Eigen::Matrix3d R_inv = s.R.inverse();
    Lambda.block<n, n>(n * k, n * k) += s.H[k].transpose() * R_inv * s.H[k];
    eta.segment<n>(n * k) += s.H[k].transpose() * R_inv * s.z[k];
    if (k == 0) continue;
    // x_k − Φ_k x_{k−1} ~ N(0, Q_k)
    const ErrorMatrix Qi = s.Q[k].inverse();
    const ErrorMatrix& F = s.phi[k];
    Lambda.block<n, n>(n * k, n * k) += Qi;
    Lambda.block<n, n>(n * (k - 1), n * (k - 1)) += F.transpose() * Qi * F;
    Lambda.block<n, n>(n * k, n * (k - 1)) -= Qi * F;
    Lambda.block<n, n>(n * (k - 1), n * k) -= F.transpose() * Qi;
  }
  const Eigen::LLT<DynamicMatrix> batch(Lambda);
  ASSERT_EQ(batch.info(), Eigen::Success);
  const Eigen::VectorXd x_batch = batch.solve(eta);
  const DynamicMatrix cov_batch = batch.solve(DynamicMatrix::Identity(N, N));

  // then the smoother, from the record, gives each epoch's batch estimate and
  // covariance: filtered + Δ, and P^s. The two are the same algebra in another
  // order, so they agree to rounding (the states are O(1), Λ's condition
  // number about 1e4: 1e-9 leaves room for both).
  ins::SmoothingRecordReader record(tmp.base());
  int k = 0;
  const SmootherStats stats = smooth_record(record, {}, [&](const SmoothedSample& sample) {
    const ErrorVector smoothed = filtered[k] + sample.correction;
    EXPECT_LT((smoothed - x_batch.segment<n>(n * k)).cwiseAbs().maxCoeff(), 1e-9) << "epoch " << k;
    const Matrix9 expected = cov_batch.block<9, 9>(n * k, n * k);
    EXPECT_LT((sample.P9 - expected).cwiseAbs().maxCoeff(), 1e-9) << "epoch " << k;
    ++k;
  });
  EXPECT_EQ(k, epochs);
  EXPECT_EQ(stats.epochs, epochs);
  EXPECT_EQ(stats.segments, 1);
  EXPECT_EQ(stats.singular_priors, 0);
  // The last epoch is the filter's own: nothing comes after it.
  // And the smoothing did something: the first epoch moved.
  EXPECT_GT((x_batch.segment<n>(0) - filtered[0]).norm(), 0.1);
}

TEST(RtsSmoother, ARestartCutsTheChain) {
  // Given the same system recorded with a new segment from epoch 10, the epochs
  // before it are smoothed only by the measurements before it: epoch 9 is the
  // last of its segment and keeps its filtered estimate.
  const LinearSystem s = random_system(20);
  TempBase tmp("restart");
  {
    SmoothingRecordWriter writer(tmp.base());
    for (int k = 0; k < 20; ++k) {
      SmoothingEpoch e;
      e.t_ns = (k + 1) * kNsPerSecond;
      e.segment_start = k == 0 || k == 10;
      e.P_prior = e.P_post = s.P0;
      e.dx = ErrorVector::Constant(0.1);
      e.phi = s.phi[k].topRows<9>();
      writer.write(e);
      writer.write(SmoothingSample{e.t_ns, k, NavState{}});
    }
  }
  ins::SmoothingRecordReader record(tmp.base());
  int k = 0;
  const SmootherStats stats = smooth_record(record, {}, [&](const SmoothedSample& sample) {
    if (k == 9 || k == 19) {
      EXPECT_EQ(sample.correction.norm(), 0.0) << k;
    }
    if (k == 8) {
      EXPECT_GT(sample.correction.norm(), 0.0);
    }
    ++k;
  });
  EXPECT_EQ(stats.segments, 2);
}

// Records nothing: only switches the transition's product on.
class NoObserver : public UpdateObserver {
 public:
  void before_update(ErrorStateKf&) override {}
  void after_update(const ErrorVector&) override {}
  void before_propagation(const ErrorStateKf&) override {}
};

NavState moving_state() {
  NavState x;
  x.p_llh = {deg_to_rad(46.4), deg_to_rad(6.6), 380.0};
  x.q_nb = Eigen::Quaterniond(Eigen::AngleAxisd(0.7, Vector3::UnitZ()) * Eigen::AngleAxisd(0.05, Vector3::UnitX()));
  x.v_ned_mps = {2.0, 1.2, 0.1};
  x.bias_gyro_rps = {1e-3, -2e-3, 5e-4};
  x.bias_accel_mps2 = {0.05, -0.03, 0.02};
  x.scale_gyro = {0.01, -0.005, 0.002};
  x.scale_accel = {-0.004, 0.006, 0.003};
  return x;
}

// One second of a boat turning at 0.3 rad/s while accelerating.
constexpr int kSamples = 100;
constexpr double kDt = 0.01;
const ImuInput kTurning{{0.02, -0.01, 0.3}, {0.5, 0.6, -9.7}};

NavState propagated(const NavState& x0) {
  ErrorStateKf kf;
  kf.initialise(x0, ErrorMatrix::Identity());
  for (int i = 0; i < kSamples; ++i) kf.propagate(kTurning, kDt, ImuNoise{});
  return kf.x();
}

// Φ's column j against (x(T; x0 ⊕ εe_j) ⊖ x(T; x0 ⊕ −εe_j)) / 2ε, relative to
// the column's size.
double worst_column_error(double covariance_interval_s) {
  const NavState x0 = moving_state();
  ErrorStateKf kf;
  kf.set_covariance_interval(covariance_interval_s);
  kf.initialise(x0, ErrorMatrix::Identity());
  NoObserver observer;
  kf.set_observer(&observer);
  for (int i = 0; i < kSamples; ++i) kf.propagate(kTurning, kDt, ImuNoise{});
  ErrorMatrix phi = ErrorMatrix::Identity();
  phi.topRows<9>() = kf.take_transition();

  const NavState reference = propagated(x0);
  // Steps: 1e-4 rad of attitude, ~1 m of position, 1e-2 m/s; biases and scale
  // factors at about their own size.
  const ErrorVector step = (ErrorVector() << 1e-4, 1e-4, 1e-4, 1.6e-7, 1.6e-7, 1.0, 1e-2, 1e-2, 1e-2, 1e-4, 1e-4, 1e-4,
                            1e-2, 1e-2, 1e-2, 1e-3, 1e-3, 1e-3, 1e-3, 1e-3, 1e-3)
                               .finished();
  double worst = 0;
  for (int j = 0; j < n; ++j) {
    ErrorVector e = ErrorVector::Zero();
    e[j] = step[j];
    const ErrorVector plus = state_difference(propagated(apply_error(x0, e)), reference);
    const ErrorVector minus = state_difference(propagated(apply_error(x0, -e)), reference);
    const ErrorVector numeric = (plus - minus) / (2 * step[j]);
    // Compared in units of each row's own step, so that radians of latitude
    // and metres of height weigh alike.
    const ErrorVector scaled_numeric = numeric.cwiseQuotient(step) * step[j];
    const ErrorVector scaled_phi = phi.col(j).cwiseQuotient(step) * step[j];
    worst = std::max(worst, (scaled_phi - scaled_numeric).norm() / scaled_numeric.norm());
  }
  return worst;
}

TEST(RtsSmoother, TheRecordedTransitionIsTheDerivativeOfThePropagation) {
  // Φ = Π (I + F dt + ½(F dt)²) takes F at each covariance step's first state
  // and mean input, where the mean is integrated at every sample. Over a step
  // of τ the body turns ωτ (0.3 rad/s here), so F's attitude-dependent blocks
  // move by about ½ωτ within it: the bound on the product's relative error,
  // 1.5e-3 at every sample (10 ms) and 6e-3 gathered over 40 ms. A product taken
  // in the wrong order, or a step left out, is off by far more.
  EXPECT_LT(worst_column_error(0.0), 1.5e-3);
  EXPECT_LT(worst_column_error(0.04), 6e-3);
}

TEST(SmoothingRecord, ReadsBackWhatWasWrittenAndWhatACutLeavesWhole) {
  TempBase tmp("roundtrip");
  SmoothingEpoch e;
  e.t_ns = 123456789;
  e.segment_start = true;
  e.x_post = moving_state();
  e.dx = ErrorVector::LinSpaced(n, -1, 1);
  const LinearSystem s = random_system(1);
  e.P_prior = s.P0;
  e.P_post = 0.5 * s.P0;
  e.phi = s.phi[0].topRows<9>();
  {
    SmoothingRecordWriter writer(tmp.base());
    writer.write(e);
    writer.write(SmoothingSample{42, 0, moving_state()});
  }
  {
    SmoothingRecordReader reader(tmp.base());
    ASSERT_EQ(reader.epochs(), 1);
    const SmoothingEpoch& back = reader.epoch(0);
    EXPECT_EQ(back.t_ns, e.t_ns);
    EXPECT_TRUE(back.segment_start);
    EXPECT_EQ(back.dx, e.dx);
    EXPECT_EQ(back.P_prior, e.P_prior);
    EXPECT_EQ(back.P_post, e.P_post);
    EXPECT_EQ(back.phi, e.phi);
    EXPECT_EQ(back.x_post.p_llh, e.x_post.p_llh);
    EXPECT_EQ(back.x_post.q_nb.coeffs(), e.x_post.q_nb.coeffs());
    EXPECT_EQ(back.x_post.scale_accel, e.x_post.scale_accel);
    SmoothingSample sample;
    ASSERT_TRUE(reader.next_sample(sample));
    EXPECT_EQ(sample.t_ns, 42);
    EXPECT_EQ(sample.x.v_ned_mps, moving_state().v_ned_mps);
    EXPECT_FALSE(reader.next_sample(sample));
  }
  // A record cut short (a power cut, a full disk): the whole records before
  // the cut are read, and the part left out is named with its byte offset.
  {
    SmoothingRecordWriter writer(tmp.base());
    writer.write(e);
    writer.write(e);
  }
  const auto epochs = epochs_path(tmp.base());
  std::filesystem::resize_file(epochs, std::filesystem::file_size(epochs) - 100);
  SmoothingRecordReader reader(tmp.base());
  EXPECT_EQ(reader.epochs(), 1);
  EXPECT_EQ(reader.epoch(0).P_post, e.P_post);
  ASSERT_EQ(reader.truncations().size(), 1u);
  const std::string cut = reader.truncations().front();
  const std::size_t record_bytes = (std::filesystem::file_size(epochs) - 8 + 100) / 2;
  EXPECT_NE(cut.find("cut short: " + std::to_string(record_bytes - 100) + " bytes"), std::string::npos) << cut;
  EXPECT_NE(cut.find("byte offset " + std::to_string(8 + record_bytes)), std::string::npos) << cut;
}

}  // namespace
}  // namespace sf::ins
