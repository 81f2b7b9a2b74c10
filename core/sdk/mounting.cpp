#include "sf/mounting.hpp"

#include <algorithm>
#include <cmath>

#include "sf/geodesy.hpp"

namespace sf {

Eigen::Matrix3d dcm_from_rpy(double roll_rad, double pitch_rad, double yaw_rad) {
  return (Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(pitch_rad, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(roll_rad, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

Eigen::Vector3d rpy_from_dcm(const Eigen::Matrix3d& C) {
  // C = Rz(yaw) Ry(pitch) Rx(roll): C(2,0) = −sin(pitch).
  const double pitch = std::asin(std::clamp(-C(2, 0), -1.0, 1.0));
  const double roll = std::atan2(C(2, 1), C(2, 2));
  const double yaw = std::atan2(C(1, 0), C(0, 0));
  return {roll, pitch, yaw};
}

Eigen::Matrix3d Mounting::C_bs() const {
  return dcm_from_rpy(deg_to_rad(rpy_deg.x()), deg_to_rad(rpy_deg.y()), deg_to_rad(rpy_deg.z()));
}

void rotate_into_body(ImuSample& s, const Eigen::Matrix3d& C_bs) {
  s.f_b_mps2 = C_bs * s.f_b_mps2;
  s.omega_b_rps = C_bs * s.omega_b_rps;
  if (s.mag_b_gauss) s.mag_b_gauss = C_bs * *s.mag_b_gauss;
}

}  // namespace sf
