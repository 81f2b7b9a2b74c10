// The EKF against simulated truth: accuracy and statistical consistency (NEES).

#include <gtest/gtest.h>

#include <cstdio>

#include "scenario_runner.hpp"
#include "sf/chi_square.hpp"
#include "sf/geodesy.hpp"

namespace sf::ins {
namespace {

sim::ScenarioConfig scenario(std::uint64_t seed, double duration_s) {
  sim::ScenarioConfig c;
  c.seed = seed;
  c.start_ns = *utc_to_ns(2026, 6, 15, 9, 0, 0);
  c.path.duration_s = duration_s;
  return c;
}

TEST(GpsInsConsistency, MonteCarloNeesStaysInsideItsChiSquareBand) {
  // Given N seeded runs of a 5-minute survey with a noise model matching the filter's,
  constexpr int kRuns = 8;
  constexpr double kSettle = 60.0;               // alignment transients are not the steady state
  std::vector<std::vector<double>> nees(kRuns);  // per run, at 1 Hz
  double h_sq = 0, heading_sq = 0, raw_count = 0;
  for (int run = 0; run < kRuns; ++run) {
    const auto c = scenario(100 + run, 300);
    test::run_filter(c, test::matched_config(c), 1.0, [&](const test::StateError& e) {
      if (e.t_s < kSettle) return;
      nees[run].push_back(e.error.dot(e.cov.ldlt().solve(e.error)));
      h_sq += e.error.head<2>().squaredNorm();
      heading_sq += e.error(8) * e.error(8);
      raw_count += 1;
    });
  }
  const std::size_t steps = nees[0].size();
  ASSERT_GT(steps, 200u);
  // then the run-averaged NEES at each time lies in its two-sided 95 % interval
  // [χ²₀.₀₂₅(9N), χ²₀.₉₇₅(9N)]/N about 95 % of the time, and its overall mean is 9.
  const double lo = chi_square_quantile(0.025, 9 * kRuns) / kRuns;
  const double hi = chi_square_quantile(0.975, 9 * kRuns) / kRuns;
  int inside = 0;
  double total = 0;
  for (std::size_t k = 0; k < steps; ++k) {
    double mean = 0;
    for (int run = 0; run < kRuns; ++run) mean += nees[run].at(k) / kRuns;
    inside += mean >= lo && mean <= hi;
    total += mean;
  }
  const double fraction = static_cast<double>(inside) / steps, average = total / steps;
  std::printf(
      "NEES: %d runs, %zu steps: average %.2f (9 expected), %.1f %% inside [%.2f, %.2f]; "
      "horizontal RMS %.2f m, heading RMS %.2f°\n",
      kRuns, steps, average, 100 * fraction, lo, hi, std::sqrt(h_sq / raw_count),
      rad_to_deg(std::sqrt(heading_sq / raw_count)));
  EXPECT_GE(fraction, 0.90);  // the evaluation aim of the navigation issue
  EXPECT_GT(average, 9 * 0.8);
  EXPECT_LT(average, 9 * 1.2);
}

}  // namespace
}  // namespace sf::ins
