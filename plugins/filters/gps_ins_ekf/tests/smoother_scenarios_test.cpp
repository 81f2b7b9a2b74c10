// The smoother on twelve simulated surveys with a 60 s GPS outage: what it must do
// better than the forward filter (the middle of the outage, where the forward
// filter has dead-reckoned half a minute and the smoother has fixes half a
// minute away on both sides; the whole survey), and that its covariance still
// describes its errors.

#include <gtest/gtest.h>

#include <unistd.h>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>

#include "rts_smoother.hpp"
#include "scenario_runner.hpp"
#include "sf/chi_square.hpp"

namespace sf::ins {
namespace {

using Vector9 = Eigen::Matrix<double, 9, 1>;

constexpr double kOutageS = 60;

struct Scored {
  sim::TrueState truth;
  Vector9 forward_error;
  Eigen::Matrix2d forward_cov;  ///< horizontal
};

struct SeedResult {
  double forward_rms_m = 0, smoothed_rms_m = 0;
  double forward_mid_sq_m2 = 0, smoothed_mid_sq_m2 = 0;
  double forward_mid_var_m2 = 0, smoothed_mid_var_m2 = 0;  ///< the stated ones, summed
  int mid_count = 0;
  int nees_in_band = 0, nees_count = 0;
  SmootherStats stats;
  std::uint64_t fused_position = 0;
};

double nees(const Vector9& e, const Eigen::Matrix<double, 9, 9>& cov) { return e.dot(cov.ldlt().solve(e)); }

SeedResult run_seed(std::uint64_t seed) {
  const double outage_start_s = 120 + 17 * static_cast<double>(seed);
  auto c = test::survey(outage_start_s + 90, seed);
  c.gps_outage_start_s = outage_start_s;
  c.gps_outage_s = kOutageS;
  GpsInsConfig config = test::with_magnetometer(test::matched_config(c), c);
  const auto dir = std::filesystem::temp_directory_path() /
                   ("sf-smoother-scenario-" + std::to_string(::getpid()) + "-" + std::to_string(seed));
  std::filesystem::create_directories(dir);
  config.smoothing.record = (dir / "record").string();

  std::map<TimeNs, Scored> scored;
  GpsInsFilter filter = test::run_filter(c, config, 10.0, [&](const test::StateError& e) {
    scored[c.start_ns + seconds_to_ns(e.t_s)] = {e.truth, e.error, e.cov.topLeftCorner<2, 2>()};
  });
  filter.finish();

  SeedResult r;
  r.fused_position = filter.counters().fused_position;
  const double low = chi_square_quantile(0.025, 9), high = chi_square_quantile(0.975, 9);
  const double middle_s = outage_start_s + kOutageS / 2;
  double forward_sq = 0, smoothed_sq = 0;
  int count = 0;
  SmoothingRecordReader record(config.smoothing.record);
  r.stats = smooth_record(record, {}, [&](const SmoothedSample& s) {
    const auto it = scored.find(s.t_ns);
    if (it == scored.end()) return;
    const FusedState state = fused_state_of(s);
    const Vector9 e = test::state_error(state, it->second.truth);
    const double t_s = ns_to_seconds(s.t_ns - c.start_ns);
    forward_sq += it->second.forward_error.head<2>().squaredNorm();
    smoothed_sq += e.head<2>().squaredNorm();
    ++count;
    if (std::abs(t_s - middle_s) <= 1.0) {
      r.forward_mid_sq_m2 += it->second.forward_error.head<2>().squaredNorm();
      r.smoothed_mid_sq_m2 += e.head<2>().squaredNorm();
      r.forward_mid_var_m2 += it->second.forward_cov.trace();
      r.smoothed_mid_var_m2 += state.cov.topLeftCorner<2, 2>().trace();
      ++r.mid_count;
    }
    const double q = nees(e, state.cov);
    r.nees_in_band += q >= low && q <= high ? 1 : 0;
    ++r.nees_count;
  });
  std::filesystem::remove_all(dir);
  r.forward_rms_m = std::sqrt(forward_sq / count);
  r.smoothed_rms_m = std::sqrt(smoothed_sq / count);
  return r;
}

TEST(SmootherScenarios, TwelveSurveysWithASixtySecondOutage) {
  double forward_mid = 0, smoothed_mid = 0, forward_mid_var = 0, smoothed_mid_var = 0;
  int mid = 0, in_band = 0, nees_count = 0;
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    const SeedResult r = run_seed(seed);
    std::printf(
        "seed %llu: horizontal RMS %.2f m forward, %.2f m smoothed; mid-outage %.2f m forward, %.2f m smoothed; "
        "NEES in band %.1f %%; %lld epochs, %lld samples, %lld failing the forward/backward check\n",
        static_cast<unsigned long long>(seed), r.forward_rms_m, r.smoothed_rms_m,
        std::sqrt(r.forward_mid_sq_m2 / r.mid_count), std::sqrt(r.smoothed_mid_sq_m2 / r.mid_count),
        100.0 * r.nees_in_band / r.nees_count, static_cast<long long>(r.stats.epochs),
        static_cast<long long>(r.stats.samples), static_cast<long long>(r.stats.disagreeing_epochs));
    // Every survey: smoothed better than forward, one chain from the alignment
    // to the end, an epoch at least for each fix fused (a fix and its velocity
    // share one), every 10 Hz state found among the smoothed samples.
    EXPECT_LT(r.smoothed_rms_m, r.forward_rms_m) << "seed " << seed;
    EXPECT_EQ(r.stats.segments, 1) << "seed " << seed;
    EXPECT_GE(r.stats.epochs, static_cast<std::int64_t>(r.fused_position)) << "seed " << seed;
    EXPECT_EQ(r.stats.singular_priors, 0) << "seed " << seed;
    EXPECT_GE(r.mid_count, 20) << "seed " << seed;
    forward_mid += r.forward_mid_sq_m2;
    smoothed_mid += r.smoothed_mid_sq_m2;
    forward_mid_var += r.forward_mid_var_m2;
    smoothed_mid_var += r.smoothed_mid_var_m2;
    mid += r.mid_count;
    in_band += r.nees_in_band;
    nees_count += r.nees_count;
  }
  const double forward_mid_rms = std::sqrt(forward_mid / mid), smoothed_mid_rms = std::sqrt(smoothed_mid / mid);
  const double stated_ratio = std::sqrt(smoothed_mid_var / forward_mid_var);
  const double in_band_share = static_cast<double>(in_band) / nees_count;
  std::printf(
      "mid-outage horizontal RMS over 12 surveys: %.2f m forward, %.2f m smoothed (%.0f %%; the stated σ: %.0f %%); "
      "NEES in band %.1f %%\n",
      forward_mid_rms, smoothed_mid_rms, 100 * smoothed_mid_rms / forward_mid_rms, 100 * stated_ratio,
      100 * in_band_share);
  // The aim (issue 14): half the forward error in the middle of the outage.
  // What to expect: a velocity random walk's position error, pinned in
  // position and velocity at both ends, has at the middle 1/8 of the variance
  // of the same walk free from its start (q T³/192 against q T³/24: σ ratio
  // 0.35), and a tilt random walk's, integrated once more, less; the biases,
  // constant over a minute, are seen whole from the far end. The stated σ
  // ratio says what the model expects, free of the sampling noise of twelve
  // errors: both must be under one half.
  EXPECT_LT(stated_ratio, 0.5);
  EXPECT_LT(smoothed_mid_rms, 0.5 * forward_mid_rms);
  // A consistent estimate: the 9-dof NEES inside its two-sided 95 % band for
  // 95 % of the states; the aim is 90 %.
  EXPECT_GE(in_band_share, 0.90);
}

}  // namespace
}  // namespace sf::ins
