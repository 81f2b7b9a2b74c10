// DDS as a transport: a GNSS receiver published by another vendor's DDS program
// (Cyclone, types from our IDL) is a sensor of the vessel: its fixes go through
// the queue into a filter, and appear among the measurements with their values.

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "MeasurementsPubSubTypes.h"
#include "child_process.hpp"
#include "config/vessel_config.hpp"
#include "dds/participant.hpp"
#include "dds/topic.hpp"
#include "run/runtime.hpp"
#include "temp_dir.hpp"

namespace sf {
namespace {

using test::Child;

TEST(DdsInput, ACycloneReceiversFixesAreFusedAsASensor) {
  const int domain = test::test_domain(31);
  test::TempDir dir;
  const auto file = dir.write("boat.yaml", R"(vessel: x-boat
sensors:
  - name: remote_gps
    transport: {type: dds, topic: seafuse/other_boat/gnss_fix, kind: gnss_fix, sensor: gps}
filters:
  - {name: kf, plugin: linear_kf, inputs: [remote_gps]}
outputs:
  dds:
    - {domain: )" + std::to_string(domain) + R"(, interfaces: [127.0.0.1], peers: [127.0.0.1], topics: [{type: state}]}
  files:
    - {type: jsonl, content: measurements, path: measurements.jsonl}
    - {type: jsonl, content: states, path: states.jsonl}
)");
  // Given a vessel whose GNSS sensor is a DDS topic,
  Runtime runtime(load_vessel_config(file));
  RunSummary summary;
  std::thread run([&] { summary = runtime.run(); });
  // when a Cyclone program publishes 20 fixes at 20 Hz,
  const int n = 20;
  Child publisher(std::string(SF_CYCLONE_GNSS_PUB) + " " + std::to_string(domain) + " seafuse/other_boat/gnss_fix " +
                  std::to_string(n) + " 20 20");
  const auto sent = publisher.lines();
  const int publisher_status = pclose(publisher.pipe.release());
  runtime.stop();
  run.join();
  ASSERT_EQ(publisher_status, 0) << "the Cyclone publisher found no reader or could not publish";
  ASSERT_EQ(sent.size(), static_cast<std::size_t>(n));

  // then the sensor received every one, with its time and values,
  ASSERT_EQ(summary.sensors.size(), 1u);
  EXPECT_EQ(summary.sensors[0].counters.messages, static_cast<std::uint64_t>(n));
  EXPECT_EQ(summary.sensors[0].counters.parse_errors, 0u);
  std::ifstream in(dir / "measurements.jsonl");
  std::vector<nlohmann::json> got;
  for (std::string line; std::getline(in, line);) got.push_back(nlohmann::json::parse(line));
  ASSERT_EQ(got.size(), static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    std::stringstream s(sent[static_cast<std::size_t>(i)]);
    int seq;
    long long t;
    double lat, lon, h;
    s >> seq >> t >> lat >> lon >> h;
    const auto& m = got[static_cast<std::size_t>(i)];
    EXPECT_EQ(m["sensor"], "remote_gps");
    EXPECT_EQ(m["seq"], i);
    EXPECT_EQ(m["t_valid_ns"].get<long long>(), t);
    EXPECT_EQ(m["lat_deg"].get<double>(), lat);
    EXPECT_EQ(m["lon_deg"].get<double>(), lon);
    EXPECT_EQ(m["height_m"].get<double>(), h);
    EXPECT_EQ(m["fix"], "rtk_fixed");
  }
  // and the filter made a state from each fix.
  ASSERT_EQ(summary.filters.size(), 1u);
  EXPECT_EQ(summary.filters[0].states_out, static_cast<std::uint64_t>(n));
}

TEST(DdsInput, MalformedSamplesFromACycloneWriterAreCountedAndNeverFused) {
  const int domain = test::test_domain(34);
  test::TempDir dir;
  const auto file =
      dir.write("boat.yaml", R"(vessel: x-boat
sensors:
  - name: remote_gps
    transport: {type: dds, topic: seafuse/other_boat/gnss_fix, kind: gnss_fix, sensor: gps}
filters:
  - {name: kf, plugin: linear_kf, inputs: [remote_gps]}
outputs:
  dds:
    - {domain: )" + std::to_string(domain) +
                                 R"(, interfaces: [127.0.0.1], peers: [127.0.0.1], topics: [{type: diagnostics}]}
  files:
    - {type: jsonl, content: measurements, path: measurements.jsonl}
)");
  // Given a vessel whose GNSS sensor is the DDS topic of sensor "gps",
  Runtime runtime(load_vessel_config(file));
  RunSummary summary;
  std::thread run([&] { summary = runtime.run(); });
  // when a Cyclone writer sends good fixes with a broken one between each two
  // (NaN, an infinite or negative or asymmetric covariance, latitude 100°, an
  // unknown fix type or geoid source, a 200 kB sensor name, another sensor's
  // name, a time an hour ahead, a time before 1970),
  const int n = 23;
  Child publisher(std::string(SF_CYCLONE_GNSS_PUB) + " " + std::to_string(domain) + " seafuse/other_boat/gnss_fix " +
                  std::to_string(n) + " 20 30 malformed");
  const auto sent = publisher.lines();
  const int publisher_status = pclose(publisher.pipe.release());
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // the last sample through the reorder window
  runtime.stop();
  run.join();
  ASSERT_EQ(publisher_status, 0) << "the Cyclone publisher found no reader or could not publish";
  ASSERT_EQ(sent.size(), static_cast<std::size_t>(n));
  std::vector<long long> good;  // their times of validity
  int broken = 0, not_ours = 0;
  for (const std::string& line : sent) {
    std::stringstream fields(line);
    std::string name;
    int seq;
    long long t;
    fields >> name >> seq >> t;
    if (name == "good") {
      good.push_back(t);
    } else if (name == "huge_sensor_name" || name == "other_sensor") {
      ++not_ours;  // another sensor's samples on the topic: not this one's, not an error
    } else {
      ++broken;
    }
  }
  ASSERT_EQ(good.size(), 12u);
  ASSERT_EQ(broken, 9);
  ASSERT_EQ(not_ours, 2);

  // then each broken sample is counted as a parse error of the sensor, with the
  // good ones all received (nothing after a broken one was held up),
  ASSERT_EQ(summary.sensors.size(), 1u);
  const SensorCounters& c = summary.sensors[0].counters;
  EXPECT_EQ(c.parse_errors, static_cast<std::uint64_t>(broken));
  EXPECT_EQ(c.messages, good.size());
  EXPECT_EQ(c.dropped_late + c.dropped_overflow, 0u);
  // the measurements are exactly the good ones,
  std::ifstream in(dir / "measurements.jsonl");
  std::vector<long long> got;
  for (std::string line; std::getline(in, line);) {
    const auto m = nlohmann::json::parse(line);
    got.push_back(m["t_valid_ns"].get<long long>());
    EXPECT_TRUE(std::isfinite(m["lat_deg"].get<double>()));
  }
  EXPECT_EQ(got, good);
  // and the filter fused only those.
  ASSERT_EQ(summary.filters.size(), 1u);
  EXPECT_EQ(summary.filters[0].states_out, good.size());
}

// A GnssFix type support that writes whatever bytes it is given as the
// serialized sample: a writer that puts garbage on the wire, which no conforming
// DDS library would (Fast DDS takes the type's bytes as they are).
class RawGnssFixType : public msg::GnssFixPubSubType {
 public:
  explicit RawGnssFixType(std::string bytes) : bytes_(std::move(bytes)) {}
  bool serialize(void*, eprosima::fastrtps::rtps::SerializedPayload_t* payload) override {
    std::memcpy(payload->data, bytes_.data(), bytes_.size());
    payload->length = static_cast<std::uint32_t>(bytes_.size());
    return true;
  }

