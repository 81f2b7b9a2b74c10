#pragma once
// A sensor fed by another DDS program: measurements of idl/Measurements.idl
// arrive already typed, so instead of a plugin and a byte transport there is a
// DDS reader (created when the sensor starts, on the link's participant).

#include <functional>
#include <memory>

#include <fastdds/dds/domain/DomainParticipant.hpp>

#include "config/vessel_config.hpp"
#include "sf/sensor_plugin.hpp"
#include "transport/transport.hpp"

namespace sf {

/// No bytes: the link is "up" as soon as it starts (discovery does the rest).
class DdsInputTransport : public Transport {
 public:
  explicit DdsInputTransport(std::string description) : description_(std::move(description)) {}
  void start(BytesHandler, LinkHandler on_link) override { on_link(true); }
  void write(std::span<const std::uint8_t>) override {}
  void stop() override {}
  std::string describe() const override { return description_; }

 private:
  std::string description_;
};

using ParticipantLookup = std::function<eprosima::fastdds::dds::DomainParticipant&(const std::string& link)>;

/// Subscribes to `transport.dds_topic` and emits each valid sample; a sample
/// that is not a usable value is counted as a parse error with the reason.
std::unique_ptr<SensorPlugin> make_dds_input(const TransportConfig& transport, ParticipantLookup participants);

}  // namespace sf
