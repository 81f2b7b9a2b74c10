#include "noise_scale.hpp"

#include <algorithm>

namespace sf::ins {

NoiseScale::NoiseScale(int window, double max_scale) : window_(std::max(window, 1)), max_(max_scale) {}

double NoiseScale::value() const { return max_ <= 1.0 ? 1.0 : std::clamp(estimate_, 1.0, max_); }

void NoiseScale::record(double nis, int dof) {
  if (max_ <= 1.0 || dof <= 0) return;
  const double implied = std::min(nis / dof * value(), max_);
  // The mean of all tests so far until there are `window` of them, so that a
  // sensor far off its claim is weighted right within a few tests, not fifty;
  // the stated noise counts as kPriorTests of them, so that the first few
  // tests of an honest sensor do not swing it.
  ++count_;
  estimate_ += (implied - estimate_) / std::min(count_, window_);
}

}  // namespace sf::ins
