#pragma once
// A survey boat's true motion: parallel survey lines joined by half-circle turns
// (a "lawnmower" pattern), driven along at constant speed after a still start.

#include <vector>

#include <Eigen/Core>

namespace sf::sim {

struct LawnmowerConfig {
  double line_length_m = 200.0;
  double line_spacing_m = 20.0;    ///< the turns are half circles of this diameter
  double line_bearing_deg = 90.0;  ///< direction of the first line, true
  double speed_mps = 2.0;
  double acceleration_mps2 = 0.25;  ///< from rest to speed
  double still_s = 10.0;            ///< at rest before moving (IMU alignment needs it)
  double duration_s = 600.0;
};

/// The true state of the reference point at one time, in a local NED plane
/// whose origin is the start of the first line.
struct TrueMotion {
  Eigen::Vector3d p_ned_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_ned_mps = Eigen::Vector3d::Zero();
  Eigen::Vector3d a_ned_mps2 = Eigen::Vector3d::Zero();
  double yaw_rad = 0;  ///< heading = direction of travel (no crab)
  double yaw_rate_rps = 0;
};

class LawnmowerTrajectory {
 public:
  explicit LawnmowerTrajectory(LawnmowerConfig config);
  TrueMotion at(double t_s) const;
  const LawnmowerConfig& config() const { return config_; }
  /// Total path length laid out (enough for the configured duration).
  double path_length_m() const { return total_length_m_; }

 private:
  struct Segment {
    double start_s;  ///< arc length at the segment's start
    double length_m;
    Eigen::Vector2d start_ne;
    double start_heading_rad;
    double curvature;  ///< 1/m, + turns right (clockwise seen from above); 0: straight
  };
  /// Arc length travelled, speed and along-track acceleration at time t.
  void progress(double t_s, double& s, double& speed, double& accel) const;

  LawnmowerConfig config_;
  std::vector<Segment> segments_;
  double total_length_m_ = 0;
};

}  // namespace sf::sim
