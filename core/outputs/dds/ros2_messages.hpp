#pragma once
// Builds the ROS 2 mirror messages (idl/Ros2Messages.idl) from seafuse's states
// and measurements. docs/subscribing.md documents every field.

#include <string>

#include "Ros2Messages.h"
#include "Ros2MessagesPubSubTypes.h"
#include "dds/topic.hpp"
#include "sf/fused_state.hpp"
#include "sf/geodesy.hpp"
#include "sf/measurement.hpp"

namespace sf::ros2 {

using OdometryMsg = nav_msgs::msg::dds_::Odometry_;
using NavSatFixMsg = sensor_msgs::msg::dds_::NavSatFix_;
using ImuMsg = sensor_msgs::msg::dds_::Imu_;

inline constexpr double kUnknownVariance = 1e6;

builtin_interfaces::msg::dds_::Time_ to_time(TimeNs t_ns);

/// Odometry in a local ENU frame at `origin` (pose) and the body FLU frame (twist).
/// The pose covariance is (x, y, z, rotation about x, y, z) with the rotation
/// error expressed in the ENU frame; cross terms between position and attitude
/// are kept. The twist's linear part is the velocity in FLU; seafuse's states
/// carry no angular rate, so the angular part is zero with a variance of
/// kUnknownVariance (1e6 (rad/s)²): "not estimated" to any fusing consumer.
OdometryMsg to_odometry(const FusedState& state, const LocalTangentPlane& origin, const std::string& frame_id,
                        const std::string& child_frame_id);

/// A receiver's fix. Covariance in ENU; type KNOWN when the receiver sent its
/// error statistics (NMEA GST), APPROXIMATED when it came from HDOP.
NavSatFixMsg to_nav_sat_fix(const Measurement& m, const GnssFix& fix, const std::string& frame_id);
/// A filter's fused position as a fix (covariance KNOWN, from the filter).
NavSatFixMsg to_nav_sat_fix(const FusedState& state, const std::string& frame_id);

/// An IMU sample in FLU. Orientation from `attitude` (a filter's latest state) if
/// given, else from the device's own estimate, else absent (covariance[0] = -1).
ImuMsg to_imu(const Measurement& m, const ImuSample& imu, const FusedState* attitude, const std::string& frame_id);

using OdometryWriter = TopicWriter<OdometryMsg, nav_msgs::msg::dds_::Odometry_PubSubType>;
using NavSatFixWriter = TopicWriter<NavSatFixMsg, sensor_msgs::msg::dds_::NavSatFix_PubSubType>;
using ImuWriter = TopicWriter<ImuMsg, sensor_msgs::msg::dds_::Imu_PubSubType>;
using OdometryReader = TopicReader<OdometryMsg, nav_msgs::msg::dds_::Odometry_PubSubType>;

}  // namespace sf::ros2
