#pragma once
// MicroStrain 3DM-GX2 single-byte binary replies → IMU samples and attitudes
// (docs/microstrain-gx2.md). Pure: bytes and receive times in, measurements and error
// reports out through a MeasurementSink; no I/O, no system clock, no heap
// allocation per frame.
//
// Frames: sensor frame s as printed on the GX2 case (x forward, y right, z down);
// body frame b FRD; navigation frame NED. The device's orientation matrix M takes
// magnetic-NED vectors into s (C_sn), so C_ns = Mᵀ; true north is magnetic north
// turned by the declination (east positive).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>

#include "sf/device_clock.hpp"
#include "sf/measurement_sink.hpp"
#include "sf/mounting.hpp"

namespace sf {

struct Gx2Config {
  double gravity_mps2 = 9.80665;  ///< 1 g, for the accelerometer's g → m/s²
  double declination_deg = 0.0;   ///< magnetic declination, east positive
  /// Fixed delay from sampling to the last byte arriving. Unset: each reply's own
  /// transmission time at 115200 baud, 10 bits per byte (8N1).
  std::optional<double> latency_ms;
  double sigma_roll_pitch_deg = 0.5;
  double sigma_heading_deg = 2.0;
  Mounting mounting;
};

/// Protocol constants (docs/microstrain-gx2.md §3, §4, §2.6): the streamable replies, the 0xC4
/// set-continuous acknowledgement, the stop command and the timer rate.
namespace gx2 {
inline constexpr std::uint8_t kAccelRate = 0xC2;
inline constexpr std::uint8_t kContinuousAck = 0xC4;
inline constexpr std::uint8_t kAccelRateOrientation = 0xC8;
inline constexpr std::uint8_t kAccelRateMag = 0xCB;
inline constexpr std::uint8_t kAccelRateMagOrientation = 0xCC;
inline constexpr std::uint8_t kEuler = 0xCE;
inline constexpr std::uint8_t kEulerRate = 0xCF;
inline constexpr std::uint8_t kStabilisedAccelRateMag = 0xD2;
inline constexpr std::uint8_t kStopContinuous = 0xFA;
inline constexpr std::size_t kMaxReplyBytes = 79;  ///< 0xCC
inline constexpr double kTicksPerSecond = 19'660'800.0;

/// Reply length in bytes for a header byte, 0 when it heads no reply we parse.
std::size_t reply_length(std::uint8_t header);
/// True for the replies that continuous mode can stream and this parser decodes.
bool is_streamable(std::uint8_t command);
}  // namespace gx2

class Gx2Parser {
 public:
  explicit Gx2Parser(const Gx2Config& config);

  /// Any chunking: a reply split across calls is completed by the next call.
  void feed(std::span<const std::uint8_t> bytes, TimeNs t_receive_ns, MeasurementSink& sink);
  /// After a reconnect: drops a partial reply (counted as "truncated frame") and
  /// forgets the device clock (the unit may have restarted its timer).
  void reset(MeasurementSink& sink);

  /// Fixed delay assumed between sampling and the arrival of a reply of this length.
  TimeNs latency_ns(std::size_t reply_bytes) const;

 private:
  /// Scans data[0, size) for replies starting before `limit`; returns where it
  /// stopped: `limit` or beyond, or the start of a reply still incomplete.
  std::size_t scan(const std::uint8_t* data, std::size_t size, std::size_t limit, TimeNs t_receive_ns,
                   MeasurementSink& sink);
  void on_reply(const std::uint8_t* reply, std::size_t length, TimeNs t_receive_ns, MeasurementSink& sink);
  void emit_imu(TimeNs t_valid_ns, TimeNs t_receive_ns, const Eigen::Vector3d* accel_g, const Eigen::Vector3d& rate_rps,
                const Eigen::Vector3d* mag_gauss, const Eigen::Matrix3d* M, MeasurementSink& sink) const;
  void emit_attitude(TimeNs t_valid_ns, TimeNs t_receive_ns, const Eigen::Vector3d& euler_rad,
                     MeasurementSink& sink) const;

  Gx2Config config_;
  Eigen::Matrix3d C_bs_;        ///< sensor → body, from the mounting
  Eigen::Matrix3d C_sb_;        ///< body → sensor
  Eigen::Matrix3d C_tn_mn_;     ///< magnetic NED → true NED: Rz(declination)
  Eigen::Quaterniond q_sb_;     ///< C_sb as a quaternion
  Eigen::Quaterniond q_tn_mn_;  ///< C_tn_mn as a quaternion
  bool mounted_;                ///< C_bs is not the identity
  DeviceClock clock_;
  /// The start of a reply that has not fully arrived (always begins at a header byte).
  std::array<std::uint8_t, gx2::kMaxReplyBytes> pending_{};
  std::size_t pending_size_ = 0;
  /// pending_ plus the head of the next chunk, so a reply split across chunks is
  /// checked in one contiguous piece.
  std::array<std::uint8_t, 2 * gx2::kMaxReplyBytes> stitch_{};
  bool in_unknown_run_ = false;
  bool ack_logged_ = false;
};

}  // namespace sf
