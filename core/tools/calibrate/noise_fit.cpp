#include "calibrate/noise_fit.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <limits>

namespace sf::calibrate {

namespace {

constexpr double kFlickerFactor = 1.3862943611198906 / 3.141592653589793;  // 2 ln 2 / π

// The Allan variance's sensitivity to (N², B², K²) at τ.
Eigen::Vector3d basis(double tau_s) { return {1.0 / tau_s, kFlickerFactor, tau_s / 3.0}; }

}  // namespace

double NoiseTerms::deviation(double tau_s) const {
  const Eigen::Vector3d a(white * white, bias_instability * bias_instability, random_walk * random_walk);
  return std::sqrt(basis(tau_s).dot(a));
}

NoiseTerms fit_noise_terms(const std::vector<AllanPoint>& curve) {
  // Each point's Allan variance has a relative σ of about 1/√(clusters / 2):
  // weight its residual by the inverse of that variance.
  Eigen::Matrix3d normal = Eigen::Matrix3d::Zero();
  Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
  std::vector<std::pair<Eigen::Vector3d, double>> rows;
  for (const AllanPoint& p : curve) {
    const double variance = p.deviation * p.deviation;
    if (!(variance > 0) || p.clusters < 1) continue;
    const double weight = 0.5 * p.clusters / (variance * variance);
    const Eigen::Vector3d b = basis(p.tau_s);
    normal += weight * b * b.transpose();
    rhs += weight * variance * b;
    rows.emplace_back(b * std::sqrt(weight), variance * std::sqrt(weight));
  }
  // Non-negative least squares over three unknowns: the best of the subsets of
  // terms whose unconstrained solution is non-negative.
  Eigen::Vector3d best = Eigen::Vector3d::Zero();
  double best_cost = std::numeric_limits<double>::infinity();
  for (int mask = 1; mask < 8; ++mask) {
    Eigen::Matrix3d A = normal;
    Eigen::Vector3d y = rhs;
    for (int i = 0; i < 3; ++i) {
      if (mask & (1 << i)) continue;
      A.row(i).setZero();
      A.col(i).setZero();
      A(i, i) = 1.0;
      y(i) = 0.0;
    }
    const Eigen::Vector3d a = A.ldlt().solve(y);
    if ((a.array() < 0).any() || !a.allFinite()) continue;
    double cost = 0;
    for (const auto& [b, v] : rows) cost += (b.dot(a) - v) * (b.dot(a) - v);
    if (cost < best_cost) {
      best_cost = cost;
      best = a;
    }
  }
  return {std::sqrt(best(0)), std::sqrt(best(1)), std::sqrt(best(2))};
}

}  // namespace sf::calibrate
