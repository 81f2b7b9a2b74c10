#include "noise_scale.hpp"

#include <algorithm>

namespace sf::ins {

NoiseScale::NoiseScale(int window, double max_scale) : alpha_(1.0 / std::max(window, 1)), max_(max_scale) {}

double NoiseScale::value() const { return max_ <= 1.0 ? 1.0 : std::clamp(estimate_, 1.0, max_); }

void NoiseScale::record(double nis, int dof) {
  if (max_ <= 1.0 || dof <= 0) return;
  const double implied = std::min(nis / dof * value(), max_);
  estimate_ += alpha_ * (implied - estimate_);
}

}  // namespace sf::ins
