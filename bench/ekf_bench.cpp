// EKF timings (Google Benchmark): one propagation step (covariance at every
// sample, and gathered over the filter's default interval), one GPS
// position update, one heading update. `scripts/bench` builds in Release and runs it.

#include <benchmark/benchmark.h>

#include "error_state_kf.hpp"
#include "gps_ins_config.hpp"
#include "measurement_models.hpp"
#include "sf/geodesy.hpp"
#include "sf/mounting.hpp"

namespace sf::ins {
namespace {

ErrorStateKf settled_filter() {
  NavState x;
  x.p_llh = {deg_to_rad(46.49), deg_to_rad(6.62), 421.5};
  x.v_ned_mps = {1.2, 1.6, 0.0};
  x.q_nb = Eigen::Quaterniond(dcm_from_rpy(0.02, -0.01, 0.9));
  ErrorMatrix P = ErrorMatrix::Identity() * 1e-4;
  P.block<3, 3>(kPos, kPos) *= 1e-12;
  ErrorStateKf kf;
  kf.initialise(x, P);
  return kf;
}

const ImuInput kInput{{0.01, -0.02, 0.2}, {0.1, 0.3, -9.79}};

void BM_Propagate(benchmark::State& state) {
  ErrorStateKf kf = settled_filter();
  const ImuNoise noise;
  for (auto _ : state) {
    kf.propagate(kInput, 0.01, noise);
    benchmark::DoNotOptimize(kf.P()(0, 0));
  }
}
BENCHMARK(BM_Propagate);

// What gps_ins_ekf does per IMU sample with its default covariance_interval_s
// (0.04 s at 100 Hz: the mean every sample, the covariance every fourth one).
void BM_PropagateGathered(benchmark::State& state) {
  ErrorStateKf kf = settled_filter();
  kf.set_covariance_interval(GpsInsConfig{}.covariance_interval_s);
  const ImuNoise noise;
  for (auto _ : state) {
    kf.propagate(kInput, 0.01, noise);
    benchmark::DoNotOptimize(kf.x().v_ned_mps(0));
  }
}
BENCHMARK(BM_PropagateGathered);

void BM_GpsPositionUpdate(benchmark::State& state) {
  ErrorStateKf kf = settled_filter();
  const Vector3 lever(0, 0, -1.2);
  const Matrix3 R = metres_to_llh(kf.x().p_llh) * Matrix3::Identity() * 6.25 * metres_to_llh(kf.x().p_llh);
  const ErrorStateKf start = kf;
  for (auto _ : state) {
    kf = start;  // the same prior each time: the update's cost, not a shrinking P's
    const Linearised<3> h = gps_position(kf.x(), lever);
    const Vector3 nu = kf.x().p_llh + Vector3(1e-7, -1e-7, 0.5) - h.predicted;
    benchmark::DoNotOptimize(kf.update<3>(nu, h.H, R, 0.0));
  }
}
BENCHMARK(BM_GpsPositionUpdate);

void BM_HeadingUpdate(benchmark::State& state) {
  ErrorStateKf kf = settled_filter();
  const ErrorStateKf start = kf;
  const Matrix3 C_bs = Matrix3::Identity();
  Eigen::Matrix<double, 1, 1> R;
  R(0) = deg_to_rad(0.5) * deg_to_rad(0.5);
  for (auto _ : state) {
    kf = start;
    const Linearised<1> h = heading(kf.x(), C_bs);
    Eigen::Matrix<double, 1, 1> nu;
    nu(0) = 0.003;
    benchmark::DoNotOptimize(kf.update<1>(nu, h.H, R, 0.0));
  }
}
BENCHMARK(BM_HeadingUpdate);

// The copy `kf = start` is part of the two update loops: measured alone here.
void BM_FilterCopy(benchmark::State& state) {
  const ErrorStateKf start = settled_filter();
  ErrorStateKf kf;
  for (auto _ : state) {
    kf = start;
    benchmark::DoNotOptimize(kf.P()(0, 0));
  }
}
BENCHMARK(BM_FilterCopy);

}  // namespace
}  // namespace sf::ins

BENCHMARK_MAIN();
