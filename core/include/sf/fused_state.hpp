#pragma once
/// @file
/// The output of a filter: one estimate of the vessel's reference point.

#include <cmath>
#include <cstdint>
#include <string_view>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "sf/time.hpp"

namespace sf {

/// Status bits of a FusedState. A block of the covariance whose *_valid bit is
/// clear holds zeros and must not be used.
enum StatusFlag : std::uint32_t {
  kPositionValid = 1u << 0,
  kVelocityValid = 1u << 1,
  kAttitudeValid = 1u << 2,  ///< roll and pitch
  kHeadingValid = 1u << 3,
  kDeadReckoning = 1u << 4,  ///< no position update for longer than the filter's limit
  kAligning = 1u << 5,
  kInitialising = 1u << 6,        ///< before the first position fix
  kSensorFault = 1u << 7,         ///< an input is judged faulty and isolated: see faulty_inputs
  kCovarianceRepaired = 1u << 8,  ///< the covariance lost positive definiteness and was repaired
  kSmoothed = 1u << 9,            ///< estimated after the survey from the measurements before and after it
  kSmootherDisagrees = 1u << 10,  ///< smoothed and forward positions differ beyond their covariances
};

struct FusedState {
  /// The filter's instance name. Points at the runtime's copy.
  std::string_view filter;
  TimeNs t_ns = 0;
  double lat_deg = 0;
  double lon_deg = 0;
  double height_m = 0;  ///< above the WGS-84 ellipsoid
  Eigen::Vector3d v_ned_mps = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q_nb = Eigen::Quaterniond::Identity();  ///< body FRD → NED
  Eigen::Vector3d rpy_deg = Eigen::Vector3d::Zero();         ///< roll, pitch, yaw (true)
  /// Covariance of [position NED (m), velocity NED (m/s), attitude error NED (rad)],
  /// 9×9. The attitude error is the small rotation δα with C_nb,true = (I + [δα×]) C_nb.
  Eigen::Matrix<double, 9, 9> cov = Eigen::Matrix<double, 9, 9>::Zero();
  std::uint32_t status = 0;
  /// Bit i set: the filter's i-th input (in the vessel file's `inputs` order) is
  /// judged faulty and is not being fused.
  std::uint32_t faulty_inputs = 0;

  bool has(StatusFlag flag) const { return (status & flag) != 0; }
};

/// Radius of the circle, centred on the estimate, that holds the position with
/// 95 % probability under the horizontal 2×2 covariance (solved exactly for the
/// Rayleigh/Hoyt distribution by bisection on its CDF).
double horizontal_95_m(const Eigen::Matrix2d& cov_ne_m2);

/// 95 % two-sided bound on the vertical error: 1.95996 σ_down.
inline double vertical_95_m(double var_down_m2) { return 1.959963984540054 * std::sqrt(var_down_m2); }

}  // namespace sf
