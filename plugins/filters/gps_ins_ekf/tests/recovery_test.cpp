// Gating and recovery end to end: a filter whose model is too optimistic for
// its data (as on real data: a data sheet's noise, a vehicle that shakes more)
// with centimetre fixes. Without recovery it locks itself out: it rejects a fix
// its own error made unlikely, drifts further on the IMU, and rejects the next.

#include <gtest/gtest.h>

#include <cstdio>

#include "scenario_runner.hpp"
#include "sf/geodesy.hpp"

namespace sf::ins {
namespace {

struct Outcome {
  double rejected_share = 0, horizontal_rms_m = 0;
  std::uint64_t resets = 0, inflations = 0;
};

Outcome run(const GpsInsConfig& config, const sim::ScenarioConfig& c) {
  double sum_sq = 0;
  int n = 0;
  const GpsInsFilter f = test::run_filter(c, config, 10.0, [&](const test::StateError& e) {
    if (e.t_s < 60) return;
    sum_sq += e.error.head<2>().squaredNorm();
    ++n;
  });
  const auto& k = f.counters();
  Outcome o;
  o.rejected_share =
      static_cast<double>(k.rejected_position) / static_cast<double>(k.rejected_position + k.fused_position);
  o.horizontal_rms_m = std::sqrt(sum_sq / n);
  o.resets = k.gps_resets;
  o.inflations = k.gps_inflations;
  return o;
}

sim::ScenarioConfig rtk_survey() {
  sim::ScenarioConfig c = test::survey(400, 33);
  c.gps.uere_m = 0.03;  // σ ≈ 2 cm per horizontal axis at HDOP 1: RTK fixed
  return c;
}

GpsInsConfig overconfident(const sim::ScenarioConfig& c) {
  GpsInsConfig config = test::matched_config(c);
  // The IMU believed ten times quieter than it is.
  config.noise.gyro_noise_rps_rthz /= 10;
  config.noise.accel_noise_mps2_rthz /= 10;
  return config;
}

TEST(GpsInsRecovery, AnOverconfidentFilterWithCentimetreFixesKeepsTracking) {
  const auto c = rtk_survey();
  // Given the overconfident filter as it was before recovery existed (no noise
  // floor, no inflation, no noise adaptation, no lost-track test: only the
  // restart after 10 s of rejections),
  GpsInsConfig bare = overconfident(c);
  bare.floor_gps_position_m = bare.floor_gps_velocity_mps = bare.floor_heading_deg = 0;
  bare.gps_inflate_after_s = 1e6;
  bare.noise_max_scale = 1;
  bare.gps_lost_nis_ratio = 0;
  // and the same filter with the defaults,
  const GpsInsConfig defended = overconfident(c);
  // when both run the same centimetre survey,
  const Outcome before = run(bare, c), after = run(defended, c);
  std::printf(
      "without recovery: %.1f %% of fixes rejected, %.3f m RMS, %llu restarts; with it: %.1f %%, %.3f m, "
      "%llu restarts, %llu inflations\n",
      100 * before.rejected_share, before.horizontal_rms_m, static_cast<unsigned long long>(before.resets),
      100 * after.rejected_share, after.horizontal_rms_m, static_cast<unsigned long long>(after.resets),
      static_cast<unsigned long long>(after.inflations));
  // then the bare filter loses the fixes, and the defended one keeps them.
  EXPECT_GT(before.rejected_share, 0.05);
  EXPECT_LT(after.rejected_share, 0.01);
  EXPECT_LT(after.horizontal_rms_m, before.horizontal_rms_m);
}

}  // namespace
}  // namespace sf::ins
