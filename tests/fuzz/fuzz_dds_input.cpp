// libFuzzer target: a DDS sample as it arrives from another program (any vendor,
// any intent) — the serialized payload the generated type support deserializes,
// then from_message(), which a DDS input sensor and `seafuse echo`/`record` apply.
// The first byte picks the type (modulo 8: GnssFix, GnssVelocity, Imu, Attitude,
// DepthSounding, WaterSpeed, WaterCurrent, Quantity); the rest is the payload,
// encapsulation header included. Whatever the bytes: no crash, exception or
// sanitizer report, and from_message() gives a measurement exactly when it
// gives no reason. (Its first minute found fastddsgen's deserialize() throwing
// BadParamException on a bad encapsulation: regressions/dds_input/.)
//
// SEAFUSE_FUZZ_WRITE_SEEDS=<dir>: writes one serialized valid sample per type
// there first (how tests/fuzz/corpus/dds_input/ was made).

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>

#include "Measurements.h"
#include "MeasurementsPubSubTypes.h"
#include "dds/measurement_topics.hpp"
#include "dds/topic.hpp"
#include "fuzz_harness.hpp"

namespace {

using eprosima::fastrtps::rtps::SerializedPayload_t;

template <class Message, class PubSubType>
void run(const std::uint8_t* data, std::size_t size) {
  sf::GuardedType<PubSubType> type;  // what every seafuse reader deserializes with (dds/topic.hpp)
  SerializedPayload_t payload(static_cast<std::uint32_t>(size));
  if (size > 0) std::memcpy(payload.data, data, size);
  payload.length = static_cast<std::uint32_t>(size);
  Message message;
  static const bool verbose = std::getenv("SEAFUSE_FUZZ_VERBOSE") != nullptr;
  if (!type.deserialize(&payload, &message)) {
    if (verbose) std::fprintf(stderr, "  %s: not deserialized\n", type.getName());
    return;
  }
  std::string why;
  const auto measurement = sf::from_message(message, why);
  if (verbose) std::fprintf(stderr, "  %s: %s\n", type.getName(), measurement ? "a measurement" : why.c_str());
  sf::fuzz::require(measurement.has_value() == why.empty(), "a measurement with a reason, or none without: " + why);
}

template <class Message, class PubSubType>
void write_seed(const std::string& dir, std::uint8_t selector, const Message& message, const char* name) {
  PubSubType type;
  SerializedPayload_t payload(type.getSerializedSizeProvider(const_cast<Message*>(&message))());
  if (!type.serialize(const_cast<Message*>(&message), &payload)) sf::fuzz::fail("cannot serialize a seed");
  std::ofstream out(dir + "/" + name, std::ios::binary);
  out.put(static_cast<char>(selector));
  out.write(reinterpret_cast<const char*>(payload.data), payload.length);
}

template <class Message>
Message with_header(Message m) {
  m.header().vessel("other_boat");
  m.header().sensor("gps");
  m.header().t_valid_ns(1'781'514'000'000'000'000);
  m.header().t_receive_ns(1'781'514'000'050'000'000);
  m.header().seq(7);
  return m;
}

void write_seeds(const std::string& dir) {
  namespace msg = sf::msg;
  msg::GnssFix fix;
  fix.lat_deg(46.5), fix.lon_deg(6.6), fix.height_m(420), fix.fix(4), fix.satellites(14), fix.hdop(0.7);
  fix.cov_ned_m2({0.0004, 0, 0, 0, 0.0009, 0, 0, 0, 0.0025}), fix.has_height(true);
  write_seed<msg::GnssFix, msg::GnssFixPubSubType>(dir, 0, with_header(fix), "gnss_fix");
  msg::GnssVelocity vel;
  vel.v_ned_mps({1.5, -0.2, 0}), vel.has_vertical(true), vel.speed_mps(1.51), vel.course_deg(352.4);
  vel.cov_ned_m2ps2({0.01, 0, 0, 0, 0.01, 0, 0, 0, 0.04});
  write_seed<msg::GnssVelocity, msg::GnssVelocityPubSubType>(dir, 1, with_header(vel), "gnss_velocity");
  msg::Imu imu;
  imu.f_b_mps2({0.1, -0.05, -9.81}), imu.omega_b_rps({0.001, 0.002, 0.01});
  imu.has_specific_force(true), imu.has_angular_rate(true), imu.has_mag(true), imu.mag_b_gauss({0.2, 0.0, 0.4});
  imu.has_orientation(true), imu.q_nb_wxyz({1, 0, 0, 0});
  write_seed<msg::Imu, msg::ImuPubSubType>(dir, 2, with_header(imu), "imu");
  msg::Attitude att;
  att.heading_true_deg(123.4), att.sigma_heading_deg(0.5), att.has_roll_pitch(true), att.roll_deg(1.5);
  att.pitch_deg(-0.7), att.sigma_roll_pitch_deg(0.2);
  write_seed<msg::Attitude, msg::AttitudePubSubType>(dir, 3, with_header(att), "attitude");
  msg::DepthSounding depth;
  depth.depth_m(12.5), depth.sigma_m(0.05), depth.has_draft(true), depth.draft_m(0.5);
  write_seed<msg::DepthSounding, msg::DepthSoundingPubSubType>(dir, 4, with_header(depth), "depth");
  msg::WaterSpeed speed;
  speed.forward_mps(2.1), speed.has_starboard(true), speed.starboard_mps(0.1), speed.sigma_mps(0.05);
  speed.has_heading(true), speed.heading_true_deg(45);
  write_seed<msg::WaterSpeed, msg::WaterSpeedPubSubType>(dir, 5, with_header(speed), "water_speed");
  msg::WaterCurrent current;
  current.v_ned_mps({0.2, 0.1, 0}), current.cov_ned_m2ps2({0.01, 0, 0, 0, 0.01, 0, 0, 0, 0.01});
  current.has_depth(true), current.depth_m(3);
  write_seed<msg::WaterCurrent, msg::WaterCurrentPubSubType>(dir, 6, with_header(current), "water_current");
  msg::Quantity q;
  q.vessel("other_boat"), q.sensor("ctd"), q.name("salinity"), q.unit("PSU");
  q.values({35.1}), q.sigmas({0.01});
  q.t_valid_ns(1'781'514'000'000'000'000), q.t_receive_ns(1'781'514'000'050'000'000), q.seq(3);
  write_seed<msg::Quantity, msg::QuantityPubSubType>(dir, 7, q, "quantity");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const bool seeded = [] {
    if (const char* dir = std::getenv("SEAFUSE_FUZZ_WRITE_SEEDS")) write_seeds(dir);
    return true;
  }();
  (void)seeded;
  if (size == 0) return 0;
  namespace msg = sf::msg;
  const std::uint8_t* payload = data + 1;
  const std::size_t length = size - 1;
  switch (data[0] % 8) {
    case 0: run<msg::GnssFix, msg::GnssFixPubSubType>(payload, length); break;
    case 1: run<msg::GnssVelocity, msg::GnssVelocityPubSubType>(payload, length); break;
    case 2: run<msg::Imu, msg::ImuPubSubType>(payload, length); break;
    case 3: run<msg::Attitude, msg::AttitudePubSubType>(payload, length); break;
    case 4: run<msg::DepthSounding, msg::DepthSoundingPubSubType>(payload, length); break;
    case 5: run<msg::WaterSpeed, msg::WaterSpeedPubSubType>(payload, length); break;
    case 6: run<msg::WaterCurrent, msg::WaterCurrentPubSubType>(payload, length); break;
    default: run<msg::Quantity, msg::QuantityPubSubType>(payload, length); break;
  }
  return 0;
}
