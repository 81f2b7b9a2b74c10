#include "sf/fused_state.hpp"

#include <algorithm>
#include <array>

#include "sf/geodesy.hpp"

namespace sf {

namespace {

// Gauss–Legendre nodes and weights on [−1, 1], by Newton's method on P_n.
template <int N>
struct GaussLegendre {
  double x[N], w[N];
  GaussLegendre() {
    for (int i = 0; i < N; ++i) {
      double z = std::cos(kPi * (i + 0.75) / (N + 0.5)), dp = 0;
      for (int iter = 0; iter < 100; ++iter) {
        double p0 = 1, p1 = 0;
        for (int k = 1; k <= N; ++k) {
          const double p2 = p1;
          p1 = p0;
          p0 = ((2.0 * k - 1) * z * p1 - (k - 1.0) * p2) / k;
        }
        dp = N * (z * p0 - p1) / (z * z - 1);
        const double dz = p0 / dp;
        z -= dz;
        if (std::abs(dz) < 1e-15) break;
      }
      x[i] = z;
      w[i] = 2.0 / ((1 - z * z) * dp * dp);
    }
  }
};

// P(|x| ≤ r) for x ~ N(0, diag(s1², s2²)), s1 ≥ s2 > 0. Conditioning on the
// major-axis coordinate z leaves a 1-D integral of erf; the substitution
// z = (r/s1) sin u removes the square-root end points, so Gauss–Legendre
// converges fast even for very flat ellipses.
double probability_within(double r, double s1, double s2) {
  static const GaussLegendre<24> gl;
  const double half = 0.5 * kPi;
  double sum = 0;
  for (int i = 0; i < 24; ++i) {
    const double u = half * gl.x[i];
    const double c = std::cos(u);
    const double z = r / s1 * std::sin(u);
    sum += gl.w[i] * std::erf(r * c / (std::sqrt(2.0) * s2)) * std::exp(-0.5 * z * z) * c;
  }
  return sum * half * (r / s1) / std::sqrt(2.0 * kPi);
}

// The 95 % radius over the major-axis σ, as a function of the axis ratio
// s2/s1 in [0, 1]: solved exactly (regula falsi, Illinois variant, on the CDF
// above) at 257 ratios once, then interpolated — a smooth, monotone curve from
// 1.95996 (a flat ellipse) to 2.44775 (a circle), which the cubic through four
// neighbouring points follows to about 1e-10.
double radius_over_major_sigma(double ratio) {
  auto solve = [](double q) {
    const double s1 = 1.0, s2 = std::max(q, 1e-9);
    double lo = 1.959963984540054, hi = 2.447746830680816;
    double f_lo = probability_within(lo, s1, s2) - 0.95, f_hi = probability_within(hi, s1, s2) - 0.95;
    if (f_lo >= 0) return lo;
    if (f_hi <= 0) return hi;
    int side = 0;
    for (int i = 0; i < 100 && hi - lo > 1e-13; ++i) {
      const double r = (lo * f_hi - hi * f_lo) / (f_hi - f_lo);
      const double f = probability_within(r, s1, s2) - 0.95;
      if (f < 0) {
        lo = r, f_lo = f;
        if (side == -1) f_hi *= 0.5;
        side = -1;
      } else {
        hi = r, f_hi = f;
        if (side == 1) f_lo *= 0.5;
        side = 1;
      }
    }
    return 0.5 * (lo + hi);
  };
  constexpr int kPoints = 257;
  static const std::array<double, kPoints> table = [&] {
    std::array<double, kPoints> t{};
    for (int i = 0; i < kPoints; ++i) t[i] = solve(static_cast<double>(i) / (kPoints - 1));
    return t;
  }();
  const double x = std::clamp(ratio, 0.0, 1.0) * (kPoints - 1);
  const int i = std::clamp(static_cast<int>(x), 1, kPoints - 3);
  const double u = x - i;  // in [−1, 2] at the ends, [0, 1] elsewhere
  // Lagrange cubic through t[i−1..i+2] at u = −1, 0, 1, 2.
  const double p0 = table[i - 1], p1 = table[i], p2 = table[i + 1], p3 = table[i + 2];
  return -p0 * u * (u - 1) * (u - 2) / 6 + p1 * (u + 1) * (u - 1) * (u - 2) / 2 - p2 * (u + 1) * u * (u - 2) / 2 +
         p3 * (u + 1) * u * (u - 1) / 6;
}

}  // namespace

double horizontal_95_m(const Eigen::Matrix2d& cov_ne_m2) {
  // Eigenvalues of a symmetric 2×2 in closed form.
  const double a = cov_ne_m2(0, 0), d = cov_ne_m2(1, 1), b = 0.5 * (cov_ne_m2(0, 1) + cov_ne_m2(1, 0));
  const double mean = 0.5 * (a + d), spread = std::hypot(0.5 * (a - d), b);
  const double largest = std::max(mean + spread, 0.0);
  if (largest == 0.0) return 0.0;
  const double smallest = std::max(mean - spread, 0.0);
  return std::sqrt(largest) * radius_over_major_sigma(std::sqrt(smallest / largest));
}

}  // namespace sf
