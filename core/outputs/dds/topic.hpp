#pragma once
// A typed DDS writer and reader for one topic, over any fastddsgen-generated type.

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>

#include <fastcdr/exceptions/Exception.h>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/DataWriterListener.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include "config/topic_qos.hpp"

namespace sf {

namespace dds_detail {

eprosima::fastdds::dds::Topic* find_or_create_topic(eprosima::fastdds::dds::DomainParticipant& participant,
                                                    const std::string& name,
                                                    eprosima::fastdds::dds::TopicDataType* type);
void apply(eprosima::fastdds::dds::DataWriterQos& q, const TopicQos& qos);
void apply(eprosima::fastdds::dds::DataReaderQos& q, const TopicQos& qos);

}  // namespace dds_detail

/// A generated type support that never throws into Fast DDS. fastddsgen's
/// deserialize() catches only NotEnoughMemoryException: a payload with a bad
/// encapsulation, or a sequence longer than its bound, throws BadParamException
/// out of it, and on Fast DDS's thread that ends the process (found by the
/// dds_input fuzz target). Here any exception is a sample that cannot be read.
namespace dds_detail {
/// Samples GuardedType refused on this thread. Fast DDS decodes a sample inside
/// take_next_sample(), on the thread of the reader's listener, so a reader that
/// reads this before and after its take loop counts exactly its own.
inline thread_local std::uint64_t refused_on_this_thread = 0;
}  // namespace dds_detail

template <class PubSubType>
class GuardedType : public PubSubType {
 public:
  bool deserialize(eprosima::fastrtps::rtps::SerializedPayload_t* payload, void* data) override {
    bool decoded = false;
    try {
      decoded = PubSubType::deserialize(payload, data);
    } catch (const eprosima::fastcdr::exception::Exception&) {
    } catch (const std::exception&) {
    }
    if (!decoded) ++dds_detail::refused_on_this_thread;
    return decoded;
  }
};

/// Writes samples of one type to one topic. Not thread-safe: one thread owns it.
template <class Message, class PubSubType>
class TopicWriter {
 public:
  TopicWriter(eprosima::fastdds::dds::DomainParticipant& participant, const std::string& topic, const TopicQos& qos)
      : participant_(participant), listener_(matched_) {
    namespace dds = eprosima::fastdds::dds;
    topic_ = dds_detail::find_or_create_topic(participant, topic, new GuardedType<PubSubType>());
    publisher_ = participant.create_publisher(dds::PUBLISHER_QOS_DEFAULT);
    dds::DataWriterQos wqos = dds::DATAWRITER_QOS_DEFAULT;
    dds_detail::apply(wqos, qos);
    // A participant with a link cap (participant_links.hpp) holds all its writers
    // to it; only an asynchronous writer goes through a flow controller.
    if (const auto& controllers = participant.get_qos().flow_controllers(); !controllers.empty()) {
      wqos.publish_mode().kind = eprosima::fastdds::dds::ASYNCHRONOUS_PUBLISH_MODE;
      wqos.publish_mode().flow_controller_name = controllers.front()->name;
    }
    writer_ = publisher_ ? publisher_->create_datawriter(topic_, wqos, &listener_) : nullptr;
    if (writer_ == nullptr) throw std::runtime_error("cannot create DDS writer on '" + topic + "'");
  }
  ~TopicWriter() {
    publisher_->delete_datawriter(writer_);
    participant_.delete_publisher(publisher_);
  }
  TopicWriter(const TopicWriter&) = delete;
  TopicWriter& operator=(const TopicWriter&) = delete;

  void write(const Message& message) { writer_->write(const_cast<Message*>(&message)); }
  int matched() const { return matched_.load(); }
  /// Waits until every matched reader acknowledged every sample written (a
  /// reliable writer), for at most `seconds`; false when some are still unacknowledged.
  bool wait_for_acknowledgments(double seconds) {
    return writer_->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(seconds)) == ReturnCode_t::RETCODE_OK;
  }

