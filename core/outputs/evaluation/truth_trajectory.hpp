#pragma once
// A true trajectory (truth.csv of the dataset layout), looked up at any time.

#include <filesystem>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "sf/geodesy.hpp"
#include "sf/time.hpp"

namespace sf {

struct TruthSample {
  TimeNs t_ns = 0;
  double lat_deg = 0, lon_deg = 0, height_m = 0;
  std::optional<Eigen::Vector3d> v_ned_mps;  ///< absent: the reference has no velocity here
  std::optional<Eigen::Vector3d> rpy_deg;    ///< absent: the reference has no attitude here
};

/// truth.csv of the dataset layout (docs/dataset-format.md): t_s (UTC seconds),
/// lat_deg, lon_deg, h_m, and optionally vn, ve, vd and roll_deg, pitch_deg,
/// yaw_deg (columns absent or fields empty where the reference has none; an RTK
/// or post-processed reference often has positions only).
class TruthTrajectory {
 public:
  /// Throws std::runtime_error naming the file, line and column of a malformed row.
  static TruthTrajectory load(const std::filesystem::path& file);
  explicit TruthTrajectory(std::vector<TruthSample> samples);

  /// Position NED (m) in the plane(), velocity and attitude at t: a sample's own
  /// values at its time, linearly interpolated between two samples, nullopt
  /// outside the recorded span and inside a gap of the reference (an interval
  /// longer than max_interpolation_ns(): a reference with a hole in it says
  /// nothing about the hole).
  struct Pose {
    Eigen::Vector3d p_ned_m;
    std::optional<Eigen::Vector3d> v_ned_mps;
    std::optional<Eigen::Vector3d> rpy_rad;
  };
  std::optional<Pose> at(TimeNs t_ns) const;
  /// 2.5 times the median interval between samples.
  TimeNs max_interpolation_ns() const { return max_gap_ns_; }
  const LocalTangentPlane& plane() const { return plane_; }
  const std::vector<TruthSample>& samples() const { return samples_; }

 private:
  std::vector<TruthSample> samples_;
  LocalTangentPlane plane_;
  std::vector<Eigen::Vector3d> ned_m_;
  TimeNs max_gap_ns_ = 0;
};

}  // namespace sf
