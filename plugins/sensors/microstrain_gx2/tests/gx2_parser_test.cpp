// The GX2 parser and plugin against frames built here by hand from the byte
// tables of docs/microstrain-gx2.md §4 (not with sim::gx2_writer, so the two check each
// other; the last tests compare them).

#include "gx2_parser.hpp"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "microstrain_gx2_plugin.hpp"
#include "recording_context.hpp"
#include "sf/config_error.hpp"
#include "sf/geodesy.hpp"
#include "sf/mounting.hpp"
#include "sim/gx2_writer.hpp"

namespace sf {
namespace {

using test::RecordingContext;
using Bytes = std::vector<std::uint8_t>;

constexpr double kG = 9.80665;
constexpr std::uint32_t kTicksPerSecond = 19'660'800;
const TimeNs kT0 = *utc_to_ns(2026, 6, 15, 9, 0, 0.0);

// A float32 holds a value to within half a unit in the last place, 2⁻²⁴ relative;
// allow twice that, plus a little for the double arithmetic that follows.
double f32_tol(double x) { return std::abs(x) * 0x1p-23 + 1e-12; }

// Time on the wire of an n-byte reply at 115200 baud, 10 bits a byte (8N1).
TimeNs wire_ns(std::size_t n) { return seconds_to_ns(static_cast<double>(n) * 10.0 / 115200.0); }

// Big-endian packer following docs/microstrain-gx2.md §2: float32 and uint32 MSB first,
// then a uint16 sum of every byte before it.
class Frame {
 public:
  explicit Frame(std::uint8_t header) { bytes_.push_back(header); }
  Frame& u8(std::uint8_t v) {
    bytes_.push_back(v);
    return *this;
  }
  Frame& u32(std::uint32_t v) { return u8(v >> 24).u8((v >> 16) & 0xFF).u8((v >> 8) & 0xFF).u8(v & 0xFF); }
  Frame& f(float v) { return u32(std::bit_cast<std::uint32_t>(v)); }
  Frame& v3(double x, double y, double z) {
    return f(static_cast<float>(x)).f(static_cast<float>(y)).f(static_cast<float>(z));
  }
  Frame& v3(const Eigen::Vector3d& v) { return v3(v.x(), v.y(), v.z()); }
  Frame& rows(const Eigen::Matrix3d& M) {
    for (int r = 0; r < 3; ++r) v3(M(r, 0), M(r, 1), M(r, 2));
    return *this;
  }
  Bytes done() const {
    Bytes out = bytes_;
    unsigned sum = 0;
    for (std::uint8_t b : out) sum += b;
    out.push_back((sum >> 8) & 0xFF);
    out.push_back(sum & 0xFF);
    return out;
  }

