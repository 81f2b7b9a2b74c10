#pragma once
/// @file
/// Where a sensor sits on the vessel.
///
/// Frames (used throughout seafuse): navigation frame NED (x north, y east, z down);
/// body frame FRD (x bow, y starboard, z down), origin at the vessel's reference point.

#include <Eigen/Geometry>

#include "sf/measurement.hpp"

namespace sf {

struct Mounting {
  /// Sensor origin relative to the vessel reference point, body frame FRD, metres.
  Eigen::Vector3d lever_arm_b_m = Eigen::Vector3d::Zero();
  /// Rotation of the sensor frame relative to body: roll, pitch, yaw in degrees,
  /// applied yaw then pitch then roll (aerospace Z-Y-X order).
  Eigen::Vector3d rpy_deg = Eigen::Vector3d::Zero();

  /// C_bs: takes a vector from the sensor frame into the body frame.
  Eigen::Matrix3d C_bs() const;
};

/// Direction cosine matrix of Z-Y-X Euler angles (radians): takes a vector from the
/// rotated frame into the reference frame (e.g. C_nb from roll, pitch, yaw).
Eigen::Matrix3d dcm_from_rpy(double roll_rad, double pitch_rad, double yaw_rad);

/// Inverse of dcm_from_rpy: roll, pitch, yaw in radians, yaw in (−π, π].
Eigen::Vector3d rpy_from_dcm(const Eigen::Matrix3d& C);

/// Takes an IMU sample's vectors (specific force, angular rate, magnetic field)
/// from the sensor frame into the body frame, v_b = C_bs v_s. An IMU plugin
/// applies its sensor's mounting this way before it emits a sample, and
/// `seafuse evaluate` applies it to a dataset's imu.csv and mag.csv, so that a
/// vessel file means the same in both. The device's own orientation (q_nb) is
/// left alone: it needs the device's reference frame too.
void rotate_into_body(ImuSample& sample, const Eigen::Matrix3d& C_bs);

}  // namespace sf
