#pragma once
// The true motion of a survey boat on the WGS-84 ellipsoid: a lawnmower track
// (its velocity integrated in latitude and longitude, not in a flat plane) with
// wave-induced roll and pitch, and the exact angular rate and specific force an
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
};

struct TrueState {
  double t_s = 0;         ///< since the start of the survey
  Eigen::Vector3d p_llh;  ///< φ, λ (rad), h (m)
  Eigen::Vector3d v_ned_mps;
  Eigen::Vector3d rpy_rad;  ///< roll, pitch, yaw (true)
  Eigen::Matrix3d C_nb;
  Eigen::Vector3d omega_nb_b_rps;  ///< body rate relative to NED
  Eigen::Vector3d omega_ib_b_rps;  ///< what an ideal gyro reads
  Eigen::Vector3d f_b_mps2;        ///< what an ideal accelerometer reads
};

class VesselMotion {
 public:
  VesselMotion(LawnmowerConfig path, WaveConfig waves, double lat0_deg, double lon0_deg, double h_m);

  /// Advances to t (≥ the previous call's t, in steps of at most 10 ms inside).
  const TrueState& advance_to(double t_s);
  const TrueState& state() const { return state_; }

 private:
  void evaluate(double t_s);

  LawnmowerTrajectory track_;
  WaveConfig waves_;
  double h_m_;
  double lat_, lon_;  // integrated
  double t_ = 0;
  TrueState state_;
};

}  // namespace sf::sim
