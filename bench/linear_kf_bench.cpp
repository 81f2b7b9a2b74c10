// Linear KF timings (Google Benchmark): one GPS step (predict to the fix, gate,
// Joseph update, as LinearKf::update_position does at 5 Hz), one velocity step, and
// the state the plugin publishes after each (state(): back to lat/lon/h).
// `scripts/bench` builds in Release and runs it.

#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "linear_kf.hpp"
#include "sf/geodesy.hpp"

namespace sf {
namespace {

constexpr TimeNs kStepNs = kNsPerSecond / 5;  // 5 Hz fixes
constexpr int kTrack = 1000;                  // fixes on a loop, replayed in turn

// A boat going round a 100 m circle in kTrack fixes (3.1 m/s: a bounded, closed
// track, so that an arbitrarily long benchmark never leaves the tangent plane's
// neighbourhood), with GPS-like noise from a fixed pattern.
struct Track {
  std::vector<Eigen::Vector3d> lla_deg;
  std::vector<Eigen::Vector3d> v_ned_mps;
};

Track circle() {
  const LocalTangentPlane plane(46.49, 6.62, 421.5);
  Track t;
  for (int i = 0; i < kTrack; ++i) {
    const double a = 2 * kPi * i / kTrack;
    const double speed = 2 * kPi * 100.0 / (kTrack * 0.2);
    const Eigen::Vector3d noise(std::sin(12.9898 * i), std::cos(78.233 * i), std::sin(37.719 * i));
    const Eigen::Vector3d ned(100 * std::cos(a), 100 * std::sin(a), 0.0);
    t.lla_deg.push_back(plane.lla_deg_from_ned(ned + 1.5 * noise));
    t.v_ned_mps.push_back(speed * Eigen::Vector3d(-std::sin(a), std::cos(a), 0) + 0.05 * noise);
  }
  return t;
}

const Eigen::Matrix3d kFixCov = Eigen::Vector3d(2.25, 2.25, 9.0).asDiagonal();
const Eigen::Matrix3d kVelocityCov = Eigen::Matrix3d::Identity() * 0.01;
const Eigen::Vector3d kLever(0, 0, -1.2);

LinearKf settled(const Track& track, TimeNs& t_ns, int& i) {
  LinearKf kf{LinearKfConfig{}};
  for (; i < 200; ++i, t_ns += kStepNs) {
    kf.update_position(t_ns, track.lla_deg[i], kFixCov, kLever);
    kf.update_velocity(t_ns, track.v_ned_mps[i], kVelocityCov, false);
  }
  return kf;
}

void BM_LinearKfPositionStep(benchmark::State& state) {
  const Track track = circle();
  TimeNs t_ns = 1'781'514'000 * kNsPerSecond;
  int i = 0;
  LinearKf kf = settled(track, t_ns, i);
  for (auto _ : state) {
    benchmark::DoNotOptimize(kf.update_position(t_ns, track.lla_deg[i % kTrack], kFixCov, kLever));
    t_ns += kStepNs;
    ++i;
  }
  state.counters["rejected"] = static_cast<double>(kf.rejected());
}
BENCHMARK(BM_LinearKfPositionStep);

void BM_LinearKfVelocityStep(benchmark::State& state) {
  const Track track = circle();
  TimeNs t_ns = 1'781'514'000 * kNsPerSecond;
  int i = 0;
  LinearKf kf = settled(track, t_ns, i);
  for (auto _ : state) {
    benchmark::DoNotOptimize(kf.update_velocity(t_ns, track.v_ned_mps[i % kTrack], kVelocityCov, false));
    t_ns += kStepNs;
    ++i;
  }
}
BENCHMARK(BM_LinearKfVelocityStep);

void BM_LinearKfState(benchmark::State& state) {
  const Track track = circle();
  TimeNs t_ns = 1'781'514'000 * kNsPerSecond;
  int i = 0;
  const LinearKf kf = settled(track, t_ns, i);
  for (auto _ : state) benchmark::DoNotOptimize(kf.state());
}
BENCHMARK(BM_LinearKfState);

}  // namespace
}  // namespace sf

BENCHMARK_MAIN();
