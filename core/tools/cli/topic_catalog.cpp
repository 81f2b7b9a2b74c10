#include "cli/topic_catalog.hpp"

#include <thread>

#include "Diagnostics.h"
#include "DiagnosticsPubSubTypes.h"
#include "dds/fused_state_topic.hpp"
#include "dds/measurement_topics.hpp"
#include "dds/ros2_messages.hpp"
#include "dds/water_quality_topic.hpp"
#include "json/json_conversion.hpp"
#include "sf/time.hpp"

namespace sf {

namespace dds = eprosima::fastdds::dds;
using nlohmann::json;

void TopicDiscovery::on_publisher_discovery(dds::DomainParticipant*,
                                            eprosima::fastrtps::rtps::WriterDiscoveryInfo&& info) {
  using Status = eprosima::fastrtps::rtps::WriterDiscoveryInfo::DISCOVERY_STATUS;
  const std::string name = info.info.topicName().to_string();
  std::lock_guard lock(mutex_);
  DiscoveredTopic& t = topics_[name];
  t.name = name;
  t.type = info.info.typeName().to_string();
  if (info.status == Status::DISCOVERED_WRITER) {
    ++t.writers;
    t.reliable = info.info.m_qos.m_reliability.kind == dds::RELIABLE_RELIABILITY_QOS;
    t.transient_local = info.info.m_qos.m_durability.kind != dds::VOLATILE_DURABILITY_QOS;
  } else if (info.status == Status::REMOVED_WRITER) {
    t.writers = std::max(0, t.writers - 1);
  }
}

std::vector<DiscoveredTopic> TopicDiscovery::topics() const {
  std::lock_guard lock(mutex_);
  std::vector<DiscoveredTopic> out;
  for (const auto& [name, t] : topics_) out.push_back(t);
  return out;
}

std::optional<DiscoveredTopic> TopicDiscovery::wait_for(const std::string& topic,
                                                        std::chrono::duration<double> timeout) const {
  const auto end = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < end) {
    {
      std::lock_guard lock(mutex_);
      if (auto it = topics_.find(topic); it != topics_.end() && it->second.writers > 0) return it->second;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return std::nullopt;
}

namespace {

json point(double x, double y, double z) { return json::array({x, y, z}); }

json stamp(const builtin_interfaces::msg::dds_::Time_& t) {
  const TimeNs ns = static_cast<TimeNs>(t.sec()) * 1'000'000'000LL + t.nanosec();
  return {{"stamp", format_iso8601(ns)}, {"stamp_ns", ns}};
}

// One converter per type: the message → JSON, with the vessel where it has one.
json to_json_message(const msg::FusedState& m) {
  json j = to_json(from_message(m));
  j["vessel"] = m.vessel();
  return j;
}

json to_json_message(const msg::WaterQualitySample& m) {
  json params = json::object();
  for (const auto& p : m.parameters()) params[p.name()] = {{"value", p.value()}, {"unit", p.unit()}};
  return {{"vessel", m.vessel()}, {"sensor", m.sensor()},   {"seq", m.seq()},         {"t", format_iso8601(m.t_ns())},
          {"t_ns", m.t_ns()},     {"lat_deg", m.lat_deg()}, {"lon_deg", m.lon_deg()}, {"height_m", m.height_m()},
          {"h95_m", m.h95_m()},   {"v95_m", m.v95_m()},     {"flags", m.flags()},     {"filter", m.filter()},
          {"parameters", params}};
}

template <class Message>
json raw_measurement(const Message& m) {
  std::string why;
  auto measurement = from_message(m, why);
  if (!measurement) return {{"vessel", m.header().vessel()}, {"sensor", m.header().sensor()}, {"unusable", why}};
  measurement->header.sensor = m.header().sensor();
  measurement->header.seq = m.header().seq();
  measurement->header.t_receive_ns = m.header().t_receive_ns();
  json j = to_json(*measurement);
  j["vessel"] = m.header().vessel();
  return j;
}
json to_json_message(const msg::GnssFix& m) { return raw_measurement(m); }
json to_json_message(const msg::GnssVelocity& m) { return raw_measurement(m); }
json to_json_message(const msg::Imu& m) { return raw_measurement(m); }
json to_json_message(const msg::Attitude& m) { return raw_measurement(m); }
json to_json_message(const msg::DepthSounding& m) { return raw_measurement(m); }
json to_json_message(const msg::WaterSpeed& m) { return raw_measurement(m); }
json to_json_message(const msg::WaterCurrent& m) { return raw_measurement(m); }
json to_json_message(const msg::Quantity& m) {
  std::string why;
  auto measurement = from_message(m, why);
  if (!measurement) return {{"vessel", m.vessel()}, {"sensor", m.sensor()}, {"unusable", why}};
  measurement->header.sensor = m.sensor();
  measurement->header.seq = m.seq();
  json j = to_json(*measurement);
  j["vessel"] = m.vessel();
  return j;
}

json to_json_message(const msg::SensorDiagnostics& m) {
  return {{"vessel", m.vessel()},     {"sensor", m.sensor()},        {"t", format_iso8601(m.t_ns())},
          {"state", m.state()},       {"rate_hz", m.rate_hz()},      {"age_s", m.age_s()},
          {"messages", m.messages()}, {"bytes", m.bytes()},          {"parse_errors", m.parse_errors()},
          {"dropped", m.dropped()},   {"reconnects", m.reconnects()}};
}

json to_json_message(const msg::OutputDiagnostics& m) {
  return {{"vessel", m.vessel()},
          {"output", m.output()},
          {"t", format_iso8601(m.t_ns())},
          {"state", m.state()},
          {"written", m.written()},
          {"held", m.held()},
          {"lost", m.lost()},
          {"dropped", m.dropped()},
          {"errors", m.errors()},
          {"last_error", m.last_error()}};
}

json to_json_message(const msg::FilterDiagnostics& m) {
  json aiding = json::array();
  for (const auto& a : m.aiding())
    aiding.push_back({{"type", a.type()},
                      {"accepted", a.accepted()},
                      {"rejected", a.rejected()},
                      {"rejection_streak", a.rejection_streak()},
                      {"last_test_ratio", a.last_test_ratio()},
                      {"since_accepted_s", a.since_accepted_s()},
                      {"mean_nis_per_dof", a.mean_nis_per_dof()},
                      {"noise_scale", a.noise_scale()}});
  return {{"aiding", aiding},
          {"vessel", m.vessel()},
          {"filter", m.filter()},
          {"t", format_iso8601(m.t_ns())},
          {"last_state", m.last_state_t_ns() ? format_iso8601(m.last_state_t_ns()) : ""},
          {"states_out", m.states_out()},
          {"failures", m.failures()},
          {"status", m.status()},
          {"dead_reckoning", m.dead_reckoning()},
          {"faulty_inputs", m.faulty_inputs()},
          {"position_cov_trace_m2", m.position_cov_trace_m2()},
          {"h95_m", m.h95_m()},
          {"resets", m.resets()},
          {"since_reset_s", m.since_reset_s()},
          {"last_reset_reason", m.last_reset_reason()}};
}

json to_json_message(const ros2::OdometryMsg& m) {
  const auto& p = m.pose().pose();
  const auto& t = m.twist().twist();
  json j = stamp(m.header().stamp());
  j.update({{"frame_id", m.header().frame_id()},
            {"child_frame_id", m.child_frame_id()},
            {"position", point(p.position().x(), p.position().y(), p.position().z())},
            {"orientation_xyzw",
             json::array({p.orientation().x(), p.orientation().y(), p.orientation().z(), p.orientation().w()})},
            {"pose_covariance", m.pose().covariance()},
            {"linear", point(t.linear().x(), t.linear().y(), t.linear().z())},
            {"angular", point(t.angular().x(), t.angular().y(), t.angular().z())},
            {"twist_covariance", m.twist().covariance()}});
  return j;
}

json to_json_message(const ros2::NavSatFixMsg& m) {
  json j = stamp(m.header().stamp());
  j.update({{"frame_id", m.header().frame_id()},
            {"status", m.status().status()},
            {"service", m.status().service()},
            {"latitude", m.latitude()},
            {"longitude", m.longitude()},
            {"altitude", m.altitude()},
            {"position_covariance", m.position_covariance()},
            {"position_covariance_type", m.position_covariance_type()}});
  return j;
}

json to_json_message(const ros2::ImuMsg& m) {
  const auto& q = m.orientation();
  json j = stamp(m.header().stamp());
  j.update({{"frame_id", m.header().frame_id()},
            {"orientation_xyzw", json::array({q.x(), q.y(), q.z(), q.w()})},
            {"orientation_covariance", m.orientation_covariance()},
            {"angular_velocity", point(m.angular_velocity().x(), m.angular_velocity().y(), m.angular_velocity().z())},
            {"linear_acceleration",
             point(m.linear_acceleration().x(), m.linear_acceleration().y(), m.linear_acceleration().z())}});
  return j;
}

template <class Message, class PubSubType>
class TypedJsonReader : public JsonTopicReader {
 public:
  TypedJsonReader(dds::DomainParticipant& p, const std::string& topic, const TopicQos& qos, JsonSink sink)
      : reader_(p, topic, qos, [sink = std::move(sink)](const Message& m) { sink(to_json_message(m)); }) {}

 private:
  TopicReader<Message, PubSubType> reader_;
};

using Factory = std::function<std::unique_ptr<JsonTopicReader>(dds::DomainParticipant&, const std::string&,
                                                               const TopicQos&, JsonSink)>;

template <class Message, class PubSubType>
std::pair<std::string, Factory> entry() {
  return {PubSubType().getName(),
          [](dds::DomainParticipant& p, const std::string& topic, const TopicQos& qos,
             JsonSink sink) -> std::unique_ptr<JsonTopicReader> {
            return std::make_unique<TypedJsonReader<Message, PubSubType>>(p, topic, qos, std::move(sink));
          }};
}

const std::map<std::string, Factory>& factories() {
  static const std::map<std::string, Factory> f = {
      entry<msg::FusedState, msg::FusedStatePubSubType>(),
      entry<msg::WaterQualitySample, msg::WaterQualitySamplePubSubType>(),
      entry<msg::GnssFix, msg::GnssFixPubSubType>(),
      entry<msg::GnssVelocity, msg::GnssVelocityPubSubType>(),
      entry<msg::Imu, msg::ImuPubSubType>(),
      entry<msg::Attitude, msg::AttitudePubSubType>(),
      entry<msg::DepthSounding, msg::DepthSoundingPubSubType>(),
      entry<msg::WaterSpeed, msg::WaterSpeedPubSubType>(),
      entry<msg::WaterCurrent, msg::WaterCurrentPubSubType>(),
      entry<msg::Quantity, msg::QuantityPubSubType>(),
      entry<msg::SensorDiagnostics, msg::SensorDiagnosticsPubSubType>(),
      entry<msg::FilterDiagnostics, msg::FilterDiagnosticsPubSubType>(),
      entry<msg::OutputDiagnostics, msg::OutputDiagnosticsPubSubType>(),
      entry<ros2::OdometryMsg, nav_msgs::msg::dds_::Odometry_PubSubType>(),
      entry<ros2::NavSatFixMsg, sensor_msgs::msg::dds_::NavSatFix_PubSubType>(),
      entry<ros2::ImuMsg, sensor_msgs::msg::dds_::Imu_PubSubType>(),
  };
  return f;
}

}  // namespace

const std::vector<std::string>& readable_types() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const auto& [name, f] : factories()) n.push_back(name);
    return n;
  }();
  return names;
}

std::unique_ptr<JsonTopicReader> make_json_reader(dds::DomainParticipant& participant, const DiscoveredTopic& topic,
                                                  JsonSink sink) {
  auto it = factories().find(topic.type);
  if (it == factories().end())
    throw std::runtime_error("topic '" + topic.name + "' has type '" + topic.type +
                             "', which seafuse cannot read (not one of its own types)");
  // Ask for no more than the writers offer, so the reader always matches; a deep
  // history, so a burst or a transient-local backlog is not cut short.
  const TopicQos qos{.reliable = topic.reliable, .history_depth = 1000, .transient_local = topic.transient_local};
  return it->second(participant, topic.name, qos, std::move(sink));
}

}  // namespace sf
