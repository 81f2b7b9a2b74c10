#include "dds/dds_outputs.hpp"

#include <optional>

#include <spdlog/spdlog.h>

#include "dds/fused_state_topic.hpp"
#include "dds/measurement_topics.hpp"
#include "dds/ros2_messages.hpp"
#include "dds/water_quality_topic.hpp"
#include "output/decimator.hpp"

namespace sf {

namespace {

using eprosima::fastdds::dds::DomainParticipant;

std::string describe(const DdsTopicConfig& t) { return "dds " + std::string(to_string(t.type)) + " '" + t.name + "'"; }

class StateTopic : public Output {
 public:
  StateTopic(DomainParticipant& p, const DdsTopicConfig& t, std::string vessel)
      : writer_(p, t.name, t.qos), config_(t), vessel_(std::move(vessel)), decimator_(t.rate_hz) {}
  StateDemand state_demand() const override { return {true, config_.filter, config_.rate_hz}; }
  void on_state(const FusedState& s) override {
    if (!config_.filter.empty() && s.filter != config_.filter) return;
    if (decimator_.admit(s.filter, s.t_ns)) writer_.write(to_message(s, vessel_));
  }
  std::string describe() const override { return sf::describe(config_); }

 private:
  FusedStateWriter writer_;
  DdsTopicConfig config_;
  std::string vessel_;
  Decimator decimator_;
};

/// Georeferenced records of one kind: water-quality samples, or soundings (the
/// same message type: a position, its uncertainty and named values).
class SurveyRecordTopic : public Output {
 public:
  SurveyRecordTopic(DomainParticipant& p, const DdsTopicConfig& t, std::string vessel, SurveyRecord record)
      : writer_(p, t.name, t.qos), config_(t), vessel_(std::move(vessel)), record_(record) {}
  // The survey's last records are written just before the vessel stops, and an
  // asynchronous writer deleted with samples unsent drops them: the shore
  // collector missed one in 1 200 this way (tests/e2e/collect_test.py). So the
  // readers get a moment to acknowledge them all.
  ~SurveyRecordTopic() override {
    if (!config_.qos.reliable || writer_.matched() == 0) return;
    if (!writer_.wait_for_acknowledgments(kAcknowledgeAtCloseS))
      spdlog::warn("{}: its readers had not acknowledged every record after {} s; the survey database keeps them",
                   describe(), kAcknowledgeAtCloseS);
  }
  StateDemand state_demand() const override { return {false, "", 0}; }
  void on_sample(const GeoreferencedSample& s) override {
    // One kind per topic: a subscriber reads every record on it as that kind.
    if (s.record == record_) writer_.write(to_message(s, vessel_));
  }
  bool wants_samples() const override { return true; }
  std::string describe() const override { return sf::describe(config_); }

 private:
  static constexpr double kAcknowledgeAtCloseS = 2.0;
  WaterQualityWriter writer_;
  DdsTopicConfig config_;
  std::string vessel_;
  SurveyRecord record_;
};

/// Raw measurements of one kind (Payload), from one sensor or all of that kind.
template <class Payload, class Writer>
class MeasurementTopic : public Output {
 public:
  MeasurementTopic(DomainParticipant& p, const DdsTopicConfig& t, std::string vessel)
      : writer_(p, t.name, t.qos), config_(t), vessel_(std::move(vessel)), decimator_(t.rate_hz) {}
  StateDemand state_demand() const override { return {false, "", 0}; }
  void on_measurement(const Measurement& m) override {
    const auto* payload = m.get_if<Payload>();
    if (payload == nullptr || (!config_.sensor.empty() && m.header.sensor != config_.sensor)) return;
    if (decimator_.admit(m.header.sensor, m.header.t_valid_ns)) writer_.write(to_message(m, *payload, vessel_));
  }
  bool wants_measurements() const override { return true; }
  std::string describe() const override { return sf::describe(config_); }

 private:
  Writer writer_;
  DdsTopicConfig config_;
  std::string vessel_;
  Decimator decimator_;
};

class Ros2Odometry : public Output {
 public:
  Ros2Odometry(DomainParticipant& p, const DdsTopicConfig& t)
      : writer_(p, t.name, t.qos), config_(t), decimator_(t.rate_hz) {
    if (t.origin) plane_.emplace(t.origin->lat_deg, t.origin->lon_deg, t.origin->height_m);
  }
  StateDemand state_demand() const override { return {true, config_.filter, config_.rate_hz}; }
  void on_state(const FusedState& s) override {
    // Decimated before the position check, as OutputSet's gate for it is
    // (state_demand), so the two take the same states.
    if (s.filter != config_.filter || !decimator_.admit(s.filter, s.t_ns) || !s.has(kPositionValid)) return;
    // Without a configured origin, the world frame starts at the first position.
    if (!plane_) plane_.emplace(s.lat_deg, s.lon_deg, s.height_m);
    writer_.write(ros2::to_odometry(s, *plane_, config_.frame_id, config_.child_frame_id));
  }
  std::string describe() const override { return sf::describe(config_); }

