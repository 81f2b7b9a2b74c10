#include "gx2_parser.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <string_view>

#include "sf/geodesy.hpp"

namespace sf {

namespace gx2 {

namespace {

// Reply lengths, docs/microstrain-gx2.md §4. 0xCF's length (31) is in PeRL
// microstrain_gx3.h, MicroStrain's own 3DM-GX3 sample code (i3dmgx3_Cmd table:
// 207,1,31) and the mbed Blaze513/3DM-GX2 driver (6 floats, packet 31 bytes).
// 0xC4's reply is 8 bytes in the same i3dmgx3 table and in gcangussu/3dmgx2
// src/i3dmgx2_protocol.c (parse_set_continuous: length 8).
constexpr std::array<std::uint8_t, 256> kReplyLengths = [] {
  std::array<std::uint8_t, 256> t{};
  t[kAccelRate] = 31;
  t[kContinuousAck] = 8;
  t[kAccelRateOrientation] = 67;
  t[kAccelRateMag] = 43;
  t[kAccelRateMagOrientation] = 79;
  t[kEuler] = 19;
  t[kEulerRate] = 31;
  t[kStabilisedAccelRateMag] = 43;
  return t;
}();

}  // namespace

std::size_t reply_length(std::uint8_t header) { return kReplyLengths[header]; }

bool is_streamable(std::uint8_t command) { return command != kContinuousAck && kReplyLengths[command] != 0; }

}  // namespace gx2

namespace {

// Limits beyond which a checksum-valid value is not physical for a GX2 on a boat
// (its ranges are a few g and a few hundred °/s; Earth's field is under 0.7 G).
constexpr double kMaxAccel_g = 50.0;
constexpr double kMaxRate_rps = 50.0;
constexpr double kMaxMag_gauss = 10.0;
constexpr double kMaxAngle_rad = 2.0 * kPi;
// M is a rotation up to the device's float arithmetic; far from one it is garbage.
constexpr double kMaxRotationEntry = 1.01;
constexpr double kMinRotationDeterminant = 0.5;

// 115200 baud, 8N1: 10 bits on the wire per byte (docs/microstrain-gx2.md §2.1).
constexpr double kSecondsPerByte = 10.0 / 115200.0;

// Big-endian throughout (docs/microstrain-gx2.md §2.3).
std::uint32_t be32(const std::uint8_t* p) {
  return (std::uint32_t{p[0]} << 24) | (std::uint32_t{p[1]} << 16) | (std::uint32_t{p[2]} << 8) | std::uint32_t{p[3]};
}

std::uint16_t be16(const std::uint8_t* p) { return static_cast<std::uint16_t>((p[0] << 8) | p[1]); }

// The float32 fields of a reply, decoded once.
using Fields = std::array<float, (gx2::kMaxReplyBytes - 7) / 4>;

// Decodes `count` big-endian float32 fields; false when any is NaN or ±Inf (an
// IEEE-754 single is non-finite exactly when its exponent bits are all ones).
bool decode_fields(const std::uint8_t* first, std::size_t count, Fields& out) {
  bool finite = true;
  for (std::size_t i = 0; i < count; ++i) {
    const std::uint32_t bits = be32(first + 4 * i);
    finite &= (bits & 0x7F800000u) != 0x7F800000u;
    out[i] = std::bit_cast<float>(bits);
  }
  return finite;
}

Eigen::Vector3d vec3(const Fields& f, std::size_t at) { return {f[at], f[at + 1], f[at + 2]}; }

// M11, M12, M13, M21 … M33 (row-major, docs/microstrain-gx2.md §4.1).
Eigen::Matrix3d mat3(const Fields& f, std::size_t at) {
  return Eigen::Map<const Eigen::Matrix<float, 3, 3, Eigen::RowMajor>>(f.data() + at).cast<double>();
}

// Sum of every byte before the checksum, header included, mod 2¹⁶ (docs/microstrain-gx2.md §2.4).
// Eight bytes a step into four 16-bit lanes: each step adds at most 2·255 to a lane,
// and a reply takes at most 9 steps, so no lane overflows into the next.
std::uint16_t checksum(const std::uint8_t* reply, std::size_t length) {
  static_assert((gx2::kMaxReplyBytes / 8) * 2 * 255 < 0x10000);
  constexpr std::uint64_t kEvenBytes = 0x00FF00FF00FF00FFull;
  const std::size_t n = length - 2;
  std::uint64_t lanes = 0;
  std::size_t i = 0;
  for (; i + 8 <= n; i += 8) {
    std::uint64_t x;
    std::memcpy(&x, reply + i, 8);
    lanes += (x & kEvenBytes) + ((x >> 8) & kEvenBytes);
  }
  std::uint32_t sum = static_cast<std::uint32_t>((lanes & 0xFFFF) + ((lanes >> 16) & 0xFFFF) +
                                                 ((lanes >> 32) & 0xFFFF) + (lanes >> 48));
  for (; i < n; ++i) sum += reply[i];
  return static_cast<std::uint16_t>(sum);
}

// A rotation's entries lie in [−1, 1] and its determinant is 1; garbage, a
// reflection or a zero matrix fails these cheap tests (a full MᵀM ≈ I check costs
// as much as the rest of the reply).
bool plausible_rotation(const Eigen::Matrix3d& M) {
  return M.cwiseAbs().maxCoeff() <= kMaxRotationEntry && M.determinant() > kMinRotationDeterminant;
}

double wrap_360(double deg) {
  double h = std::fmod(deg, 360.0);
  if (h < 0.0) h += 360.0;
  return h >= 360.0 ? 0.0 : h;  // −1e-14 + 360 rounds to 360
}

// Error details in a fixed buffer: no allocation and no printf on a path that line
// noise can make frequent.
class Detail {
 public:
  Detail& text(std::string_view s) {
    const std::size_t n = std::min(s.size(), sizeof buffer_ - size_);
    std::memcpy(buffer_ + size_, s.data(), n);
    size_ += n;
    return *this;
  }
  Detail& hex(unsigned value, int digits) {
    static constexpr char kDigits[] = "0123456789ABCDEF";
    text("0x");
    for (int shift = 4 * (digits - 1); shift >= 0 && size_ < sizeof buffer_; shift -= 4)
      buffer_[size_++] = kDigits[(value >> shift) & 0xF];
    return *this;
  }
  std::string_view view() const { return {buffer_, size_}; }