 private:
  Bytes bytes_;
};

Bytes hex(const std::string& text) {
  Bytes out;
  for (std::size_t i = 0; i + 1 < text.size(); i += 3)
    out.push_back(static_cast<std::uint8_t>(std::stoi(text.substr(i, 2), nullptr, 16)));
  return out;
}

Bytes cat(std::initializer_list<Bytes> parts) {
  Bytes out;
  for (const Bytes& p : parts) out.insert(out.end(), p.begin(), p.end());
  return out;
}

Eigen::Matrix3d Rz_deg(double deg) {
  return Eigen::AngleAxisd(deg_to_rad(deg), Eigen::Vector3d::UnitZ()).toRotationMatrix();
}

Gx2Config mounted(double roll_deg, double pitch_deg, double yaw_deg) {
  Gx2Config c;
  c.mounting.rpy_deg = {roll_deg, pitch_deg, yaw_deg};
  return c;
}

void feed(Gx2Parser& parser, const Bytes& bytes, TimeNs t, RecordingContext& ctx) { parser.feed(bytes, t, ctx); }

void expect_vec_near(const Eigen::Vector3d& actual, const Eigen::Vector3d& expected, double scale = 1.0) {
  for (int i = 0; i < 3; ++i)
    EXPECT_NEAR(actual[i], expected[i], f32_tol(expected[i]) * scale + 1e-12) << "component " << i;
}

// The hand-built frames used below: known values, one per reply.
const Eigen::Vector3d kAccel_g{0.125, -0.0625, -0.984375};  // exact in float32
const Eigen::Vector3d kRate_rps{0.01, -0.02, 0.5};
const Eigen::Vector3d kMag_gauss{0.21, -0.04, 0.43};
const Eigen::Vector3d kEuler_rad{0.1, -0.2, 1.5};

// Heading 30° (sensor level): the north unit vector seen in the sensor frame is
// (cos 30°, −sin 30°, 0), so M's first column is that and M is Rz(30°)ᵀ.
Eigen::Matrix3d heading30_M() {
  const double c = std::cos(deg_to_rad(30.0)), s = std::sin(deg_to_rad(30.0));
  Eigen::Matrix3d M;
  M << c, s, 0, -s, c, 0, 0, 0, 1;
  return M;
}

Bytes c2(std::uint32_t timer) { return Frame(0xC2).v3(kAccel_g).v3(kRate_rps).u32(timer).done(); }

// ---------------------------------------------------------------------------
// The test vectors of docs/microstrain-gx2.md §9.

TEST(Gx2Parser, DocumentCeVectorDecodes) {
  Gx2Parser parser{Gx2Config{}};
  RecordingContext ctx;
  feed(parser, hex("CE 3D CC CC CD BE 4C CC CD 3F C0 00 00 00 01 E2 40 08 35"), kT0, ctx);
  EXPECT_EQ(ctx.error_count(), 0);
  const auto att = ctx.all<Attitude>();
  ASSERT_EQ(att.size(), 1u);
  ASSERT_TRUE(att[0].roll_deg && att[0].pitch_deg);
  EXPECT_NEAR(*att[0].roll_deg, rad_to_deg(0.1), rad_to_deg(f32_tol(0.1)));
  EXPECT_NEAR(*att[0].pitch_deg, rad_to_deg(-0.2), rad_to_deg(f32_tol(0.2)));
  EXPECT_NEAR(att[0].heading_true_deg, rad_to_deg(1.5), rad_to_deg(f32_tol(1.5)));
  EXPECT_EQ(ctx.measurements.size(), 1u);  // 0xCE has no rates: no ImuSample
  EXPECT_EQ(ctx.measurements[0].header.t_valid_ns, kT0 - wire_ns(19));
  EXPECT_EQ(ctx.measurements[0].header.t_receive_ns, kT0);
}

TEST(Gx2Parser, DocumentC2VectorDecodes) {
  Gx2Parser parser{Gx2Config{}};
  RecordingContext ctx;
  feed(parser,
       hex("C2 00 00 00 00 00 00 00 00 BF 80 00 00 3C 23 D7 0A BC A3 D7 0A 3F 00 00 00 01 2C 00 00 "
           "05 ED"),
       kT0, ctx);
  EXPECT_EQ(ctx.error_count(), 0);
  const auto imu = ctx.all<ImuSample>();
  ASSERT_EQ(imu.size(), 1u);
  EXPECT_TRUE(imu[0].has_specific_force);
  EXPECT_TRUE(imu[0].has_angular_rate);
  expect_vec_near(imu[0].f_b_mps2, {0.0, 0.0, -kG});  // (0, 0, −1) g at rest, level
  expect_vec_near(imu[0].omega_b_rps, {0.01, -0.02, 0.5});
  EXPECT_FALSE(imu[0].mag_b_gauss);
  EXPECT_FALSE(imu[0].q_nb);
  EXPECT_EQ(ctx.measurements[0].header.t_valid_ns, kT0 - wire_ns(31));
}

// ---------------------------------------------------------------------------
// One frame per reply.

TEST(Gx2Parser, C2ConvertsGToMps2WithTheConfiguredGravity) {
  Gx2Config config;
  config.gravity_mps2 = 9.81;
  Gx2Parser parser{config};
  RecordingContext ctx;
  feed(parser, c2(1000), kT0, ctx);
  const auto imu = ctx.all<ImuSample>();
  ASSERT_EQ(imu.size(), 1u);
  expect_vec_near(imu[0].f_b_mps2, kAccel_g * 9.81);
  expect_vec_near(imu[0].omega_b_rps, kRate_rps);
}

TEST(Gx2Parser, C8OrientationMatrixBecomesQnbWithDeclination) {
  Gx2Config config;
  config.declination_deg = 10.0;
  Gx2Parser parser{config};
  RecordingContext ctx;
  feed(parser, Frame(0xC8).v3(kAccel_g).v3(kRate_rps).rows(heading30_M()).u32(7).done(), kT0, ctx);
  EXPECT_EQ(ctx.error_count(), 0);
  const auto imu = ctx.all<ImuSample>();
  ASSERT_EQ(imu.size(), 1u);
  ASSERT_TRUE(imu[0].q_nb);
  const Eigen::Vector3d rpy = rpy_from_dcm(imu[0].q_nb->toRotationMatrix());
  EXPECT_NEAR(rad_to_deg(rpy.x()), 0.0, 1e-5);
  EXPECT_NEAR(rad_to_deg(rpy.y()), 0.0, 1e-5);
  EXPECT_NEAR(rad_to_deg(rpy.z()), 40.0, 1e-5);  // 30° magnetic + 10° east
  expect_vec_near(imu[0].f_b_mps2, kAccel_g * kG);
  EXPECT_FALSE(imu[0].mag_b_gauss);
  EXPECT_EQ(ctx.measurements[0].header.t_valid_ns, kT0 - wire_ns(67));
}

TEST(Gx2Parser, CbCarriesTheMagneticFieldInGauss) {
  Gx2Parser parser{Gx2Config{}};
  RecordingContext ctx;
  feed(parser, Frame(0xCB).v3(kAccel_g).v3(kRate_rps).v3(kMag_gauss).u32(7).done(), kT0, ctx);
  const auto imu = ctx.all<ImuSample>();
  ASSERT_EQ(imu.size(), 1u);
  expect_vec_near(imu[0].f_b_mps2, kAccel_g * kG);
  expect_vec_near(imu[0].omega_b_rps, kRate_rps);
  ASSERT_TRUE(imu[0].mag_b_gauss);
  expect_vec_near(*imu[0].mag_b_gauss, kMag_gauss);
  EXPECT_FALSE(imu[0].q_nb);
  EXPECT_EQ(ctx.measurements[0].header.t_valid_ns, kT0 - wire_ns(43));
}

TEST(Gx2Parser, CcCarriesEveryField) {
  Gx2Parser parser{Gx2Config{}};
  RecordingContext ctx;
  const Eigen::Matrix3d C_ns = dcm_from_rpy(0.05, -0.1, 2.5);
  feed(parser, Frame(0xCC).v3(kAccel_g).v3(kRate_rps).v3(kMag_gauss).rows(C_ns.transpose()).u32(7).done(), kT0, ctx);
  EXPECT_EQ(ctx.error_count(), 0);
  const auto imu = ctx.all<ImuSample>();
  ASSERT_EQ(imu.size(), 1u);
  expect_vec_near(imu[0].f_b_mps2, kAccel_g * kG);
  expect_vec_near(imu[0].omega_b_rps, kRate_rps);
  ASSERT_TRUE(imu[0].mag_b_gauss);
  expect_vec_near(*imu[0].mag_b_gauss, kMag_gauss);
  ASSERT_TRUE(imu[0].q_nb);
  // Nine float32 entries, each within 6e-8: the rotation agrees to well under 1e-6.
  EXPECT_LT((imu[0].q_nb->toRotationMatrix() - C_ns).cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_EQ(ctx.measurements[0].header.t_valid_ns, kT0 - wire_ns(79));
}

TEST(Gx2Parser, CeHeadingGetsTheDeclinationAndWrapsTo360) {
  Gx2Config config;
  config.declination_deg = 10.0;
  config.sigma_heading_deg = 3.0;
  config.sigma_roll_pitch_deg = 0.7;
  Gx2Parser parser{config};
  RecordingContext ctx;
  feed(parser, Frame(0xCE).v3(0.0, 0.0, deg_to_rad(175.0)).u32(7).done(), kT0, ctx);
  feed(parser, Frame(0xCE).v3(0.0, 0.0, deg_to_rad(-15.0)).u32(8).done(), kT0, ctx);
  const auto att = ctx.all<Attitude>();
  ASSERT_EQ(att.size(), 2u);
  EXPECT_NEAR(att[0].heading_true_deg, 185.0, 1e-4);  // 175 + 10: past ±180
  EXPECT_NEAR(att[1].heading_true_deg, 355.0, 1e-4);  // −15 + 10 = −5 → 355
  EXPECT_DOUBLE_EQ(att[0].sigma_heading_deg, 3.0);
  EXPECT_DOUBLE_EQ(att[0].sigma_roll_pitch_deg, 0.7);
}

TEST(Gx2Parser, CfGivesAttitudeAndRatesWithoutSpecificForce) {
  Gx2Parser parser{Gx2Config{}};
  RecordingContext ctx;
  feed(parser, Frame(0xCF).v3(kEuler_rad).v3(kRate_rps).u32(7).done(), kT0, ctx);
  EXPECT_EQ(ctx.error_count(), 0);
  ASSERT_EQ(ctx.measurements.size(), 2u);
  const auto att = ctx.all<Attitude>();
  const auto imu = ctx.all<ImuSample>();
  ASSERT_EQ(att.size(), 1u);
  ASSERT_EQ(imu.size(), 1u);
  EXPECT_NEAR(*att[0].roll_deg, rad_to_deg(0.1), rad_to_deg(f32_tol(0.1)));
  EXPECT_NEAR(*att[0].pitch_deg, rad_to_deg(-0.2), rad_to_deg(f32_tol(0.2)));
  EXPECT_NEAR(att[0].heading_true_deg, rad_to_deg(1.5), rad_to_deg(f32_tol(1.5)));
  EXPECT_FALSE(imu[0].has_specific_force);
  EXPECT_TRUE(imu[0].has_angular_rate);
  expect_vec_near(imu[0].omega_b_rps, kRate_rps);
  EXPECT_EQ(ctx.measurements[0].header.t_valid_ns, ctx.measurements[1].header.t_valid_ns);
  EXPECT_EQ(ctx.measurements[0].header.t_valid_ns, kT0 - wire_ns(31));
}

TEST(Gx2Parser, D2IsAnImuSampleWithMagneticField) {
  Gx2Parser parser{Gx2Config{}};
  RecordingContext ctx;
  feed(parser, Frame(0xD2).v3(kAccel_g).v3(kRate_rps).v3(kMag_gauss).u32(7).done(), kT0, ctx);
  const auto imu = ctx.all<ImuSample>();
  ASSERT_EQ(imu.size(), 1u);
  expect_vec_near(imu[0].f_b_mps2, kAccel_g * kG);
  expect_vec_near(imu[0].omega_b_rps, kRate_rps);
  ASSERT_TRUE(imu[0].mag_b_gauss);
  expect_vec_near(*imu[0].mag_b_gauss, kMag_gauss);
}

TEST(Gx2Parser, ContinuousAckIsAcceptedAndLoggedOnce) {
  Gx2Parser parser{Gx2Config{}};
  RecordingContext ctx;
  const Bytes ack = Frame(0xC4).u8(0xCC).u32(12345).done();
  ASSERT_EQ(ack.size(), 8u);
  feed(parser, cat({ack, ack, c2(1)}), kT0, ctx);
  EXPECT_EQ(ctx.error_count(), 0);
  EXPECT_EQ(ctx.measurements.size(), 1u);
  ASSERT_EQ(ctx.log_.lines.size(), 1u);
  EXPECT_NE(ctx.log_.lines[0].find("0xCC"), std::string::npos) << ctx.log_.lines[0];
  // Once per connection: after a reconnect the next acknowledgement is logged again.
  parser.reset(ctx);
  feed(parser, ack, kT0, ctx);
  EXPECT_EQ(ctx.log_.lines.size(), 2u);
}

// ---------------------------------------------------------------------------
// Mounting: v_b = C_bs · v_s.

TEST(Gx2Parser, SensorMountedYaw90RotatesVectorsIntoBody) {
  // Yawed +90°: the sensor's x axis points to starboard (body y).
  Gx2Parser parser{mounted(0, 0, 90)};
  RecordingContext ctx;
  feed(parser, Frame(0xCB).v3(1.0, 0.0, -1.0).v3(0.1, 0.0, 0.3).v3(0.2, 0.0, 0.4).u32(7).done(), kT0, ctx);
  const auto imu = ctx.all<ImuSample>();
  ASSERT_EQ(imu.size(), 1u);
  EXPECT_LT((imu[0].f_b_mps2 - Eigen::Vector3d(0.0, kG, -kG)).norm(), 1e-12);
  EXPECT_LT((imu[0].omega_b_rps - Eigen::Vector3d(0.0, 0.1, 0.3)).norm(), 1e-7);
  EXPECT_LT((*imu[0].mag_b_gauss - Eigen::Vector3d(0.0, 0.2, 0.4)).norm(), 1e-7);
}

TEST(Gx2Parser, SensorMountedYaw90OrientationGivesTheBodyHeading) {
  // The sensor's x axis points north (M = I) and is the body's starboard side: the
  // bow points west.
  Gx2Parser parser{mounted(0, 0, 90)};
  RecordingContext ctx;
  feed(parser, Frame(0xC8).v3(kAccel_g).v3(kRate_rps).rows(Eigen::Matrix3d::Identity()).u32(7).done(), kT0, ctx);
  const auto imu = ctx.all<ImuSample>();
  ASSERT_EQ(imu.size(), 1u);
  const Eigen::Matrix3d C_nb = imu[0].q_nb->toRotationMatrix();
  EXPECT_LT((C_nb - Rz_deg(-90.0)).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT((C_nb * Eigen::Vector3d::UnitX() - Eigen::Vector3d(0, -1, 0)).norm(), 1e-9);  // west
}

TEST(Gx2Parser, MountedEulerAnglesConvertThroughRotationsNotBySubtraction) {
  // Body: roll 10°, pitch 0, heading 0. Sensor yawed 90° on it, so C_ns = Rx(10°)·Rz(90°),
  // whose Z-Y-X angles are roll 0, pitch −10°, yaw 90°: that is what the sensor sends.
  // Subtracting the mounting yaw would give roll 0, pitch −10°: wrong.
  Gx2Parser parser{mounted(0, 0, 90)};
  RecordingContext ctx;
  feed(parser, Frame(0xCE).v3(0.0, deg_to_rad(-10.0), deg_to_rad(90.0)).u32(7).done(), kT0, ctx);
  const auto att = ctx.all<Attitude>();
  ASSERT_EQ(att.size(), 1u);
  EXPECT_NEAR(*att[0].roll_deg, 10.0, 1e-5);
  EXPECT_NEAR(*att[0].pitch_deg, 0.0, 1e-5);
  const double heading = att[0].heading_true_deg;
  EXPECT_NEAR(std::min(heading, 360.0 - heading), 0.0, 1e-5);
}

TEST(Gx2Parser, UpsideDownSensorGivesALevelBody) {
  // Mounted rolled 180°: a level body heading 30° makes the sensor read roll 180°.
  Gx2Config config = mounted(180, 0, 0);
  config.declination_deg = -5.0;
  Gx2Parser parser{config};
  RecordingContext ctx;
  feed(parser, Frame(0xCF).v3(kPi, 0.0, deg_to_rad(30.0)).v3(0.0, 0.0, 0.2).u32(7).done(), kT0, ctx);
  const auto att = ctx.all<Attitude>();
  const auto imu = ctx.all<ImuSample>();
  ASSERT_EQ(att.size(), 1u);
  EXPECT_NEAR(*att[0].roll_deg, 0.0, 1e-5);
  EXPECT_NEAR(*att[0].pitch_deg, 0.0, 1e-5);
  EXPECT_NEAR(att[0].heading_true_deg, 25.0, 1e-5);
  ASSERT_EQ(imu.size(), 1u);
  EXPECT_NEAR(imu[0].omega_b_rps.z(), -0.2, 1e-7);  // sensor z is body up
}

TEST(Gx2Parser, UpsideDownSensorOrientationMatrixGivesTheBodyAttitude) {
  // Body level, heading 40° true; declination 10°, so 30° magnetic. Sensor mounted
  // rolled 180°: C_mn_s = Rz(30°)·Rx(180°) and M = C_mn_sᵀ. Rotations about different
  // axes: the order C_tn_mn · Mᵀ · C_sb matters here.
  Gx2Config config = mounted(180, 0, 0);
  config.declination_deg = 10.0;
  Gx2Parser parser{config};
  RecordingContext ctx;
  const Eigen::Matrix3d C_mn_s = Rz_deg(30.0) * Eigen::AngleAxisd(kPi, Eigen::Vector3d::UnitX()).toRotationMatrix();
  // At rest the sensor, z up, reads +1 g on z.
  feed(parser, Frame(0xCC).v3(0.0, 0.0, 1.0).v3(kRate_rps).v3(kMag_gauss).rows(C_mn_s.transpose()).u32(7).done(), kT0,
       ctx);
  const auto imu = ctx.all<ImuSample>();
  ASSERT_EQ(imu.size(), 1u);
  ASSERT_TRUE(imu[0].q_nb);
  EXPECT_LT((imu[0].q_nb->toRotationMatrix() - Rz_deg(40.0)).cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_LT((imu[0].f_b_mps2 - Eigen::Vector3d(0.0, 0.0, -kG)).norm(), 1e-12);
}

TEST(Gx2Parser, UnmountedEulerShortcutAgreesWithTheRotationRoute) {
  // Identity mounting takes a shortcut (declination added to yaw); a mounting of
  // yaw 360° is the same rotation but not exactly I, so it goes through the matrices.
  Gx2Config plain;
  plain.declination_deg = 7.0;
  Gx2Config turned = mounted(0, 0, 360);
  turned.declination_deg = 7.0;
  Gx2Parser shortcut{plain}, general{turned};
  RecordingContext a, b;
  for (double roll : {-179.0, -30.0, 0.0, 45.0, 179.5})
    for (double pitch : {-89.0, -10.0, 0.0, 60.0})
      for (double yaw : {-179.0, -90.0, 0.0, 120.0, 178.0}) {
        const Bytes frame = Frame(0xCE).v3(deg_to_rad(roll), deg_to_rad(pitch), deg_to_rad(yaw)).u32(1).done();
        shortcut.feed(frame, kT0, a);
        general.feed(frame, kT0, b);
      }
  const auto x = a.all<Attitude>(), y = b.all<Attitude>();
  ASSERT_EQ(x.size(), 100u);
  ASSERT_EQ(y.size(), 100u);
  for (std::size_t i = 0; i < x.size(); ++i) {
    EXPECT_NEAR(*x[i].roll_deg, *y[i].roll_deg, 1e-7) << i;
    EXPECT_NEAR(*x[i].pitch_deg, *y[i].pitch_deg, 1e-7) << i;
    const double dh = std::remainder(x[i].heading_true_deg - y[i].heading_true_deg, 360.0);
    EXPECT_NEAR(dh, 0.0, 1e-7) << i;
    EXPECT_GE(x[i].heading_true_deg, 0.0);
    EXPECT_LT(x[i].heading_true_deg, 360.0);
  }
}

// ---------------------------------------------------------------------------
// Time of validity from the device timer.

TEST(Gx2Parser, TimerGivesRelativeTimesAndTheLatencyIsTheWireTime) {
  Gx2Parser parser{Gx2Config{}};
  RecordingContext ctx;
  const std::uint32_t t0_ticks = 5 * kTicksPerSecond;
  feed(parser, c2(t0_ticks), kT0, ctx);
  // One second later by the device, but delivered 4 ms late by the host.
  feed(parser, c2(t0_ticks + kTicksPerSecond), kT0 + kNsPerSecond + 4'000'000, ctx);
  ASSERT_EQ(ctx.measurements.size(), 2u);
  EXPECT_EQ(ctx.measurements[0].header.t_valid_ns, kT0 - wire_ns(31));
  EXPECT_NEAR(static_cast<double>(ctx.measurements[1].header.t_valid_ns - ctx.measurements[0].header.t_valid_ns), 1e9,
              1.0);
  EXPECT_EQ(ctx.measurements[1].header.t_receive_ns, kT0 + kNsPerSecond + 4'000'000);
}

TEST(Gx2Parser, LatencyMsOverridesTheWireTime) {
  Gx2Config config;
  config.latency_ms = 5.0;
  Gx2Parser parser{config};
  RecordingContext ctx;
  feed(parser, c2(0), kT0, ctx);
  ASSERT_EQ(ctx.measurements.size(), 1u);
  EXPECT_EQ(ctx.measurements[0].header.t_valid_ns, kT0 - 5'000'000);
}

TEST(Gx2Parser, TimerWrapAroundKeepsTimeGoingForward) {
  // 2³² ticks ≈ 218.45 s. Two samples 1/100 s apart either side of the wrap.
  Gx2Parser parser{Gx2Config{}};
  RecordingContext ctx;
  const std::uint32_t half_step = kTicksPerSecond / 200;  // 5 ms
  feed(parser, c2(std::numeric_limits<std::uint32_t>::max() - half_step + 1), kT0, ctx);
  feed(parser, c2(half_step), kT0 + 10'000'000, ctx);
  ASSERT_EQ(ctx.measurements.size(), 2u);
  EXPECT_NEAR(static_cast<double>(ctx.measurements[1].header.t_valid_ns - ctx.measurements[0].header.t_valid_ns), 1e7,
              1.0);
}

// ---------------------------------------------------------------------------
// Damaged input.

TEST(Gx2Parser, BadChecksumIsCountedAndTheNextFrameSurvives) {
  Gx2Parser parser{Gx2Config{}};
  RecordingContext ctx;
  Bytes bad_sum = c2(1);
  bad_sum.back() ^= 0x01;
  Bytes bad_payload = c2(2);
  bad_payload[6] ^= 0x10;
  feed(parser, cat({bad_sum, bad_payload, c2(3)}), kT0, ctx);
  EXPECT_EQ(ctx.errors["bad checksum"], 2);
  ASSERT_EQ(ctx.measurements.size(), 1u);
  expect_vec_near(ctx.all<ImuSample>()[0].omega_b_rps, kRate_rps);
}

TEST(Gx2Parser, AfterABadChecksumScanningResumesAtTheNextByte) {
  // A stray 0xCC claims 79 bytes; the three C2 replies inside that span must not be
  // skipped with it.
  Gx2Parser parser{Gx2Config{}};
  RecordingContext ctx;
  feed(parser, cat({{0xCC}, c2(1), c2(2), c2(3)}), kT0, ctx);
  EXPECT_EQ(ctx.errors["bad checksum"], 1);
  EXPECT_EQ(ctx.measurements.size(), 3u);
}

TEST(Gx2Parser, GarbageCountsOncePerRunOfUnknownBytes) {
  Gx2Parser parser{Gx2Config{}};
  RecordingContext ctx;
  const Bytes junk1{0x00, 0x01, 0x7F, 0x10, 0x20, 0x41, 0x42, 0x43, 0xFF, 0x0D};
  const Bytes junk2{0x0A, 0x55, 0xAA};
  feed(parser, cat({junk1, c2(1), junk2, c2(2), junk2}), kT0, ctx);
  EXPECT_EQ(ctx.errors["unknown command byte"], 3);
  EXPECT_EQ(ctx.error_count(), 3);
  EXPECT_EQ(ctx.measurements.size(), 2u);
}

TEST(Gx2Parser, StreamJoinedMidFrameSyncsOnTheFirstGoodReply) {
  Gx2Parser parser{Gx2Config{}};
  RecordingContext ctx;
  const Bytes first = Frame(0xCC).v3(kAccel_g).v3(kRate_rps).v3(kMag_gauss).rows(heading30_M()).u32(1).done();
  const Bytes tail(first.begin() + 23, first.end());
  feed(parser, cat({tail, c2(2), c2(3)}), kT0, ctx);
  EXPECT_EQ(ctx.measurements.size(), 2u);
  EXPECT_GE(ctx.errors["unknown command byte"], 1);
  EXPECT_EQ(ctx.errors["non-finite value"] + ctx.errors["value out of range"], 0);
}

TEST(Gx2Parser, IncompleteFrameWaitsForTheNextChunk) {
  Gx2Parser parser{Gx2Config{}};
  RecordingContext ctx;
  const Bytes frame = c2(1);
  feed(parser, Bytes(frame.begin(), frame.begin() + 10), kT0, ctx);
  EXPECT_TRUE(ctx.measurements.empty());
  EXPECT_EQ(ctx.error_count(), 0);
  feed(parser, Bytes(frame.begin() + 10, frame.end()), kT0 + 2'000'000, ctx);
  ASSERT_EQ(ctx.measurements.size(), 1u);
  EXPECT_EQ(ctx.measurements[0].header.t_receive_ns, kT0 + 2'000'000);  // the completing chunk
}

TEST(Gx2Parser, ResetDropsAPartialFrameAsTruncated) {
  Gx2Parser parser{Gx2Config{}};
  RecordingContext ctx;
  parser.reset(ctx);
  EXPECT_EQ(ctx.error_count(), 0);  // nothing pending: nothing truncated
  const Bytes frame = c2(1);
  feed(parser, Bytes(frame.begin(), frame.begin() + 20), kT0, ctx);
  parser.reset(ctx);
  EXPECT_EQ(ctx.errors["truncated frame"], 1);
  // The rest of the old frame is now just bytes; the next whole frame parses.
  feed(parser, cat({Bytes(frame.begin() + 20, frame.end()), c2(2)}), kT0, ctx);
  ASSERT_EQ(ctx.measurements.size(), 1u);
  EXPECT_EQ(ctx.errors["truncated frame"], 1);
}

TEST(Gx2Parser, NonFiniteValuesWithAValidChecksumAreRejected) {
  Gx2Parser parser{Gx2Config{}};
  RecordingContext ctx;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  Eigen::Matrix3d M_inf = Eigen::Matrix3d::Identity();
  M_inf(2, 1) = inf;
  feed(parser, Frame(0xC2).v3(0.0, nan, -1.0).v3(kRate_rps).u32(1).done(), kT0, ctx);
  feed(parser, Frame(0xCC).v3(kAccel_g).v3(kRate_rps).v3(kMag_gauss).rows(M_inf).u32(2).done(), kT0, ctx);
  feed(parser, Frame(0xCE).v3(0.0, 0.0, -inf).u32(3).done(), kT0, ctx);
  EXPECT_EQ(ctx.errors["non-finite value"], 3);
  EXPECT_EQ(ctx.errors["bad checksum"], 0);
  EXPECT_TRUE(ctx.measurements.empty());
  feed(parser, c2(4), kT0, ctx);
  EXPECT_EQ(ctx.measurements.size(), 1u);
}

TEST(Gx2Parser, AbsurdValuesAreRejectedPlausibleOnesKept) {
  Gx2Parser parser{Gx2Config{}};
  RecordingContext ctx;
  const Eigen::Matrix3d not_a_rotation = 2.0 * Eigen::Matrix3d::Identity();
  const Eigen::Matrix3d reflection = Eigen::Vector3d(1, 1, -1).asDiagonal();
  feed(parser, Frame(0xC2).v3(60.0, 0.0, 0.0).v3(kRate_rps).u32(1).done(), kT0, ctx);
  feed(parser, Frame(0xC2).v3(kAccel_g).v3(0.0, 0.0, 51.0).u32(2).done(), kT0, ctx);
  feed(parser, Frame(0xCB).v3(kAccel_g).v3(kRate_rps).v3(0.0, 11.0, 0.0).u32(3).done(), kT0, ctx);
  feed(parser, Frame(0xC8).v3(kAccel_g).v3(kRate_rps).rows(not_a_rotation).u32(4).done(), kT0, ctx);
  feed(parser, Frame(0xC8).v3(kAccel_g).v3(kRate_rps).rows(reflection).u32(5).done(), kT0, ctx);
  feed(parser, Frame(0xCE).v3(0.0, 1e6, 0.0).u32(6).done(), kT0, ctx);
  EXPECT_EQ(ctx.errors["value out of range"], 6);
  EXPECT_TRUE(ctx.measurements.empty());
  // Just inside the limits: a hard slam, a fast spin, a strong local field.
  feed(parser, Frame(0xCB).v3(49.0, 0.0, 0.0).v3(0.0, 0.0, 49.0).v3(9.0, 0.0, 0.0).u32(7).done(), kT0, ctx);
  EXPECT_EQ(ctx.measurements.size(), 1u);
}

// A stream of every reply, garbage, a corrupted frame and an ack.
Bytes mixed_stream() {
  Bytes bad = Frame(0xC8).v3(kAccel_g).v3(kRate_rps).rows(heading30_M()).u32(60).done();
  bad[30] ^= 0x04;
  const Bytes last = c2(90);
  return cat({{0x01, 0x02, 0xC2, 0x03},  // 0xC2 here is a false header
              c2(10),
              Frame(0xCC).v3(kAccel_g).v3(kRate_rps).v3(kMag_gauss).rows(heading30_M()).u32(20).done(),
              Frame(0xCE).v3(kEuler_rad).u32(30).done(),
              {0x00},
              Frame(0xCF).v3(kEuler_rad).v3(kRate_rps).u32(40).done(),
              bad,
              Frame(0xD2).v3(kAccel_g).v3(kRate_rps).v3(kMag_gauss).u32(50).done(),
              Frame(0xC4).u8(0xCC).u32(55).done(),
              Frame(0xC8).v3(kAccel_g).v3(kRate_rps).rows(heading30_M()).u32(70).done(),
              Frame(0xCB).v3(kAccel_g).v3(kRate_rps).v3(kMag_gauss).u32(80).done(),
              {0x10, 0x11},
              Bytes(last.begin(), last.begin() + 12)});  // cut off at the end
}

void expect_same(const RecordingContext& a, const RecordingContext& b, const std::string& what) {
  ASSERT_EQ(a.measurements.size(), b.measurements.size()) << what;
  EXPECT_EQ(a.errors, b.errors) << what;
  for (std::size_t i = 0; i < a.measurements.size(); ++i) {
    const Measurement& x = a.measurements[i];
    const Measurement& y = b.measurements[i];
    ASSERT_EQ(x.kind(), y.kind()) << what << " #" << i;
    EXPECT_EQ(x.header.t_valid_ns, y.header.t_valid_ns) << what << " #" << i;
    if (const auto* p = x.get_if<ImuSample>()) {
      const auto* q = y.get_if<ImuSample>();
      EXPECT_EQ(p->f_b_mps2, q->f_b_mps2) << what << " #" << i;
      EXPECT_EQ(p->omega_b_rps, q->omega_b_rps) << what << " #" << i;
      EXPECT_EQ(p->mag_b_gauss.has_value(), q->mag_b_gauss.has_value()) << what << " #" << i;
      EXPECT_EQ(p->q_nb.has_value(), q->q_nb.has_value()) << what << " #" << i;
      if (p->q_nb && q->q_nb) {
        EXPECT_EQ(p->q_nb->coeffs(), q->q_nb->coeffs()) << what << " #" << i;
      }
    } else if (const auto* p = x.get_if<Attitude>()) {
      const auto* q = y.get_if<Attitude>();
      EXPECT_EQ(p->heading_true_deg, q->heading_true_deg) << what << " #" << i;
      EXPECT_EQ(p->roll_deg, q->roll_deg) << what << " #" << i;
    }
  }
}

TEST(Gx2Parser, MixedStreamGivesTheExpectedMeasurementsAndErrors) {
  Gx2Parser parser{Gx2Config{}};
  RecordingContext ctx;
  feed(parser, mixed_stream(), kT0, ctx);
  // C2, CC, CE, CF (×2: attitude + rates), D2, C8, CB.
  EXPECT_EQ(ctx.measurements.size(), 8u);
  EXPECT_EQ(ctx.errors["bad checksum"], 2);  // the false 0xC2 and the corrupted 0xC8
  // 01 02 · 03 (after the false header) · 00 · the rest of the corrupted 0xC8 · 10 11.
  EXPECT_EQ(ctx.errors["unknown command byte"], 5);
  EXPECT_EQ(ctx.log_.lines.size(), 1u);  // the ack
  parser.reset(ctx);
  EXPECT_EQ(ctx.errors["truncated frame"], 1);  // the cut-off C2
}

TEST(Gx2Parser, SplittingAtEveryByteBoundaryGivesTheSameResult) {
  const Bytes stream = mixed_stream();
  RecordingContext whole;
  {
    Gx2Parser parser{Gx2Config{}};
    feed(parser, stream, kT0, whole);
  }
  ASSERT_FALSE(whole.measurements.empty());
  for (std::size_t k = 0; k <= stream.size(); ++k) {
    Gx2Parser parser{Gx2Config{}};
    RecordingContext split;
    parser.feed(std::span(stream).first(k), kT0, split);
    parser.feed(std::span(stream).subspan(k), kT0, split);
    expect_same(whole, split, "split at " + std::to_string(k));
    if (::testing::Test::HasFailure()) return;
  }
  for (std::size_t chunk : {1u, 2u, 7u, 30u, 80u, 200u}) {
    Gx2Parser parser{Gx2Config{}};
    RecordingContext pieces;
    for (std::size_t at = 0; at < stream.size(); at += chunk)
      parser.feed(std::span(stream).subspan(at, std::min(chunk, stream.size() - at)), kT0, pieces);
    expect_same(whole, pieces, "chunks of " + std::to_string(chunk));
  }
}

TEST(Gx2Parser, RandomChunkingOfANoisyStreamGivesTheSameResult) {
  // Seeded, so a failure reproduces: replies of every kind, noise bursts that
  // include header bytes, single-bit flips, then random chunk sizes.
  std::mt19937 rng(20260615);
  const std::vector<Bytes> replies = {
      c2(1),
      Frame(0xC8).v3(kAccel_g).v3(kRate_rps).rows(heading30_M()).u32(2).done(),
      Frame(0xCB).v3(kAccel_g).v3(kRate_rps).v3(kMag_gauss).u32(3).done(),
      Frame(0xCC).v3(kAccel_g).v3(kRate_rps).v3(kMag_gauss).rows(heading30_M()).u32(4).done(),
      Frame(0xCE).v3(kEuler_rad).u32(5).done(),
      Frame(0xCF).v3(kEuler_rad).v3(kRate_rps).u32(6).done(),
      Frame(0xD2).v3(kAccel_g).v3(kRate_rps).v3(kMag_gauss).u32(7).done(),
      Frame(0xC4).u8(0xCC).u32(8).done()};
  Bytes stream;
  for (int i = 0; i < 400; ++i) {
    Bytes r = replies[rng() % replies.size()];
    if (rng() % 10 == 0) r[rng() % r.size()] ^= static_cast<std::uint8_t>(1u << (rng() % 8));
    stream.insert(stream.end(), r.begin(), r.end());
    if (rng() % 4 == 0) {
      for (unsigned n = rng() % 90; n > 0; --n) {
        const std::uint8_t noise[] = {0x00, 0xFF, 0xC2, 0xCC, 0x3F, 0xCE, 0xC4, 0x55};
        stream.push_back(noise[rng() % 8]);
      }
    }
  }
  RecordingContext whole;
  {
    Gx2Parser parser{Gx2Config{}};
    parser.feed(stream, kT0, whole);
  }
  EXPECT_GT(whole.measurements.size(), 300u);
  EXPECT_GT(whole.errors["bad checksum"], 0);
  for (int trial = 0; trial < 20; ++trial) {
    Gx2Parser parser{Gx2Config{}};
    RecordingContext pieces;
    for (std::size_t at = 0; at < stream.size();) {
      const std::size_t n = std::min<std::size_t>(1 + rng() % 200, stream.size() - at);
      parser.feed(std::span(stream).subspan(at, n), kT0, pieces);
      at += n;
    }
    expect_same(whole, pieces, "trial " + std::to_string(trial));
  }
}

// ---------------------------------------------------------------------------
// The plugin, built from YAML as the runtime builds it.

SensorSetup setup_from(const std::string& yaml, Mounting mounting = {}) {
  return SensorSetup{"imu_main", mounting, YamlNode{YAML::Load(yaml), "vessel.yaml", "params"}};
}

TEST(Gx2Plugin, WritesStartOnStartAndStopOnStop) {
  MicrostrainGx2Plugin plugin(setup_from("command: 0xCC\n"));
  RecordingContext ctx;
  plugin.start(ctx);
  ASSERT_EQ(ctx.written.size(), 1u);
  EXPECT_EQ(ctx.written[0], (Bytes{0xC4, 0xC1, 0x29, 0xCC}));
  plugin.stop(ctx);
  ASSERT_EQ(ctx.written.size(), 2u);
  EXPECT_EQ(ctx.written[1], (Bytes{0xFA}));  // GX2: one byte, no reply
}

TEST(Gx2Plugin, CommandMayBeAnIntOrAHexString) {
  for (const auto& [yaml, expected] : std::vector<std::pair<std::string, std::uint8_t>>{{"", 0xCC},
                                                                                        {"command: 206\n", 0xCE},
                                                                                        {"command: \"0xCB\"\n", 0xCB},
                                                                                        {"command: 0xc2\n", 0xC2},
                                                                                        {"command: 0xD2\n", 0xD2}}) {
    MicrostrainGx2Plugin plugin(setup_from(yaml));
    RecordingContext ctx;
    plugin.start(ctx);
    ASSERT_EQ(ctx.written.size(), 1u) << yaml;
    EXPECT_EQ(ctx.written[0], (Bytes{0xC4, 0xC1, 0x29, expected})) << yaml;
  }
}

TEST(Gx2Plugin, SendCommandsFalseWritesNothing) {
  MicrostrainGx2Plugin plugin(setup_from("send_commands: false\n"));
  RecordingContext ctx;
  plugin.start(ctx);
  plugin.on_reconnect(ctx);
  plugin.stop(ctx);
  EXPECT_TRUE(ctx.written.empty());
}

TEST(Gx2Plugin, BadParamsAreConfigErrors) {
  for (const std::string yaml :
       {"gravity: 9.81\n", "command: 0xC4\n", "command: 0xFA\n", "command: 0xC1\n", "command: \"0xZZ\"\n",
        "command: 300\n", "command: [1, 2]\n", "gravity_mps2: -1\n", "declination_deg: 200\n", "latency_ms: -2\n",
        "sigma_heading_deg: 0\n", "send_commands: maybe\n"}) {
    EXPECT_THROW(MicrostrainGx2Plugin{setup_from(yaml)}, ConfigError) << yaml;
  }
  try {
    MicrostrainGx2Plugin{setup_from("command: 0xCC\ndeclinaton_deg: 2\n")};
    FAIL() << "unknown key accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("declinaton_deg"), std::string::npos) << e.what();
    EXPECT_EQ(e.where().line, 2);
  }
}

TEST(Gx2Plugin, ParsesWithItsParamsAndMounting) {
  Mounting mounting;
  mounting.rpy_deg = {0, 0, 90};
  MicrostrainGx2Plugin plugin(setup_from("gravity_mps2: 9.81\ndeclination_deg: 5\nlatency_ms: 1\n", mounting));
  RecordingContext ctx;
  plugin.on_bytes(cat({Frame(0xC2).v3(1.0, 0.0, 0.0).v3(kRate_rps).u32(1).done(),
                       Frame(0xCE).v3(0.0, 0.0, deg_to_rad(100.0)).u32(2).done()}),
                  kT0, ctx);
  const auto imu = ctx.all<ImuSample>();
  const auto att = ctx.all<Attitude>();
  ASSERT_EQ(imu.size(), 1u);
  ASSERT_EQ(att.size(), 1u);
  EXPECT_LT((imu[0].f_b_mps2 - Eigen::Vector3d(0.0, 9.81, 0.0)).norm(), 1e-12);
  EXPECT_NEAR(att[0].heading_true_deg, 100.0 - 90.0 + 5.0, 1e-4);
  EXPECT_EQ(ctx.measurements[0].header.t_valid_ns, kT0 - 1'000'000);
}

TEST(Gx2Plugin, ReconnectDropsPartialInputForgetsTheClockAndResendsStart) {
  MicrostrainGx2Plugin plugin(setup_from("command: 0xC2\n"));
  RecordingContext ctx;
  plugin.on_bytes(c2(10 * kTicksPerSecond), kT0, ctx);
  const Bytes frame = c2(11 * kTicksPerSecond);
  plugin.on_bytes(std::span(frame).first(9), kT0 + kNsPerSecond, ctx);
  plugin.on_reconnect(ctx);
  EXPECT_EQ(ctx.errors["truncated frame"], 1);
  ASSERT_EQ(ctx.written.size(), 1u);
  EXPECT_EQ(ctx.written[0], (Bytes{0xC4, 0xC1, 0x29, 0xC2}));
  // After the reconnect the device time is anchored afresh: a sample 1 s later by
  // its timer but 3 s later by the host is dated by the host.
  plugin.on_bytes(c2(11 * kTicksPerSecond), kT0 + 3 * kNsPerSecond, ctx);
  ASSERT_EQ(ctx.measurements.size(), 2u);
  EXPECT_EQ(ctx.measurements[1].header.t_valid_ns, kT0 + 3 * kNsPerSecond - wire_ns(31));
}

// ---------------------------------------------------------------------------
// The simulator's encoder against the hand-built frames and the parser.

TEST(Gx2Writer, MatchesTheHandBuiltFramesAndParsesBack) {
  sim::Gx2Values v;
  v.accel_g = kAccel_g;
  v.rate_rps = kRate_rps;
  v.mag_gauss = kMag_gauss;
  v.M = heading30_M();
  v.euler_rad = kEuler_rad;
  v.timer_ticks = 0x01020304;
  EXPECT_EQ(sim::gx2_reply(0xC2, v), Frame(0xC2).v3(kAccel_g).v3(kRate_rps).u32(v.timer_ticks).done());
  EXPECT_EQ(sim::gx2_reply(0xC8, v), Frame(0xC8).v3(kAccel_g).v3(kRate_rps).rows(v.M).u32(v.timer_ticks).done());
  EXPECT_EQ(sim::gx2_reply(0xCB, v), Frame(0xCB).v3(kAccel_g).v3(kRate_rps).v3(kMag_gauss).u32(v.timer_ticks).done());
  EXPECT_EQ(sim::gx2_reply(0xCC, v),
            Frame(0xCC).v3(kAccel_g).v3(kRate_rps).v3(kMag_gauss).rows(v.M).u32(v.timer_ticks).done());
  EXPECT_EQ(sim::gx2_reply(0xCE, v), Frame(0xCE).v3(kEuler_rad).u32(v.timer_ticks).done());
  EXPECT_EQ(sim::gx2_reply(0xCF, v), Frame(0xCF).v3(kEuler_rad).v3(kRate_rps).u32(v.timer_ticks).done());
  EXPECT_EQ(sim::gx2_reply(0xD2, v), Frame(0xD2).v3(kAccel_g).v3(kRate_rps).v3(kMag_gauss).u32(v.timer_ticks).done());

  Gx2Parser parser{Gx2Config{}};
  RecordingContext ctx;
  for (std::uint8_t command : {0xC2, 0xC8, 0xCB, 0xCC, 0xCE, 0xCF, 0xD2}) {
    v.timer_ticks += kTicksPerSecond / 100;
    parser.feed(sim::gx2_reply(command, v), kT0, ctx);
  }
  EXPECT_EQ(ctx.error_count(), 0);
  const auto imu = ctx.all<ImuSample>();
  const auto att = ctx.all<Attitude>();
  ASSERT_EQ(imu.size(), 6u);  // all but 0xCE
  ASSERT_EQ(att.size(), 2u);  // 0xCE, 0xCF
  for (const ImuSample& s : imu) {
    expect_vec_near(s.omega_b_rps, kRate_rps);
    if (s.has_specific_force) expect_vec_near(s.f_b_mps2, kAccel_g * kG);
    if (s.mag_b_gauss) expect_vec_near(*s.mag_b_gauss, kMag_gauss);
    if (s.q_nb) {
      EXPECT_NEAR(rad_to_deg(rpy_from_dcm(s.q_nb->toRotationMatrix()).z()), 30.0, 1e-5);
    }
  }
  for (const Attitude& a : att) EXPECT_NEAR(a.heading_true_deg, rad_to_deg(1.5), rad_to_deg(f32_tol(1.5)));
}

TEST(Gx2Writer, ReproducesTheDocumentVectors) {
  sim::Gx2Values ce;
  ce.euler_rad = kEuler_rad;
  ce.timer_ticks = 123456;
  EXPECT_EQ(sim::gx2_reply(0xCE, ce), hex("CE 3D CC CC CD BE 4C CC CD 3F C0 00 00 00 01 E2 40 08 35"));
  sim::Gx2Values c2v;
  c2v.accel_g = {0, 0, -1};
  c2v.rate_rps = kRate_rps;
  c2v.timer_ticks = kTicksPerSecond;
  EXPECT_EQ(sim::gx2_reply(0xC2, c2v),
            hex("C2 00 00 00 00 00 00 00 00 BF 80 00 00 3C 23 D7 0A BC A3 D7 0A 3F 00 00 00 01 2C "
                "00 00 05 ED"));
}

TEST(Gx2Writer, AckAndUnsupportedCommands) {
  EXPECT_EQ(sim::gx2_continuous_ack(0xCC, 1000), Frame(0xC4).u8(0xCC).u32(1000).done());
  EXPECT_THROW(sim::gx2_reply(0xC4, {}), std::invalid_argument);
  EXPECT_THROW(sim::gx2_reply(0xFA, {}), std::invalid_argument);
  EXPECT_THROW(sim::gx2_reply(0x00, {}), std::invalid_argument);
}

}  // namespace
}  // namespace sf