 private:
  ros2::OdometryWriter writer_;
  DdsTopicConfig config_;
  Decimator decimator_;
  std::optional<LocalTangentPlane> plane_;
};

class Ros2Fix : public Output {
 public:
  Ros2Fix(DomainParticipant& p, const DdsTopicConfig& t)
      : writer_(p, t.name, t.qos), config_(t), decimator_(t.rate_hz) {}
  StateDemand state_demand() const override {
    return config_.filter.empty() ? StateDemand{false, "", 0} : StateDemand{true, config_.filter, config_.rate_hz};
  }
  void on_state(const FusedState& s) override {
    if (config_.filter.empty() || s.filter != config_.filter) return;
    if (decimator_.admit(s.filter, s.t_ns)) writer_.write(ros2::to_nav_sat_fix(s, config_.frame_id));
  }
  void on_measurement(const Measurement& m) override {
    const auto* fix = m.get_if<GnssFix>();
    if (fix == nullptr || m.header.sensor != config_.sensor) return;
    if (decimator_.admit(m.header.sensor, m.header.t_valid_ns))
      writer_.write(ros2::to_nav_sat_fix(m, *fix, config_.frame_id));
  }
  bool wants_measurements() const override { return !config_.sensor.empty(); }
  std::string describe() const override { return sf::describe(config_); }

 private:
  ros2::NavSatFixWriter writer_;
  DdsTopicConfig config_;
  Decimator decimator_;
};

class Ros2Imu : public Output {
 public:
  Ros2Imu(DomainParticipant& p, const DdsTopicConfig& t)
      : writer_(p, t.name, t.qos), config_(t), decimator_(t.rate_hz) {}
  // Every state of its filter: the attitude published with each IMU sample is the latest.
  StateDemand state_demand() const override {
    return config_.filter.empty() ? StateDemand{false, "", 0} : StateDemand{true, config_.filter, 0};
  }
  void on_state(const FusedState& s) override {
    if (!config_.filter.empty() && s.filter == config_.filter) attitude_ = s;
  }
  void on_measurement(const Measurement& m) override {
    const auto* imu = m.get_if<ImuSample>();
    if (imu == nullptr || m.header.sensor != config_.sensor) return;
    if (decimator_.admit(m.header.sensor, m.header.t_valid_ns))
      writer_.write(ros2::to_imu(m, *imu, attitude_ ? &*attitude_ : nullptr, config_.frame_id));
  }
  bool wants_measurements() const override { return true; }
  std::string describe() const override { return sf::describe(config_); }

 private:
  ros2::ImuWriter writer_;
  DdsTopicConfig config_;
  Decimator decimator_;
  std::optional<FusedState> attitude_;  ///< the filter's latest state (fusion order: just before this sample)
};

}  // namespace

std::vector<std::unique_ptr<Output>> make_dds_outputs(const DdsLinkConfig& link, DomainParticipant& p,
                                                      const std::string& vessel) {
  std::vector<std::unique_ptr<Output>> out;
  for (const auto& t : link.topics) {
    switch (t.type) {
      case DdsTopicType::state: out.push_back(std::make_unique<StateTopic>(p, t, vessel)); break;
      case DdsTopicType::water_quality:
        out.push_back(std::make_unique<SurveyRecordTopic>(p, t, vessel, SurveyRecord::water_quality));
        break;
      case DdsTopicType::soundings:
        out.push_back(std::make_unique<SurveyRecordTopic>(p, t, vessel, SurveyRecord::sounding));
        break;
      case DdsTopicType::gnss_fix:
        out.push_back(std::make_unique<MeasurementTopic<GnssFix, GnssFixWriter>>(p, t, vessel));
        break;
      case DdsTopicType::gnss_velocity:
        out.push_back(std::make_unique<MeasurementTopic<GnssVelocity, GnssVelocityWriter>>(p, t, vessel));
        break;
      case DdsTopicType::imu:
        out.push_back(std::make_unique<MeasurementTopic<ImuSample, ImuWriter>>(p, t, vessel));
        break;
      case DdsTopicType::attitude:
        out.push_back(std::make_unique<MeasurementTopic<Attitude, AttitudeWriter>>(p, t, vessel));
        break;
      case DdsTopicType::depth:
        out.push_back(std::make_unique<MeasurementTopic<DepthSounding, DepthSoundingWriter>>(p, t, vessel));
        break;
      case DdsTopicType::water_speed:
        out.push_back(std::make_unique<MeasurementTopic<WaterSpeed, WaterSpeedWriter>>(p, t, vessel));
        break;
      case DdsTopicType::water_current:
        out.push_back(std::make_unique<MeasurementTopic<WaterCurrent, WaterCurrentWriter>>(p, t, vessel));
        break;
      case DdsTopicType::quantity:
        out.push_back(std::make_unique<MeasurementTopic<Quantity, QuantityWriter>>(p, t, vessel));
        break;
      case DdsTopicType::ros2_odom: out.push_back(std::make_unique<Ros2Odometry>(p, t)); break;
      case DdsTopicType::ros2_fix: out.push_back(std::make_unique<Ros2Fix>(p, t)); break;
      case DdsTopicType::ros2_imu: out.push_back(std::make_unique<Ros2Imu>(p, t)); break;
      case DdsTopicType::diagnostics: break;  // the runtime publishes these itself
    }
  }
  return out;
}

}  // namespace sf
