#pragma once
// Identifies a faulty sensor among several of one kind (the source's "competitive"
// sensors: docs/gps_ins_ekf.md, "Sensors and their roles").
//
// Method:
// - Aiding sensors (each GPS receiver, each compass): the normalised innovation
//   squared of every measurement, accepted by the gate or not, is kept over a
//   sliding window of the last W measurements of that sensor. For a consistent
//   filter their sum is χ²(W·dof). A sensor whose sum exceeds the 0.9999 quantile
//   is suspect; it is declared faulty (and isolated: not fused) only if another
//   sensor of its kind is healthy, since when every receiver disagrees with the
//   filter it is the filter that is wrong (the gate and the reset handle that).
//   It is declared healthy again once its window falls below the 0.99 quantile.
// - IMUs: the filter runs on one (the primary). Each other IMU's raw angular rate
//   and specific force are compared with the primary's raw readings of the same
//   instant; the residual's slow mean (the two bias differences, and any
//   lever-arm effect) is followed by a 300 s average frozen during an alarm. A windowed residual mean beyond 6σ of
//   its noise means the two disagree. Then the aiding innovations decide which
//   one is wrong: if the GPS or compass windows are also abnormal, the primary is
//   faulty and the filter switches to the other IMU; otherwise the secondary is
//   faulty and is isolated.

#include <deque>
#include <string>
#include <vector>

#include "ins_types.hpp"
#include "sf/time.hpp"

namespace sf::ins {

/// One aiding sensor's sliding window of NIS values.
class InnovationWindow {
 public:
  InnovationWindow(int dof, int window);
  void add(double nis);
  /// True once the window is full and its sum is beyond the 0.9999 quantile;
  /// stays true until the sum falls below the 0.99 quantile.
  bool abnormal() const { return abnormal_; }
  double sum() const { return sum_; }
  int size() const { return static_cast<int>(values_.size()); }

 private:
  std::size_t window_;
  double raise_, clear_;
  std::deque<double> values_;
  double sum_ = 0;
  bool abnormal_ = false;
};

/// The cross-check of a secondary IMU against the primary.
class ImuCrossCheck {
 public:
  /// `sigma_rate_rps`, `sigma_force_mps2`: the per-sample noise σ of the difference
  /// of two IMUs' readings.
  ImuCrossCheck(double sigma_rate_rps, double sigma_force_mps2, int window);
  void add(TimeNs t_ns, const Vector3& omega_residual, const Vector3& force_residual);
  bool disagree() const { return disagree_; }

 private:
  double sigma_rate_, sigma_force_;
  std::size_t window_;
  std::deque<std::pair<Vector3, Vector3>> recent_;
  Vector3 sum_rate_ = Vector3::Zero(), sum_force_ = Vector3::Zero();
  Vector3 slow_rate_ = Vector3::Zero(), slow_force_ = Vector3::Zero();
  TimeNs last_ns_ = 0;
  long samples_ = 0;
  bool disagree_ = false;
};

}  // namespace sf::ins
