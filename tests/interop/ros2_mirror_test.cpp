// The ROS 2 mirror topics, read by a Cyclone DDS client with types written in the
// ROS 2 wire layout (idl/Ros2Messages.idl): what a ROS 2 node would receive.
// Expected values are computed the ROS way (REP 103: ENU world, FLU body, yaw
// counter-clockwise from east), independently of seafuse's NED→ENU matrices.

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <sstream>
#include <thread>

#include "child_process.hpp"
#include "dds/dds_outputs.hpp"
#include "dds/participant.hpp"
#include "sf/geodesy.hpp"
#include "temp_dir.hpp"

namespace sf {
namespace {

using namespace std::chrono_literals;
using test::Child;

constexpr double kDeg = kPi / 180.0;
constexpr TimeNs kT0 = 1781514000'123456789LL;

// The vessel: heading 30° true, rolled 5° to starboard, bow 3° up, 2 m/s along its heading.
constexpr double kRoll = 5, kPitch = 3, kHeading = 30;
const LocalTangentPlane kOrigin(46.5, 6.6, 400.0);

Eigen::Quaterniond zyx(double yaw_deg, double pitch_deg, double roll_deg) {
  return Eigen::AngleAxisd(yaw_deg * kDeg, Eigen::Vector3d::UnitZ()) *
         Eigen::AngleAxisd(pitch_deg * kDeg, Eigen::Vector3d::UnitY()) *
         Eigen::AngleAxisd(roll_deg * kDeg, Eigen::Vector3d::UnitX());
}

// ROS: roll is the same (about the bow), pitch flips (y points to port), yaw = 90° − heading.
const Eigen::Quaterniond kRosAttitude = zyx(90 - kHeading, -kPitch, kRoll);

FusedState state(std::string_view filter) {
  FusedState s;
  s.filter = filter;
  s.t_ns = kT0;
  const Eigen::Vector3d lla = kOrigin.lla_deg_from_ned({10.0, -4.0, -1.5});  // 10 m N, 4 m W, 1.5 m up
  s.lat_deg = lla.x();
  s.lon_deg = lla.y();
  s.height_m = lla.z();
  s.v_ned_mps = {2 * std::cos(kHeading * kDeg), 2 * std::sin(kHeading * kDeg), -0.1};
  s.q_nb = zyx(kHeading, kPitch, kRoll);
  s.rpy_deg = {kRoll, kPitch, kHeading};
  s.cov.setZero();
  s.cov.diagonal() << 1, 4, 9, 0.1, 0.2, 0.3, 1e-4, 2e-4, 3e-4;
  s.cov(0, 6) = s.cov(6, 0) = 0.005;  // north position with the north attitude error
  s.status = kPositionValid | kVelocityValid | kAttitudeValid | kHeadingValid;
  return s;
}

std::vector<double> numbers(std::stringstream& in) {
  std::vector<double> v;
  for (double x; in >> x;) v.push_back(x);
  return v;
}

void expect_same_rotation(const Eigen::Quaterniond& got, const Eigen::Quaterniond& want) {
  EXPECT_NEAR(std::abs(got.dot(want)), 1.0, 1e-12)
      << "got " << got.coeffs().transpose() << " want " << want.coeffs().transpose();
}

/// Runs `publish(i)` at 100 Hz until the Cyclone echo has `n` lines, returns them.
template <class Publish>
std::vector<std::string> receive(Child& echo, Publish publish) {
  EXPECT_EQ(echo.line(), "matched");
  std::atomic<bool> done{false};
  std::thread publisher([&] {
    for (int i = 0; i < 2000 && !done; ++i) {
      publish(i);
      std::this_thread::sleep_for(10ms);
    }
  });
  auto lines = echo.lines();
  done = true;
  publisher.join();
  return lines;
}

class Ros2Mirror : public ::testing::Test {
 protected:
  std::unique_ptr<Output> output(DdsTopicConfig topic) {
    link_.topics = {std::move(topic)};
    auto outputs = make_dds_outputs(link_, *participant_, "x-boat");
    EXPECT_EQ(outputs.size(), 1u);
    return std::move(outputs.front());
  }
  Child echo(const std::string& kind, const std::string& topic, int n) {
    return Child(std::string(SF_CYCLONE_ECHO) + " " + kind + " " + std::to_string(domain_) + " " + topic + " " +
                 std::to_string(n) + " 20");
  }
  static DdsTopicConfig topic(DdsTopicType type, std::string name) {
    DdsTopicConfig t;
    t.type = type;
    t.name = std::move(name);
    t.qos = TopicQos{.reliable = true, .history_depth = 10};
    return t;
  }