 private:
  char buffer_[64];
  std::size_t size_ = 0;
};

MeasurementHeader make_header(TimeNs t_valid_ns, TimeNs t_receive_ns) {
  MeasurementHeader h;
  h.t_valid_ns = t_valid_ns;
  h.t_receive_ns = t_receive_ns;
  return h;
}

Detail reply_detail(std::uint8_t header) {
  Detail d;
  d.hex(header, 2).text(" reply");
  return d;
}

}  // namespace

Gx2Parser::Gx2Parser(const Gx2Config& config)
    : config_(config),
      C_bs_(config.mounting.C_bs()),
      C_sb_(C_bs_.transpose()),
      C_tn_mn_(Eigen::AngleAxisd(deg_to_rad(config.declination_deg), Eigen::Vector3d::UnitZ()).toRotationMatrix()),
      q_sb_(C_sb_),
      q_tn_mn_(C_tn_mn_),
      mounted_(C_bs_ != Eigen::Matrix3d::Identity()),
      // The latency is taken off each receive time before the clock sees it (it
      // differs per reply length), so the clock's own known latency is 0.
      clock_(gx2::kTicksPerSecond, std::uint64_t{1} << 32, 0) {}

TimeNs Gx2Parser::latency_ns(std::size_t reply_bytes) const {
  if (config_.latency_ms) return seconds_to_ns(*config_.latency_ms * 1e-3);
  return seconds_to_ns(static_cast<double>(reply_bytes) * kSecondsPerByte);
}

void Gx2Parser::feed(std::span<const std::uint8_t> bytes, TimeNs t_receive_ns, MeasurementSink& sink) {
  if (bytes.empty()) return;
  if (pending_size_ > 0) {
    // A reply that starts in pending_ ends within kMaxReplyBytes − 1 further bytes.
    const std::size_t take = std::min(bytes.size(), gx2::kMaxReplyBytes - 1);
    std::memcpy(stitch_.data(), pending_.data(), pending_size_);
    std::memcpy(stitch_.data() + pending_size_, bytes.data(), take);
    const std::size_t size = pending_size_ + take;
    const std::size_t stop = scan(stitch_.data(), size, pending_size_, t_receive_ns, sink);
    if (stop < pending_size_) {
      // Still incomplete, so the whole chunk went into the stitch: keep waiting.
      pending_size_ = size - stop;
      std::memcpy(pending_.data(), stitch_.data() + stop, pending_size_);
      return;
    }
    bytes = bytes.subspan(stop - pending_size_);
    pending_size_ = 0;
  }
  const std::size_t stop = scan(bytes.data(), bytes.size(), bytes.size(), t_receive_ns, sink);
  pending_size_ = bytes.size() - stop;  // < one reply: it starts at a header byte
  if (pending_size_ > 0) std::memcpy(pending_.data(), bytes.data() + stop, pending_size_);
}

void Gx2Parser::reset(MeasurementSink& sink) {
  if (pending_size_ > 0) sink.reject("truncated frame", reply_detail(pending_[0]).view());
  pending_size_ = 0;
  in_unknown_run_ = false;
  ack_logged_ = false;
  clock_.reset();
}

std::size_t Gx2Parser::scan(const std::uint8_t* data, std::size_t size, std::size_t limit, TimeNs t_receive_ns,
                            MeasurementSink& sink) {
  std::size_t p = 0;
  while (p < limit) {
    const std::size_t length = gx2::reply_length(data[p]);
    if (length == 0) {
      // Counted once per run: a stream joined mid-frame or a burst of line noise
      // is one event, not hundreds.
      if (!in_unknown_run_) {
        sink.reject("unknown command byte", Detail{}.hex(data[p], 2).view());
        in_unknown_run_ = true;
      }
      ++p;
      continue;
    }
    in_unknown_run_ = false;
    if (size - p < length) return p;
    const std::uint16_t sent = be16(data + p + length - 2);
    const std::uint16_t sum = checksum(data + p, length);
    if (sent != sum) {
      // The header may have been a data byte: a real reply can start at the next
      // byte, inside the span this one claimed (docs/microstrain-gx2.md §7: sync by scanning).
      Detail d;
      d.hex(data[p], 2).text(" reply: checksum ").hex(sent, 4).text(", sum ").hex(sum, 4);
      sink.reject("bad checksum", d.view());
      ++p;
      continue;
    }
    on_reply(data + p, length, t_receive_ns, sink);
    p += length;
  }
  return p;
}

void Gx2Parser::on_reply(const std::uint8_t* reply, std::size_t length, TimeNs t_receive_ns, MeasurementSink& sink) {
  const std::uint8_t header = reply[0];
  if (header == gx2::kContinuousAck) {
    // 0xC4 · echoed command · timer · checksum (gcangussu/3dmgx2 parse_set_continuous;
    // ROS 3dmgx2.cc setContinuous checks rep[1] == command). Nothing to measure.
    if (!ack_logged_) {
      Detail d;
      d.text("continuous mode acknowledged for ").hex(reply[1], 2).text(" replies");
      sink.note(LogLevel::info, d.view());
      ack_logged_ = true;
    }
    return;
  }

  // Every field between the header and the timer is a float32.
  Fields f;
  if (!decode_fields(reply + 1, (length - 7) / 4, f))
    return sink.reject("non-finite value", reply_detail(header).view());

  // Field offsets in floats, from the byte tables of docs/microstrain-gx2.md §4. Units as sent:
  // g, rad/s, rad; the magnetometer in Gauss is unconfirmed (docs/microstrain-gx2.md §2.5)
  // (MicroStrain's later 3DM-GX5 protocol manual states Gauss for its scaled magnetometer;
  // no GX2 source seen states a unit).
  Eigen::Vector3d accel_g = Eigen::Vector3d::Zero(), rate_rps = Eigen::Vector3d::Zero();
  Eigen::Vector3d mag_gauss = Eigen::Vector3d::Zero(), euler_rad = Eigen::Vector3d::Zero();
  Eigen::Matrix3d M = Eigen::Matrix3d::Identity();
  bool has_accel = false, has_mag = false, has_M = false, has_euler = false;
  switch (header) {
    case gx2::kAccelRate: accel_g = vec3(f, 0), rate_rps = vec3(f, 3), has_accel = true; break;
    case gx2::kAccelRateOrientation:
      accel_g = vec3(f, 0), rate_rps = vec3(f, 3), M = mat3(f, 6);
      has_accel = has_M = true;
      break;
    case gx2::kAccelRateMag:
    case gx2::kStabilisedAccelRateMag:  // same layout, gyro-stabilised values
      accel_g = vec3(f, 0), rate_rps = vec3(f, 3), mag_gauss = vec3(f, 6);
      has_accel = has_mag = true;
      break;
    case gx2::kAccelRateMagOrientation:
      accel_g = vec3(f, 0), rate_rps = vec3(f, 3), mag_gauss = vec3(f, 6), M = mat3(f, 9);
      has_accel = has_mag = has_M = true;
      break;
    case gx2::kEuler: euler_rad = vec3(f, 0), has_euler = true; break;
    case gx2::kEulerRate:
      // roll, pitch, yaw, then rates x, y, z: gcangussu/3dmgx2 i3dmgx2_protocol.h
      // (struct euler_angles_angr, written from the GX2 protocol manual it ships);
      // the order is also in the command's name in every driver seen.
      euler_rad = vec3(f, 0), rate_rps = vec3(f, 3), has_euler = true;
      break;
    default: return;  // reply_length() admits no other header
  }

  const bool in_range = (!has_accel || accel_g.squaredNorm() <= kMaxAccel_g * kMaxAccel_g) &&
                        (header == gx2::kEuler || rate_rps.squaredNorm() <= kMaxRate_rps * kMaxRate_rps) &&
                        (!has_mag || mag_gauss.squaredNorm() <= kMaxMag_gauss * kMaxMag_gauss) &&
                        (!has_M || plausible_rotation(M)) &&
                        (!has_euler || euler_rad.cwiseAbs().maxCoeff() <= kMaxAngle_rad);
  if (!in_range) return sink.reject("value out of range", reply_detail(header).view());

  const std::uint32_t ticks = be32(reply + length - 6);
  const TimeNs t_valid_ns = clock_.to_utc(ticks, t_receive_ns - latency_ns(length));

  if (has_euler) emit_attitude(t_valid_ns, t_receive_ns, euler_rad, sink);
  if (header != gx2::kEuler) {
    emit_imu(t_valid_ns, t_receive_ns, has_accel ? &accel_g : nullptr, rate_rps, has_mag ? &mag_gauss : nullptr,
             has_M ? &M : nullptr, sink);
  }
}

void Gx2Parser::emit_imu(TimeNs t_valid_ns, TimeNs t_receive_ns, const Eigen::Vector3d* accel_g,
                         const Eigen::Vector3d& rate_rps, const Eigen::Vector3d* mag_gauss, const Eigen::Matrix3d* M,
                         MeasurementSink& sink) const {
  ImuSample s;  // in the sensor's frame until rotate_into_body
  if (accel_g) {
    s.f_b_mps2 = *accel_g * config_.gravity_mps2;
  } else {
    s.has_specific_force = false;  // 0xCF: Euler angles and rates only
  }
  s.omega_b_rps = rate_rps;
  if (mag_gauss) s.mag_b_gauss = *mag_gauss;
  if (mounted_) rotate_into_body(s, C_bs_);
  if (M) {
    // C_nb = C_tn_mn · C_mn_s · C_sb with C_mn_s = Mᵀ (docs/microstrain-gx2.md §5.2: ROS imu_node
    // builds its quaternion from Mᵀ), composed as quaternions: cheaper than two
    // matrix products.
    const Eigen::Quaterniond q_mn_s(M->transpose());
    s.q_nb = (q_tn_mn_ * q_mn_s * q_sb_).normalized();
  }
  // Built in place: a default Measurement would first construct a GnssFix.
  sink.emit(Measurement{make_header(t_valid_ns, t_receive_ns), s});
}

void Gx2Parser::emit_attitude(TimeNs t_valid_ns, TimeNs t_receive_ns, const Eigen::Vector3d& euler_rad,
                              MeasurementSink& sink) const {
  // The device's Euler angles are Z-Y-X of C_mn_s (docs/microstrain-gx2.md §4.1:
  // pitch = asin(−M13), roll = atan2(M23, M33), yaw = atan2(M12, M11) with M = C_mn_sᵀ).
  Eigen::Vector3d rpy_rad;
  if (!mounted_ && std::abs(euler_rad.y()) <= kPi / 2) {
    // Sensor axes are body axes: Rz(declination) only adds to the yaw. Exact, and it
    // spares the trigonometry of the general case.
    rpy_rad = {std::remainder(euler_rad.x(), 2 * kPi), euler_rad.y(),
               euler_rad.z() + deg_to_rad(config_.declination_deg)};
  } else {
    // Through the matrices: mounting angles do not add to Euler angles.
    const Eigen::Matrix3d C_mn_s = dcm_from_rpy(euler_rad.x(), euler_rad.y(), euler_rad.z());
    rpy_rad = rpy_from_dcm(C_tn_mn_ * C_mn_s * C_sb_);
  }
  Attitude a;
  a.roll_deg = rad_to_deg(rpy_rad.x());
  a.pitch_deg = rad_to_deg(rpy_rad.y());
  a.heading_true_deg = wrap_360(rad_to_deg(rpy_rad.z()));
  a.sigma_roll_pitch_deg = config_.sigma_roll_pitch_deg;
  a.sigma_heading_deg = config_.sigma_heading_deg;
  sink.emit(Measurement{make_header(t_valid_ns, t_receive_ns), a});
}

}  // namespace sf
