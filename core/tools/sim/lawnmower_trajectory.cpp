#include "sim/lawnmower_trajectory.hpp"

#include <algorithm>
#include <cmath>

#include "sf/geodesy.hpp"

namespace sf::sim {

LawnmowerTrajectory::LawnmowerTrajectory(LawnmowerConfig config) : config_(config) {
  // Lay out lines and turns until the path is longer than the boat can travel.
  const double needed = config_.speed_mps * config_.duration_s + config_.line_length_m;
  const double radius = 0.5 * config_.line_spacing_m;
  Eigen::Vector2d at = Eigen::Vector2d::Zero();
  double heading = deg_to_rad(config_.line_bearing_deg);
  bool turn_right = true;
  double s = 0;
  while (s < needed) {
    segments_.push_back({s, config_.line_length_m, at, heading, 0.0});
    at += config_.line_length_m * Eigen::Vector2d(std::cos(heading), std::sin(heading));
    s += config_.line_length_m;
    const double k = (turn_right ? 1.0 : -1.0) / radius;
    segments_.push_back({s, kPi * radius, at, heading, k});
    // A half circle ends one diameter across, heading the other way.
    const double side = heading + (turn_right ? kPi / 2 : -kPi / 2);
    at += 2.0 * radius * Eigen::Vector2d(std::cos(side), std::sin(side));
    heading += kPi;
    s += kPi * radius;
    turn_right = !turn_right;
  }
  total_length_m_ = s;
}

void LawnmowerTrajectory::progress(double t_s, double& s, double& speed, double& accel) const {
  const double t = std::max(0.0, t_s - config_.still_s);
  const double t_ramp = config_.speed_mps / config_.acceleration_mps2;
  if (t < t_ramp) {
    s = 0.5 * config_.acceleration_mps2 * t * t;
    speed = config_.acceleration_mps2 * t;
    accel = t_s > config_.still_s ? config_.acceleration_mps2 : 0.0;
  } else {
    s = 0.5 * config_.acceleration_mps2 * t_ramp * t_ramp + config_.speed_mps * (t - t_ramp);
    speed = config_.speed_mps;
    accel = 0;
  }
  s = std::min(s, total_length_m_);
}

TrueMotion LawnmowerTrajectory::at(double t_s) const {
  double s, speed, along_accel;
  progress(t_s, s, speed, along_accel);
  auto it = std::upper_bound(segments_.begin(), segments_.end(), s,
                             [](double v, const Segment& seg) { return v < seg.start_s; });
  const Segment& seg = *std::prev(it);
  const double u = s - seg.start_s;
  TrueMotion m;
  Eigen::Vector2d p;
  double heading;
  if (seg.curvature == 0.0) {
    heading = seg.start_heading_rad;
    p = seg.start_ne + u * Eigen::Vector2d(std::cos(heading), std::sin(heading));
  } else {
    // Circle of radius r = 1/|k|: the centre lies to the right (k > 0) or left.
    const double r = 1.0 / std::abs(seg.curvature);
    const double sign = seg.curvature > 0 ? 1.0 : -1.0;
    const double to_centre = seg.start_heading_rad + sign * kPi / 2;
    const Eigen::Vector2d centre = seg.start_ne + r * Eigen::Vector2d(std::cos(to_centre), std::sin(to_centre));
    heading = seg.start_heading_rad + seg.curvature * u;
    const double from_centre = heading - sign * kPi / 2;
    p = centre + r * Eigen::Vector2d(std::cos(from_centre), std::sin(from_centre));
  }
  const Eigen::Vector2d dir(std::cos(heading), std::sin(heading));
  const Eigen::Vector2d normal(-std::sin(heading), std::cos(heading));  // to the right
  m.p_ned_m << p, 0.0;
  m.v_ned_mps << speed * dir, 0.0;
  m.a_ned_mps2 << along_accel * dir + seg.curvature * speed * speed * normal, 0.0;
  m.yaw_rad = std::remainder(heading, 2 * kPi);
  m.yaw_rate_rps = seg.curvature * speed;
  return m;
}

}  // namespace sf::sim