  int domain_ = test::test_domain(21);
  DdsLinkConfig link_;
  ParticipantPtr participant_ = make_participant(DdsParticipantOptions::loopback(domain_));
};

TEST_F(Ros2Mirror, OdometryIsInEnuAndFluWithItsCovariancesRotated) {
  auto t = topic(DdsTopicType::ros2_odom, "rt/x_boat/odom");
  t.filter = "ekf";
  t.frame_id = "map";
  t.child_frame_id = "base_link";
  t.origin = GeodeticOrigin{46.5, 6.6, 400.0};
  auto out = output(t);
  Child cyclone = echo("odom", t.name, 5);
  const auto lines = receive(cyclone, [&](int i) {
    FusedState s = state("ekf");
    s.t_ns = kT0 + i * 10'000'000LL;
    out->on_state(s);
  });
  ASSERT_EQ(lines.size(), 5u);
  for (const auto& line : lines) {
    std::stringstream in(line);
    long long sec;
    unsigned long long nanosec;
    std::string frame, child;
    in >> sec >> nanosec >> frame >> child;
    EXPECT_EQ(frame, "map");
    EXPECT_EQ(child, "base_link");
    const TimeNs t_ns = sec * 1'000'000'000LL + static_cast<TimeNs>(nanosec);
    EXPECT_EQ((t_ns - kT0) % 10'000'000LL, 0) << "the stamp is the state's time, to the nanosecond";
    const auto v = numbers(in);
    ASSERT_EQ(v.size(), 7u + 36 + 6 + 36);
    // Position: x east, y north, z up, from the origin (µm: the geodetic round trip).
    EXPECT_NEAR(v[0], -4.0, 1e-6);
    EXPECT_NEAR(v[1], 10.0, 1e-6);
    EXPECT_NEAR(v[2], 1.5, 1e-6);
    expect_same_rotation(Eigen::Quaterniond(v[6], v[3], v[4], v[5]), kRosAttitude);
    const double* pose_cov = &v[7];
    // Position variances: east 4, north 1, up 9; attitude: about east 2e-4, north 1e-4, up 3e-4.
    EXPECT_DOUBLE_EQ(pose_cov[0 * 6 + 0], 4);
    EXPECT_DOUBLE_EQ(pose_cov[1 * 6 + 1], 1);
    EXPECT_DOUBLE_EQ(pose_cov[2 * 6 + 2], 9);
    EXPECT_DOUBLE_EQ(pose_cov[3 * 6 + 3], 2e-4);
    EXPECT_DOUBLE_EQ(pose_cov[4 * 6 + 4], 1e-4);
    EXPECT_DOUBLE_EQ(pose_cov[5 * 6 + 5], 3e-4);
    // North position × north attitude error → y × rotation about y, both ways.
    EXPECT_DOUBLE_EQ(pose_cov[1 * 6 + 4], 0.005);
    EXPECT_DOUBLE_EQ(pose_cov[4 * 6 + 1], 0.005);
    EXPECT_DOUBLE_EQ(pose_cov[0 * 6 + 3], 0.0);
    // Twist: the velocity seen from the body (FLU), computed the ROS way.
    const Eigen::Vector3d v_enu(2 * std::sin(kHeading * kDeg), 2 * std::cos(kHeading * kDeg), 0.1);
    const Eigen::Vector3d v_flu = kRosAttitude.conjugate() * v_enu;
    const double* twist = &v[7 + 36];
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(twist[k], v_flu[k], 1e-12) << "linear " << k;
    for (int k = 3; k < 6; ++k) EXPECT_EQ(twist[k], 0.0);
    const double* twist_cov = &v[7 + 36 + 6];
    const Eigen::Matrix3d R = kRosAttitude.toRotationMatrix().transpose();  // ENU → FLU
    const Eigen::Matrix3d P_enu = Eigen::Vector3d(0.2, 0.1, 0.3).asDiagonal();
    const Eigen::Matrix3d want = R * P_enu * R.transpose();
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) EXPECT_NEAR(twist_cov[r * 6 + c], want(r, c), 1e-12);
    EXPECT_EQ(twist_cov[3 * 6 + 3], 1e6) << "angular rate: not estimated";
  }
}

TEST_F(Ros2Mirror, NavSatFixCarriesTheReceiversFixWithAnEnuCovariance) {
  auto t = topic(DdsTopicType::ros2_fix, "rt/x_boat/fix");
  t.sensor = "gps_main";
  t.frame_id = "gps";
  auto out = output(t);
  Child cyclone = echo("fix", t.name, 3);
  const std::string sensor = "gps_main";
  const auto lines = receive(cyclone, [&](int i) {
    Measurement m;
    m.header.sensor = sensor;
    m.header.t_valid_ns = kT0 + i * 200'000'000LL;
    GnssFix f;
    f.lat_deg = 46.51;
    f.lon_deg = 6.61;
    f.height_m = 421.5;
    f.height_msl_m = 372;
    f.fix = FixType::rtk_fixed;
    f.cov_ned_m2 << 1, 0.5, 0, 0.5, 4, 0, 0, 0, 9;
    f.cov_from_receiver = true;
    m.data = f;
    out->on_measurement(m);
  });
  ASSERT_EQ(lines.size(), 3u);
  std::stringstream in(lines[0]);
  long long sec;
  unsigned long long nanosec;
  std::string frame;
  int status;
  unsigned service;
  in >> sec >> nanosec >> frame >> status >> service;
  EXPECT_EQ((sec * 1'000'000'000LL + static_cast<TimeNs>(nanosec) - kT0) % 200'000'000LL, 0)
      << "the stamp is the fix's time of validity, to the nanosecond";
  EXPECT_EQ(frame, "gps");
  EXPECT_EQ(status, 2) << "RTK is a ground-based augmentation (STATUS_GBAS_FIX)";
  EXPECT_EQ(service, 1u) << "SERVICE_GPS";
  const auto v = numbers(in);
  ASSERT_EQ(v.size(), 3u + 9 + 1);
  EXPECT_EQ(v[0], 46.51);
  EXPECT_EQ(v[1], 6.61);
  EXPECT_EQ(v[2], 421.5) << "altitude above the WGS-84 ellipsoid, not MSL";
  const std::vector<double> enu_cov(v.begin() + 3, v.begin() + 12);
  EXPECT_EQ(enu_cov, (std::vector<double>{4, 0.5, 0, 0.5, 1, 0, 0, 0, 9}));
  EXPECT_EQ(v[12], 3) << "COVARIANCE_TYPE_KNOWN (from the receiver's GST)";
}

TEST_F(Ros2Mirror, ImuIsInFluWithTheFiltersOrientation) {
  auto t = topic(DdsTopicType::ros2_imu, "rt/x_boat/imu");
  t.sensor = "imu";
  t.filter = "ekf";
  t.frame_id = "imu_link";
  auto out = output(t);
  Child cyclone = echo("imu", t.name, 3);
  const std::string sensor = "imu";
  out->on_state(state("ekf"));
  const auto lines = receive(cyclone, [&](int i) {
    Measurement m;
    m.header.sensor = sensor;
    m.header.t_valid_ns = kT0 + i * 10'000'000LL;
    ImuSample imu;
    imu.f_b_mps2 = {0.1, 0.2, -9.81};
    imu.omega_b_rps = {0.01, 0.02, 0.03};
    m.data = imu;
    out->on_measurement(m);
  });
  ASSERT_EQ(lines.size(), 3u);
  std::stringstream in(lines[0]);
  long long sec;
  unsigned long long nanosec;
  std::string frame;
  in >> sec >> nanosec >> frame;
  EXPECT_EQ(frame, "imu_link");
  const auto v = numbers(in);
  ASSERT_EQ(v.size(), 4u + 9 + 3 + 9 + 3 + 9);
  expect_same_rotation(Eigen::Quaterniond(v[3], v[0], v[1], v[2]), kRosAttitude);
  EXPECT_DOUBLE_EQ(v[4 + 0], 2e-4) << "orientation variance about east";
  EXPECT_DOUBLE_EQ(v[4 + 4], 1e-4);
  // FLU: port and up flip sign; at rest an accelerometer reads +g up (REP 145).
  EXPECT_EQ(v[13], 0.01);
  EXPECT_EQ(v[14], -0.02);
  EXPECT_EQ(v[15], -0.03);
  EXPECT_EQ(v[25], 0.1);
  EXPECT_EQ(v[26], -0.2);
  EXPECT_EQ(v[27], 9.81);
  EXPECT_EQ(v[16], 0.0) << "angular velocity covariance unknown: zeros";
}

}  // namespace
}  // namespace sf
