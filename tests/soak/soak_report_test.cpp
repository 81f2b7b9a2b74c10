// The soak's verdict rests on its slope fit: checked on lines with known slope
// and noise.

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "soak_report.hpp"

namespace sf::soak {
namespace {

std::vector<Sample> line(double mib_per_h, double noise_mib, int n, double step_s, unsigned seed) {
  std::mt19937 random(seed);
  std::normal_distribution<double> noise(0, noise_mib);
  std::vector<Sample> out;
  for (int i = 0; i < n; ++i) {
    Sample s;
    s.elapsed_s = i * step_s;
    s.rss_mib = 50 + mib_per_h * s.elapsed_s / 3600 + noise(random);
    out.push_back(s);
  }
  return out;
}

TEST(SoakSlope, AnExactLineGivesItsSlopeAndNoError) {
  const Slope s = slope_of(line(2.0, 0, 30, 5, 1), 0);
  EXPECT_NEAR(s.mib_per_h, 2.0, 1e-9);
  EXPECT_NEAR(s.standard_error_mib_per_h, 0, 1e-9);
  EXPECT_EQ(s.samples, 30u);
}

TEST(SoakSlope, SamplesBeforeTheWarmUpAreLeftOut) {
  auto samples = line(0, 0, 30, 5, 1);
  for (int i = 0; i < 6; ++i) samples[static_cast<std::size_t>(i)].rss_mib = 10 + i;  // start-up growth
  const Slope s = slope_of(samples, 30);
  EXPECT_EQ(s.samples, 24u);
  EXPECT_NEAR(s.mib_per_h, 0, 1e-9);
}

TEST(SoakSlope, TheStandardErrorIsTheSpreadOfTheSlopeOverNoisyRuns) {
  // 36 samples 5 s apart with 0.1 MiB of noise: the slope's standard error is
  // σ / sqrt(Σ (t − t̄)²) (hours). Over 2000 runs the slopes' spread must match
  // it, and each run's estimate of it must be right on average, within the
  // sampling error of 2000 draws (a few per cent).
  const double sigma = 0.1;
  double sxx = 0, mean_t = 17.5 * 5 / 3600.0;
  for (int i = 0; i < 36; ++i) sxx += std::pow(i * 5 / 3600.0 - mean_t, 2);
  const double expected = sigma / std::sqrt(sxx);
  double sum = 0, sum2 = 0, se = 0;
  const int runs = 2000;
  for (int r = 0; r < runs; ++r) {
    const Slope s = slope_of(line(1.0, sigma, 36, 5, static_cast<unsigned>(r)), 0);
    sum += s.mib_per_h, sum2 += s.mib_per_h * s.mib_per_h, se += s.standard_error_mib_per_h / runs;
  }
  const double mean = sum / runs, spread = std::sqrt(sum2 / runs - mean * mean);
  EXPECT_NEAR(mean, 1.0, 4 * expected / std::sqrt(runs));
  EXPECT_NEAR(spread / expected, 1.0, 0.05);
  EXPECT_NEAR(se / expected, 1.0, 0.05);
}

}  // namespace
}  // namespace sf::soak
