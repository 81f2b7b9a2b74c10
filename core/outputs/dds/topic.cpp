#include "dds/topic.hpp"

namespace sf::dds_detail {

namespace dds = eprosima::fastdds::dds;

dds::Topic* find_or_create_topic(dds::DomainParticipant& participant, const std::string& name,
                                 dds::TopicDataType* type_support) {
  dds::TypeSupport type(type_support);
  // A second writer or reader of the type on the same participant reuses the registration.
  type.register_type(&participant);
  if (auto* existing = participant.find_topic(name, eprosima::fastrtps::Duration_t(0, 0))) return existing;
  dds::Topic* topic = participant.create_topic(name, type.get_type_name(), dds::TOPIC_QOS_DEFAULT);
  if (topic == nullptr) throw std::runtime_error("cannot create DDS topic '" + name + "'");
  return topic;
}

namespace {

template <class Qos>
void apply_common(Qos& q, const TopicQos& qos) {
  q.reliability().kind = qos.reliable ? dds::RELIABLE_RELIABILITY_QOS : dds::BEST_EFFORT_RELIABILITY_QOS;
  q.history().kind = dds::KEEP_LAST_HISTORY_QOS;
  q.history().depth = qos.history_depth;
  q.durability().kind = qos.transient_local ? dds::TRANSIENT_LOCAL_DURABILITY_QOS : dds::VOLATILE_DURABILITY_QOS;
  if (qos.deadline_ms > 0) q.deadline().period = eprosima::fastrtps::Duration_t(qos.deadline_ms * 1e-3);
  // A deep history needs resource limits to match (defaults cap at 5000 samples).
  // Fast DDS requires max_samples ≥ max_instances × max_samples_per_instance.
  constexpr int kMaxInstances = 16;  // vessels × filters or sensors on one topic
  q.resource_limits().max_instances = kMaxInstances;
  q.resource_limits().max_samples_per_instance = qos.history_depth;
  q.resource_limits().max_samples = kMaxInstances * qos.history_depth;
  q.resource_limits().allocated_samples = std::min(qos.history_depth, 1000);
}

}  // namespace

void apply(dds::DataWriterQos& q, const TopicQos& qos) {
  apply_common(q, qos);
  // A best-effort writer publishes synchronously: write() sends from the
  // output's own thread, which already stands between fusion and the network
  // (AsyncOutput). Fast DDS's asynchronous mode adds a thread hop and, on two
  // cores, put 4-5 ms on 2 % of the states, its sender thread busy all that time
  // in lock/unlock and writer lookups (docs/dds-interoperability.md). A reliable
  // writer stays asynchronous: synchronous, it waited 2 s for a reader killed
  // without a goodbye (LoadFaults test). A link cap needs the asynchronous mode
  // and sets it (TopicWriter).
  q.publish_mode().kind = qos.reliable ? dds::ASYNCHRONOUS_PUBLISH_MODE : dds::SYNCHRONOUS_PUBLISH_MODE;
  if (qos.lifespan_ms > 0) q.lifespan().duration = eprosima::fastrtps::Duration_t(qos.lifespan_ms * 1e-3);
}

void apply(dds::DataReaderQos& q, const TopicQos& qos) { apply_common(q, qos); }

}  // namespace sf::dds_detail
