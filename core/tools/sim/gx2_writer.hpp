#pragma once
// Encodes MicroStrain 3DM-GX2 replies as the unit sends them (docs/microstrain-gx2.md §4),
// for the simulator and for tests. Independent of the microstrain_gx2 plugin: the
// two are written from the same byte tables and check each other.

#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace sf::sim {

/// What one reply reports, in the device's own frame and units.
struct Gx2Values {
  Eigen::Vector3d accel_g = Eigen::Vector3d::Zero();    ///< specific force, g (≈ (0,0,−1) at rest)
  Eigen::Vector3d rate_rps = Eigen::Vector3d::Zero();   ///< angular rate, rad/s
  Eigen::Vector3d mag_gauss = Eigen::Vector3d::Zero();  ///< magnetic field, Gauss
  /// Orientation matrix as sent, row-major: takes Earth (magnetic NED) vectors into
  /// the sensor frame.
  Eigen::Matrix3d M = Eigen::Matrix3d::Identity();
  Eigen::Vector3d euler_rad = Eigen::Vector3d::Zero();  ///< roll, pitch, yaw
  std::uint32_t timer_ticks = 0;                        ///< 19 660 800 ticks/s, wraps at 2³²
};

/// The complete reply to `command` (0xC2, 0xC8, 0xCB, 0xCC, 0xCE, 0xCF or 0xD2):
/// header, float32 fields, timer and checksum, all big-endian. Values are rounded
/// to float32. Throws std::invalid_argument for any other command.
std::vector<std::uint8_t> gx2_reply(std::uint8_t command, const Gx2Values& values);

/// The 8-byte reply to "set continuous mode" (C4 C1 29 <command>): C4, the echoed
/// command, timer, checksum.
std::vector<std::uint8_t> gx2_continuous_ack(std::uint8_t command, std::uint32_t timer_ticks);

}  // namespace sf::sim
