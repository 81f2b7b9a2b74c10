// outputs.dds: links, topics, their documented defaults, and every error with
// file:line:col.

#include <gtest/gtest.h>

#include "config/vessel_config.hpp"
#include "temp_dir.hpp"

namespace sf {
namespace {

constexpr const char* kHead = R"(vessel: test-boat
sensors:
  - name: gps_main
    plugin: topcon_gps
    transport: {type: replay, file: gps.nmea}
  - name: imu
    plugin: microstrain_gx2
    transport: {type: replay, file: gps.nmea}
filters:
  - {name: kf, plugin: linear_kf, inputs: [gps_main]}
  - {name: ekf, plugin: gps_ins_ekf, inputs: [gps_main, imu]}
)";

class DdsConfigTest : public ::testing::Test {
 protected:
  DdsConfigTest() { dir_.write("gps.nmea", ""); }

  VesselConfig load(const std::string& tail) { return load_vessel_config(dir_.write("boat.yaml", kHead + tail)); }
  /// The error without the file name ("line:col: message"), "" when it loads.
  std::string error_of(const std::string& tail) {
    try {
      load(tail);
    } catch (const ConfigError& e) {
      const std::string what = e.what();
      const std::string prefix = (dir_ / "boat.yaml").string() + ":";
      EXPECT_EQ(what.rfind(prefix, 0), 0u) << what;
      return what.substr(prefix.size());
    }
    return "";
  }
  test::TempDir dir_;
};

TEST_F(DdsConfigTest, EachTopicTypeGetsItsDocumentedDefaults) {
  const auto v = load(R"(outputs:
  dds:
    - topics:
        - {type: state}
        - {type: water_quality}
        - {type: diagnostics}
        - {type: gnss_fix}
        - {type: ros2_odom, filter: ekf}
)");
  ASSERT_EQ(v.dds.size(), 1u);
  const DdsLinkConfig& link = v.dds[0];
  EXPECT_EQ(link.name, "boat");
  EXPECT_EQ(link.participant.domain, 0);
  EXPECT_TRUE(link.participant.shared_memory);
  EXPECT_EQ(link.participant.max_bytes_per_s, 0);

  const auto* state = link.find(DdsTopicType::state);
  ASSERT_TRUE(state);
  EXPECT_EQ(state->name, "seafuse/test_boat/state");  // '-' is not portable in a topic name
  EXPECT_FALSE(state->qos.reliable);
  EXPECT_FALSE(state->qos.transient_local);
  EXPECT_EQ(state->qos.history_depth, 1);
  EXPECT_EQ(state->rate_hz, 0.0);

  const auto* wq = link.find(DdsTopicType::water_quality);
  EXPECT_TRUE(wq->qos.reliable);
  EXPECT_TRUE(wq->qos.transient_local);
  EXPECT_EQ(wq->qos.history_depth, 100000);

  const auto* diag = link.find(DdsTopicType::diagnostics);
  EXPECT_TRUE(diag->qos.reliable);
  EXPECT_TRUE(diag->qos.transient_local);
  EXPECT_EQ(diag->qos.history_depth, 1);
  EXPECT_EQ(diag->period_s, 1.0);

  EXPECT_EQ(link.find(DdsTopicType::gnss_fix)->name, "seafuse/test_boat/gnss_fix");

  const auto* odom = link.find(DdsTopicType::ros2_odom);
  EXPECT_EQ(odom->name, "rt/test_boat/odom");
  EXPECT_TRUE(odom->qos.reliable);  // serves ROS 2's default (reliable) subscriptions too
  EXPECT_EQ(odom->qos.history_depth, 10);
  EXPECT_EQ(odom->frame_id, "map");
  EXPECT_EQ(odom->child_frame_id, "base_link");
}

TEST_F(DdsConfigTest, EveryQosKeyIsRead) {
  const auto v = load(R"(outputs:
  dds:
    - topics:
        - {type: state, name: a/b, filter: ekf, rate_hz: 50, reliability: reliable, durability: transient_local,
           history_depth: 7, deadline_ms: 100, lifespan_ms: 250}
)");
  const auto& t = v.dds[0].topics[0];
  EXPECT_EQ(t.name, "a/b");
  EXPECT_EQ(t.filter, "ekf");
  EXPECT_EQ(t.rate_hz, 50.0);
  EXPECT_TRUE(t.qos.reliable);
  EXPECT_TRUE(t.qos.transient_local);
  EXPECT_EQ(t.qos.history_depth, 7);
  EXPECT_EQ(t.qos.deadline_ms, 100.0);
  EXPECT_EQ(t.qos.lifespan_ms, 250.0);
}

TEST_F(DdsConfigTest, AShoreLinkDefaultsToARadioLink) {
  const auto v = load(R"(outputs:
  dds:
    - name: shore
      profile: shore
      peers: [127.0.0.1]
      topics: [{type: state}, {type: diagnostics}]
)");
  const auto& link = v.dds[0];
  EXPECT_FALSE(link.participant.shared_memory);
  EXPECT_EQ(link.participant.max_bytes_per_s, 16000);
  EXPECT_EQ(link.find(DdsTopicType::state)->rate_hz, 1.0);
  EXPECT_EQ(link.find(DdsTopicType::diagnostics)->period_s, 5.0);
  // Behind the cap, keep-last 1 lost most states (dds_config.cpp): 10 by default.
  EXPECT_EQ(link.find(DdsTopicType::state)->qos.history_depth, 10);
  EXPECT_EQ(link.find(DdsTopicType::diagnostics)->qos.history_depth, 1);  // reliable: as on any link
}

TEST_F(DdsConfigTest, AShoreLinkCarriesGeoreferencedSoundings) {
  const auto v = load(R"(outputs:
  dds:
    - {name: shore, profile: shore, peers: [127.0.0.1], max_bytes_per_s: 0,
       topics: [{type: soundings}, {type: state, history_depth: 1}]}
)");
  const auto* soundings = v.dds[0].find(DdsTopicType::soundings);
  ASSERT_NE(soundings, nullptr);
  EXPECT_EQ(soundings->name, "seafuse/test_boat/soundings");
  EXPECT_TRUE(soundings->qos.reliable);
  EXPECT_TRUE(soundings->qos.transient_local);
  EXPECT_EQ(soundings->qos.history_depth, 100000);
  EXPECT_EQ(v.dds[0].find(DdsTopicType::state)->qos.history_depth, 1);
}

TEST_F(DdsConfigTest, ADdsSensorTakesMeasurementsFromALink) {
  const auto v = load_vessel_config(dir_.write("boat.yaml", R"(vessel: b
sensors:
  - name: remote_gps
    transport: {type: dds, link: boat, topic: seafuse/other/gnss_fix, kind: gnss_fix, sensor: gps}
filters:
  - {name: kf, plugin: linear_kf, inputs: [remote_gps]}
outputs:
  dds: [{topics: [{type: state}]}]
)"));
  const auto& t = v.sensors[0].transport;
  EXPECT_EQ(t.type, TransportConfig::Type::dds);
  EXPECT_EQ(t.dds_link, "boat");
  EXPECT_EQ(t.dds_topic, "seafuse/other/gnss_fix");
  EXPECT_EQ(t.dds_kind, MeasurementKind::gnss_fix);
  EXPECT_EQ(t.dds_sensor, "gps");
  EXPECT_TRUE(v.sensors[0].plugin.empty());
}

TEST_F(DdsConfigTest, ErrorsNameTheLineAndColumn) {
  EXPECT_EQ(error_of("outputs:\n  dds: {domain: 0}\n"),
            "13:8: outputs.dds: 'dds' is a list of links: write '- name: boat' … (one entry per DDS participant)");
  EXPECT_EQ(error_of("outputs:\n  dds:\n    - topics: [{type: stat}]\n"),
            "14:23: outputs.dds[0].topics[0].type: unknown value 'stat' (did you mean 'state'?)");
  EXPECT_EQ(error_of("outputs:\n  dds:\n    - topics: [{type: state, name: my-boat/state}]\n"),
            "14:36: outputs.dds[0].topics[0].name: is not a portable DDS topic name: use letters, digits, '_' "
            "and '/' only (Cyclone DDS and ROS 2 refuse '-')");
  EXPECT_EQ(error_of("outputs:\n  dds:\n    - topics: [{type: ros2_odom, filter: ekf, name: boat/odom}]\n"),
            "14:53: outputs.dds[0].topics[0].name: a ROS 2 topic's DDS name starts with 'rt/' (ROS 2 topic /x "
            "is DDS topic rt/x)");
  EXPECT_EQ(error_of("outputs:\n  dds:\n    - topics: [{type: ros2_odom}]\n"),
            "14:16: outputs.dds[0].topics[0]: missing required key 'filter'");
  EXPECT_EQ(error_of("outputs:\n  dds:\n    - topics: [{type: state, filter: ekff}]\n"),
            "14:38: outputs.dds[0].topics[0].filter: names no filter of this vessel (did you mean 'ekf'?)");
  EXPECT_EQ(error_of("outputs:\n  dds:\n    - topics: [{type: state}, {type: state}]\n"),
            "14:31: outputs.dds[0].topics[1]: topic 'seafuse/test_boat/state' is published twice on this link");
  EXPECT_EQ(error_of("outputs:\n  dds:\n    - {profile: shore, topics: [{type: state}]}\n"),
            "14:7: outputs.dds[0]: a shore link discovers by unicast: give 'peers' (the shore station's address) "
            "or 'discovery_servers'");
  EXPECT_EQ(error_of("outputs:\n  dds:\n    - topics: [{type: water_quality, rate_hz: 1}]\n"),
            "14:47: outputs.dds[0].topics[0].rate_hz: every water_quality sample is published (use period_s for "
            "diagnostics)");
}

TEST_F(DdsConfigTest, ALinksSecurityBlockIsReadAndItsFilesChecked) {
  // The block's own reader is tested in tests/security; here: that a link reads it.
  const std::string error = error_of(R"(outputs:
  dds:
    - topics: [{type: state}]
      security: {identity_ca: ca.pem, certificate: boat.pem, private_key: boat.key,
                 permissions_ca: ca.pem, governance: g.p7s, permissions: p.p7s}
)");
  EXPECT_EQ(error.rfind("15:31: outputs.dds[0].security.identity_ca: file ", 0), 0u) << error;
  EXPECT_NE(error.find("ca.pem"), std::string::npos) << error;
}

TEST_F(DdsConfigTest, ADdsSensorNeedsAnExistingLinkAndNoPlugin) {
  const std::string body = R"(vessel: b
sensors:
  - name: remote_gps
    transport: {type: dds, link: radio, topic: x/gnss_fix, kind: gnss_fix}
filters:
  - {name: kf, plugin: linear_kf, inputs: [remote_gps]}
outputs:
  dds: [{topics: [{type: state}]}]
)";
  try {
    load_vessel_config(dir_.write("boat.yaml", body));
    FAIL() << "a missing link must stop start-up";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("boat.yaml:4:16: transport: link 'radio' is not one of outputs.dds"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace sf
