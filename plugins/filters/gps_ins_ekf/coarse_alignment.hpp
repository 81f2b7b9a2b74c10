#pragma once
// Initial alignment: roll and pitch from the average specific force over a few
// seconds (gravity dominates it even on a rocking boat: wave accelerations
// average out), heading from the compass, a magnetometer, or GPS course.

#include <optional>

#include "ins_types.hpp"
#include "sf/time.hpp"

namespace sf::ins {

class CoarseAlignment {
 public:
  explicit CoarseAlignment(double window_s) : window_ns_(static_cast<TimeNs>(window_s * 1e9)) {}

  void add_imu(TimeNs t_ns, const Vector3& f_b_mps2);
  bool levelled() const { return levelled_; }
  /// Roll and pitch (rad) from the mean specific force: at rest f_b = C_bn (0, 0, −g),
  /// so f = (g sinθ, −g sinφ cosθ, −g cosφ cosθ).
  double roll_rad() const { return roll_; }
  double pitch_rad() const { return pitch_; }
  /// How long the mean specific force was averaged over (it goes on until the
  /// filter aligns), and the mean itself (body frame).
  double averaged_s() const { return start_ns_ ? ns_to_seconds(last_ns_ - *start_ns_) : 0.0; }
  /// The scatter (1σ per axis) of the specific force across the mean's
  /// direction over the same span: noise at rest, waves or steps otherwise.
  double horizontal_scatter_mps2() const;
  Vector3 mean_specific_force() const {
    return count_ ? Vector3(sum_f_ / static_cast<double>(count_)) : Vector3::Zero();
  }
  /// Tilt-compensated magnetic heading (rad, magnetic north) from a body-frame field.
  double magnetic_heading_rad(const Vector3& mag_b) const;
  void reset();

 private:
  TimeNs window_ns_;
  std::optional<TimeNs> start_ns_;
  TimeNs last_ns_ = 0;
  Vector3 sum_f_ = Vector3::Zero();
  Matrix3 sum_ff_ = Matrix3::Zero();
  long count_ = 0;
  bool levelled_ = false;
  double roll_ = 0, pitch_ = 0;
};

}  // namespace sf::ins
