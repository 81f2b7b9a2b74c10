#include "coarse_alignment.hpp"

#include <cmath>

#include "sf/mounting.hpp"

namespace sf::ins {

void CoarseAlignment::add_imu(TimeNs t_ns, const Vector3& f_b) {
  if (!start_ns_) start_ns_ = t_ns;
  last_ns_ = t_ns;
  sum_f_ += f_b;
  sum_ff_ += f_b * f_b.transpose();
  ++count_;
  if (t_ns - *start_ns_ < window_ns_ || count_ < 10) return;
  const Vector3 f = sum_f_ / static_cast<double>(count_);
  roll_ = std::atan2(-f.y(), -f.z());
  pitch_ = std::atan2(f.x(), std::hypot(f.y(), f.z()));
  levelled_ = true;
}

double CoarseAlignment::magnetic_heading_rad(const Vector3& mag_b) const {
  // Rotate the body-frame field into the level frame (undo roll, then pitch): its
  // horizontal part points to magnetic north, and ψ = atan2(−m_E', m_N') in the
  // heading-aligned level frame.
  const Matrix3 C_level_b = dcm_from_rpy(roll_, pitch_, 0.0);
  const Vector3 m = C_level_b * mag_b;
  return std::atan2(-m.y(), m.x());
}

double CoarseAlignment::horizontal_scatter_mps2() const {
  if (count_ < 2) return 0.0;
  const Vector3 mean = mean_specific_force();
  const Matrix3 cov = sum_ff_ / static_cast<double>(count_) - mean * mean.transpose();
  const Vector3 up = mean.normalized();
  return std::sqrt(std::max(0.0, (cov.trace() - up.dot(cov * up)) / 2));
}

void CoarseAlignment::reset() {
  start_ns_.reset();
  sum_f_.setZero();
  sum_ff_.setZero();
  count_ = 0;
  levelled_ = false;
}

}  // namespace sf::ins
