#include "calibrate/allan_deviation.hpp"

#include <cmath>
#include <stdexcept>

namespace sf::calibrate {

std::vector<AllanPoint> overlapping_allan_deviation(const std::vector<double>& rate, double dt_s, int per_decade) {
  if (!(dt_s > 0)) throw std::invalid_argument("Allan deviation: the sample interval must be positive");
  const std::size_t n = rate.size();
  std::vector<AllanPoint> out;
  if (n < 9) return out;
  // θ_k = Σ_{i<k} r_i dt: the integrated rate, so that a cluster's mean over m
  // samples is (θ_{k+m} − θ_k) / (m dt). Summed in long double: over millions of
  // samples a double's rounding would reach the short clusters' differences.
  std::vector<long double> theta(n + 1, 0.0L);
  for (std::size_t i = 0; i < n; ++i) theta[i + 1] = theta[i] + static_cast<long double>(rate[i]) * dt_s;
  const std::size_t largest = n / 9;
  std::size_t previous = 0;
  for (int step = 0;; ++step) {
    const auto m = static_cast<std::size_t>(std::floor(std::pow(10.0, static_cast<double>(step) / per_decade)));
    if (m > largest) break;
    if (m == previous) continue;
    previous = m;
    // σ²(τ) = Σ (θ_{k+2m} − 2θ_{k+m} + θ_k)² / (2 τ² (N − 2m + 1)), τ = m dt,
    // over every start k (overlapping clusters).
    long double sum = 0.0L;
    const std::size_t terms = n + 1 - 2 * m;
    for (std::size_t k = 0; k < terms; ++k) {
      const long double d = theta[k + 2 * m] - 2.0L * theta[k + m] + theta[k];
      sum += d * d;
    }
    const double tau = static_cast<double>(m) * dt_s;
    const double variance = static_cast<double>(sum / (2.0L * static_cast<long double>(terms))) / (tau * tau);
    out.push_back({tau, std::sqrt(variance), static_cast<double>(n) / static_cast<double>(m) - 1.0});
  }
  return out;
}

}  // namespace sf::calibrate
