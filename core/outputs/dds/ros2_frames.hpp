#pragma once
// seafuse's frames (navigation NED, body FRD) → ROS's (REP 103: world ENU, body
// FLU). Both changes are axis permutations/sign flips, their own inverses:
//   ENU = M·NED with M = [[0,1,0],[1,0,0],[0,0,-1]]  (swap north/east, flip down)
//   FLU = D·FRD with D = diag(1,-1,-1)               (flip starboard and down)
// so C_enu_flu = M · C_ned_frd · D, and a covariance P becomes M·P·Mᵀ.

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace sf::ros2 {

inline const Eigen::Matrix3d& enu_from_ned() {
  static const Eigen::Matrix3d m = (Eigen::Matrix3d() << 0, 1, 0, 1, 0, 0, 0, 0, -1).finished();
  return m;
}
inline const Eigen::Matrix3d& flu_from_frd() {
  static const Eigen::Matrix3d d = Eigen::Vector3d(1, -1, -1).asDiagonal();
  return d;
}

/// Attitude body FLU → world ENU from attitude body FRD → NED.
inline Eigen::Quaterniond q_enu_flu(const Eigen::Quaterniond& q_ned_frd) {
  const Eigen::Matrix3d c = enu_from_ned() * q_ned_frd.toRotationMatrix() * flu_from_frd();
  return Eigen::Quaterniond(c).normalized();
}

}  // namespace sf::ros2
