#include "dds/ros2_messages.hpp"

#include "dds/ros2_frames.hpp"

namespace sf::ros2 {

namespace {

using Mat3 = Eigen::Matrix3d;

template <std::size_t N>
void put(std::array<double, N>& out, int row, int col, int stride, const Mat3& block) {
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) out[static_cast<std::size_t>((row + r) * stride + col + c)] = block(r, c);
}

void put3(std::array<double, 9>& out, const Mat3& m) { put(out, 0, 0, 3, m); }

geometry_msgs::msg::dds_::Quaternion_ to_msg(const Eigen::Quaterniond& q) {
  geometry_msgs::msg::dds_::Quaternion_ out;
  out.x(q.x());
  out.y(q.y());
  out.z(q.z());
  out.w(q.w());
  return out;
}

geometry_msgs::msg::dds_::Vector3_ to_msg(const Eigen::Vector3d& v) {
  geometry_msgs::msg::dds_::Vector3_ out;
  out.x(v.x());
  out.y(v.y());
  out.z(v.z());
  return out;
}

std_msgs::msg::dds_::Header_ header(TimeNs t_ns, const std::string& frame_id) {
  std_msgs::msg::dds_::Header_ h;
  h.stamp(to_time(t_ns));
  h.frame_id(frame_id);
  return h;
}

// sensor_msgs/NavSatStatus and NavSatFix constants.
constexpr std::int8_t kNoFix = -1, kFix = 0, kSbasFix = 1, kGbasFix = 2;
constexpr std::uint16_t kServiceGps = 1;
constexpr std::uint8_t kCovarianceApproximated = 1, kCovarianceKnown = 3;

std::int8_t nav_sat_status(FixType fix) {
  switch (fix) {
    case FixType::none:
    case FixType::dead_reckoning: return kNoFix;  // no satellites behind it
    case FixType::dgps: return kSbasFix;          // differential: SBAS on today's receivers
    case FixType::rtk_fixed:
    case FixType::rtk_float: return kGbasFix;  // a ground base station
    default: return kFix;
  }
}

}  // namespace

builtin_interfaces::msg::dds_::Time_ to_time(TimeNs t_ns) {
  // Floor division, so times before 1970 still get nanosec in [0, 1e9).
  std::int64_t sec = t_ns / 1'000'000'000;
  std::int64_t nsec = t_ns % 1'000'000'000;
  if (nsec < 0) {
    nsec += 1'000'000'000;
    --sec;
  }
  builtin_interfaces::msg::dds_::Time_ t;
  t.sec(static_cast<std::int32_t>(sec));
  t.nanosec(static_cast<std::uint32_t>(nsec));
  return t;
}

OdometryMsg to_odometry(const FusedState& s, const LocalTangentPlane& origin, const std::string& frame_id,
                        const std::string& child_frame_id) {
  const Mat3& M = enu_from_ned();
  const Mat3 R_flu_ned = flu_from_frd() * s.q_nb.toRotationMatrix().transpose();
  OdometryMsg m;
  m.header(header(s.t_ns, frame_id));
  m.child_frame_id(child_frame_id);

  const Eigen::Vector3d enu = M * origin.ned_from_lla_deg(s.lat_deg, s.lon_deg, s.height_m);
  auto& pose = m.pose();
  pose.pose().position().x(enu.x());
  pose.pose().position().y(enu.y());
  pose.pose().position().z(enu.z());
  pose.pose().orientation(to_msg(q_enu_flu(s.q_nb)));
  // State order [pos 0..2, vel 3..5, att 6..8]; pose order [pos, rot].
  const auto P = [&](int r, int c) { return Mat3(s.cov.block<3, 3>(r, c)); };
  put(pose.covariance(), 0, 0, 6, M * P(0, 0) * M.transpose());
  put(pose.covariance(), 0, 3, 6, M * P(0, 6) * M.transpose());
  put(pose.covariance(), 3, 0, 6, M * P(6, 0) * M.transpose());
  put(pose.covariance(), 3, 3, 6, M * P(6, 6) * M.transpose());

  auto& twist = m.twist();
  twist.twist().linear(to_msg(Eigen::Vector3d(R_flu_ned * s.v_ned_mps)));
  twist.twist().angular(to_msg(Eigen::Vector3d::Zero()));
  put(twist.covariance(), 0, 0, 6, R_flu_ned * P(3, 3) * R_flu_ned.transpose());
  put(twist.covariance(), 3, 3, 6, Mat3::Identity() * kUnknownVariance);
  return m;
}

NavSatFixMsg to_nav_sat_fix(const Measurement& m, const GnssFix& fix, const std::string& frame_id) {
  NavSatFixMsg out;
  out.header(header(m.header.t_valid_ns, frame_id));
  out.status().status(nav_sat_status(fix.fix));
  out.status().service(kServiceGps);
  out.latitude(fix.lat_deg);
  out.longitude(fix.lon_deg);
  out.altitude(fix.height_m);
  put3(out.position_covariance(), enu_from_ned() * fix.cov_ned_m2 * enu_from_ned().transpose());
  out.position_covariance_type(fix.cov_from_receiver ? kCovarianceKnown : kCovarianceApproximated);
  return out;
}

NavSatFixMsg to_nav_sat_fix(const FusedState& s, const std::string& frame_id) {
  NavSatFixMsg out;
  out.header(header(s.t_ns, frame_id));
  out.status().status(s.has(kPositionValid) ? kFix : kNoFix);
  out.status().service(kServiceGps);
  out.latitude(s.lat_deg);
  out.longitude(s.lon_deg);
  out.altitude(s.height_m);
  put3(out.position_covariance(), enu_from_ned() * Mat3(s.cov.topLeftCorner<3, 3>()) * enu_from_ned().transpose());
  out.position_covariance_type(kCovarianceKnown);
  return out;
}

ImuMsg to_imu(const Measurement& m, const ImuSample& imu, const FusedState* attitude, const std::string& frame_id) {
  const Mat3& M = enu_from_ned();
  const Mat3& D = flu_from_frd();
  ImuMsg out;
  out.header(header(m.header.t_valid_ns, frame_id));
  if (attitude != nullptr && attitude->has(kAttitudeValid)) {
    out.orientation(to_msg(q_enu_flu(attitude->q_nb)));
    put3(out.orientation_covariance(), M * Mat3(attitude->cov.block<3, 3>(6, 6)) * M.transpose());
  } else if (imu.q_nb) {
    out.orientation(to_msg(q_enu_flu(*imu.q_nb)));  // the device's own: covariance unknown (zeros)
  } else {
    out.orientation(to_msg(Eigen::Quaterniond::Identity()));
    out.orientation_covariance()[0] = -1;  // ROS: "no orientation estimate"
  }
  out.angular_velocity(to_msg(Eigen::Vector3d(D * imu.omega_b_rps)));
  if (!imu.has_angular_rate) out.angular_velocity_covariance()[0] = -1;
  out.linear_acceleration(to_msg(Eigen::Vector3d(D * imu.f_b_mps2)));
  if (!imu.has_specific_force) out.linear_acceleration_covariance()[0] = -1;
  return out;
}

}  // namespace sf::ros2
