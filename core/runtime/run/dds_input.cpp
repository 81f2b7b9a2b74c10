#include "run/dds_input.hpp"

#include "dds/measurement_topics.hpp"

namespace sf {

namespace {

// Samples from another program: reliable, volatile (only what comes from now on).
const TopicQos kInputQos{.reliable = true, .history_depth = 100, .transient_local = false};

template <class Message, class Reader>
class DdsInput : public SensorPlugin {
 public:
  DdsInput(TransportConfig t, ParticipantLookup participants)
      : config_(std::move(t)), participants_(std::move(participants)) {}

  void start(SensorContext& context) override {
    reader_ = std::make_unique<Reader>(
        participants_(config_.dds_link), config_.dds_topic, kInputQos,
        [this, &context](const Message& message) { on_message(message, context); },
        [this, &context](std::uint64_t refused) {
          for (std::uint64_t i = 0; i < refused; ++i) context.parse_error("undecodable DDS sample", config_.dds_topic);
        });
  }
  void on_bytes(std::span<const std::uint8_t>, TimeNs, SensorContext&) override {}
  void stop(SensorContext&) override { reader_.reset(); }

 private:
  void on_message(const Message& message, SensorContext& context) {
    if (!config_.dds_sensor.empty() && message.header().sensor() != config_.dds_sensor) return;
    std::string why;
    auto m = from_message(message, why);
    if (!m) {
      context.parse_error("unusable DDS sample", message.header().sensor() + ": " + why);
      return;
    }
    // Arrival here is what the queue's reorder window measures, not the sender's.
    m->header.t_receive_ns = host_now_ns();
    context.emit(std::move(*m));
  }

  TransportConfig config_;
  ParticipantLookup participants_;
  std::unique_ptr<Reader> reader_;
};

}  // namespace

std::unique_ptr<SensorPlugin> make_dds_input(const TransportConfig& t, ParticipantLookup participants) {
  switch (t.dds_kind) {
    case MeasurementKind::gnss_fix: return std::make_unique<DdsInput<msg::GnssFix, GnssFixReader>>(t, participants);
    case MeasurementKind::gnss_velocity:
      return std::make_unique<DdsInput<msg::GnssVelocity, GnssVelocityReader>>(t, participants);
    case MeasurementKind::imu: return std::make_unique<DdsInput<msg::Imu, ImuReader>>(t, participants);
    case MeasurementKind::attitude: return std::make_unique<DdsInput<msg::Attitude, AttitudeReader>>(t, participants);
    default: break;  // the vessel file accepts only the kinds above
  }
  throw std::logic_error("no DDS input for this measurement kind");
}

}  // namespace sf
