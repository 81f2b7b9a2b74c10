#pragma once
// Raw measurement topics (idl/Measurements.idl): conversion both ways, for
// publishing what the sensors decoded and for taking measurements from another
// DDS program (a sensor with a dds transport).

#include <optional>
#include <string>

#include "Measurements.h"
#include "MeasurementsPubSubTypes.h"
#include "dds/topic.hpp"
#include "sf/measurement.hpp"

namespace sf {

msg::GnssFix to_message(const Measurement& m, const GnssFix& fix, const std::string& vessel);
msg::GnssVelocity to_message(const Measurement& m, const GnssVelocity& v, const std::string& vessel);
msg::Imu to_message(const Measurement& m, const ImuSample& imu, const std::string& vessel);
msg::Attitude to_message(const Measurement& m, const Attitude& a, const std::string& vessel);
msg::DepthSounding to_message(const Measurement& m, const DepthSounding& d, const std::string& vessel);
msg::WaterSpeed to_message(const Measurement& m, const WaterSpeed& w, const std::string& vessel);
msg::WaterCurrent to_message(const Measurement& m, const WaterCurrent& c, const std::string& vessel);
msg::Quantity to_message(const Measurement& m, const Quantity& q, const std::string& vessel);

/// Back to a measurement: times and payload; the runtime sets sensor and seq.
/// Nullopt when a field is not a usable value (a NaN position, an unknown fix
/// type), with the reason in `why`.
std::optional<Measurement> from_message(const msg::GnssFix& m, std::string& why);
std::optional<Measurement> from_message(const msg::GnssVelocity& m, std::string& why);
std::optional<Measurement> from_message(const msg::Imu& m, std::string& why);
std::optional<Measurement> from_message(const msg::Attitude& m, std::string& why);
std::optional<Measurement> from_message(const msg::DepthSounding& m, std::string& why);
std::optional<Measurement> from_message(const msg::WaterSpeed& m, std::string& why);
std::optional<Measurement> from_message(const msg::WaterCurrent& m, std::string& why);
std::optional<Measurement> from_message(const msg::Quantity& m, std::string& why);

using GnssFixWriter = TopicWriter<msg::GnssFix, msg::GnssFixPubSubType>;
using GnssVelocityWriter = TopicWriter<msg::GnssVelocity, msg::GnssVelocityPubSubType>;
using ImuWriter = TopicWriter<msg::Imu, msg::ImuPubSubType>;
using AttitudeWriter = TopicWriter<msg::Attitude, msg::AttitudePubSubType>;
using DepthSoundingWriter = TopicWriter<msg::DepthSounding, msg::DepthSoundingPubSubType>;
using WaterSpeedWriter = TopicWriter<msg::WaterSpeed, msg::WaterSpeedPubSubType>;
using WaterCurrentWriter = TopicWriter<msg::WaterCurrent, msg::WaterCurrentPubSubType>;
using QuantityWriter = TopicWriter<msg::Quantity, msg::QuantityPubSubType>;
using GnssFixReader = TopicReader<msg::GnssFix, msg::GnssFixPubSubType>;
using GnssVelocityReader = TopicReader<msg::GnssVelocity, msg::GnssVelocityPubSubType>;
using ImuReader = TopicReader<msg::Imu, msg::ImuPubSubType>;
using AttitudeReader = TopicReader<msg::Attitude, msg::AttitudePubSubType>;

}  // namespace sf