 private:
  struct Listener : eprosima::fastdds::dds::DataWriterListener {
    explicit Listener(std::atomic<int>& m) : matched(m) {}
    void on_publication_matched(eprosima::fastdds::dds::DataWriter*,
                                const eprosima::fastdds::dds::PublicationMatchedStatus& s) override {
      matched = s.current_count;
    }
    std::atomic<int>& matched;
  };
  eprosima::fastdds::dds::DomainParticipant& participant_;
  std::atomic<int> matched_{0};
  Listener listener_;
  eprosima::fastdds::dds::Topic* topic_ = nullptr;
  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;
  eprosima::fastdds::dds::DataWriter* writer_ = nullptr;
};

/// Calls back, on a DDS thread, for every sample received on a topic (with its
/// SampleInfo: the writer's source timestamp, …, when asked for), and with the
/// number refused when samples arrive that cannot be decoded (GuardedType).
template <class Message, class PubSubType>
class TopicReader {
 public:
  using Callback = std::function<void(const Message&)>;
  using InfoCallback = std::function<void(const Message&, const eprosima::fastdds::dds::SampleInfo&)>;
  using RefusedCallback = std::function<void(std::uint64_t refused)>;
  TopicReader(eprosima::fastdds::dds::DomainParticipant& participant, const std::string& topic, const TopicQos& qos,
              Callback callback, RefusedCallback on_refused = {})
      : TopicReader(participant, topic, qos,
                    InfoCallback([c = std::move(callback)](const Message& m,
                                                           const eprosima::fastdds::dds::SampleInfo&) { c(m); }),
                    std::move(on_refused)) {}
  TopicReader(eprosima::fastdds::dds::DomainParticipant& participant, const std::string& topic, const TopicQos& qos,
              InfoCallback callback, RefusedCallback on_refused = {})
      : participant_(participant), listener_(matched_, std::move(callback), std::move(on_refused)) {
    namespace dds = eprosima::fastdds::dds;
    topic_ = dds_detail::find_or_create_topic(participant, topic, new GuardedType<PubSubType>());
    subscriber_ = participant.create_subscriber(dds::SUBSCRIBER_QOS_DEFAULT);
    dds::DataReaderQos rqos = dds::DATAREADER_QOS_DEFAULT;
    dds_detail::apply(rqos, qos);
    reader_ = subscriber_ ? subscriber_->create_datareader(topic_, rqos, &listener_) : nullptr;
    if (reader_ == nullptr) throw std::runtime_error("cannot create DDS reader on '" + topic + "'");
  }
  ~TopicReader() {
    // Detach the listener first, so no callback runs into a half-destroyed object.
    reader_->set_listener(nullptr);
    subscriber_->delete_datareader(reader_);
    participant_.delete_subscriber(subscriber_);
  }
  TopicReader(const TopicReader&) = delete;
  TopicReader& operator=(const TopicReader&) = delete;

  int matched() const { return matched_.load(); }

 private:
  struct Listener : eprosima::fastdds::dds::DataReaderListener {
    Listener(std::atomic<int>& m, InfoCallback c, RefusedCallback r)
        : matched(m), callback(std::move(c)), on_refused(std::move(r)) {}
    void on_subscription_matched(eprosima::fastdds::dds::DataReader*,
                                 const eprosima::fastdds::dds::SubscriptionMatchedStatus& s) override {
      matched = s.current_count;
    }
    void on_data_available(eprosima::fastdds::dds::DataReader* reader) override {
      Message sample;
      eprosima::fastdds::dds::SampleInfo info;
      const std::uint64_t refused_before = dds_detail::refused_on_this_thread;
      while (reader->take_next_sample(&sample, &info) == ReturnCode_t::RETCODE_OK)
        if (info.valid_data) callback(sample, info);
      const std::uint64_t refused = dds_detail::refused_on_this_thread - refused_before;
      if (refused > 0 && on_refused) on_refused(refused);
    }
    std::atomic<int>& matched;
    InfoCallback callback;
    RefusedCallback on_refused;
  };
  eprosima::fastdds::dds::DomainParticipant& participant_;
  std::atomic<int> matched_{0};
  Listener listener_;
  eprosima::fastdds::dds::Topic* topic_ = nullptr;
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
  eprosima::fastdds::dds::DataReader* reader_ = nullptr;
};

}  // namespace sf
