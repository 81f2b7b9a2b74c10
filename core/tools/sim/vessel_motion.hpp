#pragma once
// The true motion of a survey boat on the WGS-84 ellipsoid: a lawnmower track
// (its velocity integrated in latitude and longitude, not in a flat plane) with
// wave-induced roll, pitch and heave, a heading that crabs into the water's
// current to hold the track, and the exact angular rate and specific force an
// ideal IMU on it would read. Exact in the sense of docs/gps_ins_ekf.md, "Propagation"
// and "Earth model": the same gravity model, Earth rate and transport rate the filter uses.

#include <Eigen/Core>

#include "sim/lawnmower_trajectory.hpp"

namespace sf::sim {

struct WaveConfig {
  double roll_amplitude_deg = 3.0;
  double roll_period_s = 6.0;
  double pitch_amplitude_deg = 1.5;
  double pitch_period_s = 8.0;
  double heave_amplitude_m = 0.15;  ///< the height's swing about the water level
  double heave_period_s = 5.0;
};

struct TrueState {
  double t_s = 0;         ///< since the start of the survey
  Eigen::Vector3d p_llh;  ///< φ, λ (rad), h (m)
  Eigen::Vector3d v_ned_mps;
  Eigen::Vector3d rpy_rad;  ///< roll, pitch, yaw (true)
  Eigen::Matrix3d C_nb;
  Eigen::Vector3d omega_nb_b_rps;  ///< body rate relative to NED
  Eigen::Vector3d omega_ib_b_rps;  ///< the inertial body rate now
  Eigen::Vector3d f_b_mps2;        ///< the specific force now
  /// What an ideal IMU reads for the sample that ends now: the means of the
  /// two over the interval since the previous advance_to() (Simpson's rule), as
  /// a real IMU's filtered or integrated output is, and as the filter's
  /// mechanisation takes a sample (held over the interval that ends at it).
  /// Point values instead leave an error of order dt: on rolling waves, 2.7 mm/s²
  /// of acceleration at 100 Hz, tens of metres in a minute's dead reckoning.
  Eigen::Vector3d imu_omega_b_rps;
  Eigen::Vector3d imu_f_b_mps2;
};

class VesselMotion {
 public:
  /// h_m: the reference point's mean height; current_ned_mps: the water's
  /// velocity over ground (its vertical part ignored).
  VesselMotion(LawnmowerConfig path, WaveConfig waves, double lat0_deg, double lon0_deg, double h_m,
               const Eigen::Vector3d& current_ned_mps = Eigen::Vector3d::Zero());

  /// Advances to t (≥ the previous call's t, in steps of at most 10 ms inside).
  /// One call per IMU sample: the interval means are over the call's span.
  const TrueState& advance_to(double t_s);
  const TrueState& state() const { return state_; }

 private:
  void integrate_to(double t_s);
  void evaluate(double t_s);
  double heading_at(double t_s) const;
  double height_at(double t_s) const;

  LawnmowerTrajectory track_;
  WaveConfig waves_;
  double h_m_;
  Eigen::Vector2d current_ne_;
  double lat_, lon_;  // integrated
  double t_ = 0;
  TrueState state_;
};

}  // namespace sf::sim
