// The dense reference EKF (reference_ekf.hpp) timed on the same step and update
// as ekf_bench.cpp's BM_Propagate and BM_GpsPositionUpdate, so that scripts/bench
// can print the fast filter's speed-up. Linked into ekf_bench.

#include <benchmark/benchmark.h>

#include "measurement_models.hpp"
#include "reference_ekf.hpp"
#include "sf/geodesy.hpp"
#include "sf/mounting.hpp"

namespace sf::ins {
namespace {

// ekf_bench.cpp's settled_filter(), for the reference.
ReferenceEkf settled_reference() {
  NavState x;
  x.p_llh = {deg_to_rad(46.49), deg_to_rad(6.62), 421.5};
  x.v_ned_mps = {1.2, 1.6, 0.0};
  x.q_nb = Eigen::Quaterniond(dcm_from_rpy(0.02, -0.01, 0.9));
  ErrorMatrix P = ErrorMatrix::Identity() * 1e-4;
  P.block<3, 3>(kPos, kPos) *= 1e-12;
  ReferenceEkf kf;
  kf.initialise(x, P);
  return kf;
}

const ImuInput kInput{{0.01, -0.02, 0.2}, {0.1, 0.3, -9.79}};

void BM_ReferencePropagate(benchmark::State& state) {
  ReferenceEkf kf = settled_reference();
  const ImuNoise noise;
  for (auto _ : state) {
    kf.propagate(kInput, 0.01, noise);
    benchmark::DoNotOptimize(kf.P()(0, 0));
  }
}
BENCHMARK(BM_ReferencePropagate);

void BM_ReferenceGpsPositionUpdate(benchmark::State& state) {
  ReferenceEkf kf = settled_reference();
  const Vector3 lever(0, 0, -1.2);
  const Eigen::MatrixXd R = metres_to_llh(kf.x().p_llh) * Matrix3::Identity() * 6.25 * metres_to_llh(kf.x().p_llh);
  const ReferenceEkf start = kf;
  for (auto _ : state) {
    kf = start;  // as in BM_GpsPositionUpdate: same-size copy, no allocation
    const Linearised<3> h = gps_position(kf.x(), lever);
    const Eigen::VectorXd nu = kf.x().p_llh + Vector3(1e-7, -1e-7, 0.5) - h.predicted;
    benchmark::DoNotOptimize(kf.update(nu, h.H, R));
  }
}
BENCHMARK(BM_ReferenceGpsPositionUpdate);

}  // namespace
}  // namespace sf::ins
