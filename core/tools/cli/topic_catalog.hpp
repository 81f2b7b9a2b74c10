#pragma once
// What the command line knows about DDS topics: what is on the bus (from
// discovery), and how to read any of seafuse's types as JSON.

#include <chrono>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "config/topic_qos.hpp"
#include "dds/participant.hpp"

namespace sf {

/// A topic seen in discovery: its type and the QoS its writers offer.
struct DiscoveredTopic {
  std::string name;
  std::string type;
  int writers = 0;
  bool reliable = false;
  bool transient_local = false;
};

/// Hears every writer announced on the bus (give it to make_participant).
class TopicDiscovery : public eprosima::fastdds::dds::DomainParticipantListener {
 public:
  void on_publisher_discovery(eprosima::fastdds::dds::DomainParticipant*,
                              eprosima::fastrtps::rtps::WriterDiscoveryInfo&& info) override;
  std::vector<DiscoveredTopic> topics() const;
  /// Waits up to `timeout` for a writer of `topic`.
  std::optional<DiscoveredTopic> wait_for(const std::string& topic, std::chrono::duration<double> timeout) const;

 private:
  mutable std::mutex mutex_;
  std::map<std::string, DiscoveredTopic> topics_;
};

/// The DDS type names seafuse publishes (and `echo`/`record` can read).
const std::vector<std::string>& readable_types();

/// A reader that hands every sample on as JSON. Keep it alive while reading.
class JsonTopicReader {
 public:
  virtual ~JsonTopicReader() = default;
};
using JsonSink = std::function<void(nlohmann::json)>;

/// Throws std::runtime_error naming the type when seafuse cannot read it.
std::unique_ptr<JsonTopicReader> make_json_reader(eprosima::fastdds::dds::DomainParticipant& participant,
                                                  const DiscoveredTopic& topic, JsonSink sink);

}  // namespace sf
