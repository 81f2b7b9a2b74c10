#include "sim/gx2_writer.hpp"

#include <bit>
#include <cstdio>
#include <stdexcept>

namespace sf::sim {

namespace {

class BigEndianWriter {
 public:
  explicit BigEndianWriter(std::uint8_t header) { bytes_.push_back(header); }

  void u8(std::uint8_t v) { bytes_.push_back(v); }
  void u32(std::uint32_t v) {
    for (int shift = 24; shift >= 0; shift -= 8) bytes_.push_back(static_cast<std::uint8_t>(v >> shift));
  }
  void f32(double v) { u32(std::bit_cast<std::uint32_t>(static_cast<float>(v))); }
  void vec3(const Eigen::Vector3d& v) {
    for (int i = 0; i < 3; ++i) f32(v[i]);
  }
  void row_major(const Eigen::Matrix3d& M) {
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) f32(M(r, c));
  }
  /// Appends the checksum: the sum of all bytes so far, header included, mod 2¹⁶.
  std::vector<std::uint8_t> finish() {
    std::uint32_t sum = 0;
    for (std::uint8_t b : bytes_) sum += b;
    bytes_.push_back(static_cast<std::uint8_t>((sum >> 8) & 0xFF));
    bytes_.push_back(static_cast<std::uint8_t>(sum & 0xFF));
    return std::move(bytes_);
  }

 private:
  std::vector<std::uint8_t> bytes_;
};

}  // namespace

std::vector<std::uint8_t> gx2_reply(std::uint8_t command, const Gx2Values& v) {
  BigEndianWriter w(command);
  switch (command) {
    case 0xC2:  // accel, rate
      w.vec3(v.accel_g), w.vec3(v.rate_rps);
      break;
    case 0xC8:  // accel, rate, M
      w.vec3(v.accel_g), w.vec3(v.rate_rps), w.row_major(v.M);
      break;
    case 0xCB:  // accel, rate, mag
    case 0xD2:  // stabilised accel, compensated rate, stabilised mag
      w.vec3(v.accel_g), w.vec3(v.rate_rps), w.vec3(v.mag_gauss);
      break;
    case 0xCC:  // accel, rate, mag, M
      w.vec3(v.accel_g), w.vec3(v.rate_rps), w.vec3(v.mag_gauss), w.row_major(v.M);
      break;
    case 0xCE:  // roll, pitch, yaw
      w.vec3(v.euler_rad);
      break;
    case 0xCF:  // roll, pitch, yaw, rate
      w.vec3(v.euler_rad), w.vec3(v.rate_rps);
      break;
    default: {
      char text[64];
      std::snprintf(text, sizeof text, "gx2_reply: no encoder for command 0x%02X", command);
      throw std::invalid_argument(text);
    }
  }
  w.u32(v.timer_ticks);
  return w.finish();
}

std::vector<std::uint8_t> gx2_continuous_ack(std::uint8_t command, std::uint32_t timer_ticks) {
  BigEndianWriter w(0xC4);
  w.u8(command);
  w.u32(timer_ticks);
  return w.finish();
}

}  // namespace sf::sim