 private:
  std::string bytes_;
};

TEST(DdsInput, AnUndecodableSampleDoesNotStopTheVessel) {
  namespace dds = eprosima::fastdds::dds;
  const int domain = test::test_domain(35);
  test::TempDir dir;
  const auto file =
      dir.write("boat.yaml", R"(vessel: x-boat
sensors:
  - name: remote_gps
    transport: {type: dds, topic: seafuse/other_boat/gnss_fix, kind: gnss_fix, sensor: gps}
filters:
  - {name: kf, plugin: linear_kf, inputs: [remote_gps]}
outputs:
  dds:
    - {domain: )" + std::to_string(domain) +
                                 R"(, interfaces: [127.0.0.1], peers: [127.0.0.1], topics: [{type: diagnostics}]}
)");
  // Given a vessel whose GNSS sensor is a DDS topic,
  Runtime runtime(load_vessel_config(file));
  RunSummary summary;
  std::thread run([&] { summary = runtime.run(); });
  // when writers send samples whose bytes cannot be decoded (an encapsulation
  // kind that does not exist, then a payload cut after its header); each has a
  // participant of its own, kept to the end,
  std::vector<decltype(make_participant(DdsParticipantOptions::loopback(domain)))> raw_participants;
  std::vector<dds::TypeSupport> raw_types;
  for (const std::string& bytes : {std::string("\x2c\x01\x00\x00\x0b\x00\x00\x00other_boat", 18),
                                   std::string("\x00\x01\x00\x00\xff\xff\xff\x7f", 8)}) {
    auto& raw_participant = raw_participants.emplace_back(make_participant(DdsParticipantOptions::loopback(domain)));
    dds::TypeSupport& type = raw_types.emplace_back(new RawGnssFixType(bytes));
    type.register_type(raw_participant.get());
    auto* topic =
        raw_participant->create_topic("seafuse/other_boat/gnss_fix", type.get_type_name(), dds::TOPIC_QOS_DEFAULT);
    ASSERT_NE(topic, nullptr);
    auto* publisher = raw_participant->create_publisher(dds::PUBLISHER_QOS_DEFAULT);
    dds::DataWriterQos qos = dds::DATAWRITER_QOS_DEFAULT;
    qos.reliability().kind = dds::RELIABLE_RELIABILITY_QOS;
    // Every sample kept until acknowledged: the default (keep the last 1) lets a
    // write replace one not yet sent, and the count would vary.
    qos.history().kind = dds::KEEP_ALL_HISTORY_QOS;
    auto* writer = publisher->create_datawriter(topic, qos);
    ASSERT_NE(writer, nullptr);
    dds::PublicationMatchedStatus matched;
    for (int i = 0; i < 500; ++i) {
      writer->get_publication_matched_status(matched);
      if (matched.current_count > 0) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    ASSERT_GT(matched.current_count, 0);
    msg::GnssFix unused;
    for (int i = 0; i < 3; ++i) writer->write(&unused);
    writer->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(2, 0));
  }
  // and then a Cyclone program publishes 10 good fixes,
  Child publisher(std::string(SF_CYCLONE_GNSS_PUB) + " " + std::to_string(domain) +
                  " seafuse/other_boat/gnss_fix 10 20 20");
  const auto sent = publisher.lines();
  const int publisher_status = pclose(publisher.pipe.release());
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  runtime.stop();
  run.join();
  for (auto& p : raw_participants) p->delete_contained_entities();
  // then the vessel ran on (the undecodable samples were never handed to it,
  // each counted as a parse error of the sensor) and fused every good fix.
  ASSERT_EQ(publisher_status, 0);
  ASSERT_EQ(sent.size(), 10u);
  EXPECT_EQ(summary.sensors.at(0).counters.messages, 10u);
  EXPECT_EQ(summary.sensors.at(0).counters.parse_errors, 6u);
  EXPECT_GT(summary.filters.at(0).states_out, 0u);
}

}  // namespace
}  // namespace sf
