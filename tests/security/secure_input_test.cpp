// A vessel's DDS input on a secured link (authentication, access control,
// encryption). A feeder with a valid identity from the fleet's CA but no grant
// to publish the input topic cannot get a fix fused: its own stack refuses it
// the writer (Fast DDS applies its permissions locally), and a stack set to skip
// that check (its own governance without access control, as a tampered one
// would be) is not matched by the vessel at all, granted or not: the vessel
// takes only endpoints whose protections are its governance's. The fleet's
// publisher, with the grant, gets every fix fused: what stops the others is
// access control, not authentication. (Fast DDS also checks a remote writer's
// grant when it matches; isolating that check would take a modified stack.)

#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "config/vessel_config.hpp"
#include "dds/measurement_topics.hpp"
#include "dds/participant.hpp"
#include "run/runtime.hpp"
#include "test_pki.hpp"

namespace sf {
namespace {

using namespace std::chrono_literals;

constexpr int kFixes = 20;
const std::string kInputTopic = "seafuse/other_boat/gnss_fix";

msg::GnssFix fix(int i) {
  msg::GnssFix f;
  f.header().vessel("other_boat");
  f.header().sensor("gps");
  f.header().t_valid_ns(host_now_ns());
  f.header().seq(static_cast<unsigned long long>(i));
  f.lat_deg(46.5 + 1e-6 * i);
  f.lon_deg(6.6);
  f.height_m(420);
  f.fix(4);
  f.satellites(14);
  f.cov_ned_m2({0.0004, 0, 0, 0, 0.0009, 0, 0, 0, 0.0025});
  f.has_height(true);
  return f;
}

/// The fixes the vessel fused from a feeder with these security files, and
/// whether the feeder's writer ever matched the vessel's reader.
struct Outcome {
  std::uint64_t received = 0, states = 0;
  bool matched = false;
};

Outcome feed(const DdsSecurityOptions& feeder_security, int domain) {
  const auto& pki = test::TestPki::get();
  test::TempDir dir;
  const auto file = dir.write("boat.yaml", R"(vessel: x-boat
sensors:
  - name: remote_gps
    transport: {type: dds, link: secure, topic: )" +
                                               kInputTopic + R"(, kind: gnss_fix, sensor: gps}
filters:
  - {name: kf, plugin: linear_kf, inputs: [remote_gps]}
outputs:
  dds:
    - name: secure
      domain: )" + std::to_string(domain) + R"(
      interfaces: [127.0.0.1]
      peers: [127.0.0.1]
      security:
        identity_ca: )" + (pki / "ca.pem").string() +
                                               R"(
        certificate: )" + (pki / "subscriber.pem").string() +
                                               R"(
        private_key: )" + (pki / "subscriber.key").string() +
                                               R"(
        permissions_ca: )" + (pki / "ca.pem").string() +
                                               R"(
        governance: )" + (pki / "governance.p7s").string() +
                                               R"(
        permissions: )" + (pki / "permissions.p7s").string() +
                                               R"(
      topics: [{type: diagnostics}]
)");
  // Given a vessel whose GNSS input is a topic of its secured link,
  Runtime runtime(load_vessel_config(file));
  RunSummary summary;
  std::thread run([&] { summary = runtime.run(); });
  // when a feeder publishes fixes on that topic,
  DdsParticipantOptions options = DdsParticipantOptions::loopback(domain);
  options.security = feeder_security;
  Outcome outcome;
  {
    auto feeder = make_participant(options);
    GnssFixWriter writer(*feeder, kInputTopic, TopicQos{.reliable = true, .history_depth = 100});
    // Authentication and the handshake take a few seconds on a loaded machine.
    const auto deadline = std::chrono::steady_clock::now() + 10s;
    while (writer.matched() == 0 && std::chrono::steady_clock::now() < deadline) std::this_thread::sleep_for(20ms);
    outcome.matched = writer.matched() > 0;
    for (int i = 0; i < kFixes; ++i) {
      writer.write(fix(i));
      std::this_thread::sleep_for(50ms);
    }
    std::this_thread::sleep_for(500ms);  // the last through the reliable protocol and the queue
  }
  runtime.stop();
  run.join();
  outcome.received = summary.sensors.at(0).counters.messages;
  outcome.states = summary.filters.at(0).states_out;
  return outcome;
}

DdsSecurityOptions tampered_stack(const std::string& identity) {
  // The feeder's own governance has no read or write access control, so its
  // stack lets it create a writer its permissions do not grant, as a modified
  // stack would: whatever stops its samples must be the vessel's check.
  DdsSecurityOptions o = test::TestPki::get().options(identity);
  o.governance = test::TestPki::get() / "open-governance.p7s";
  return o;
}

TEST(SecureInput, TheFleetsPublisherWithTheGrantGetsEveryFixFused) {
  const Outcome o = feed(test::TestPki::get().options("publisher"), test::test_domain(52));
  EXPECT_TRUE(o.matched);
  EXPECT_EQ(o.received, static_cast<std::uint64_t>(kFixes));
  EXPECT_GT(o.states, 0u);
}

TEST(SecureInput, AFeederWhoseStackSkipsAccessControlIsNotMatchedGrantedOrNot) {
  for (const char* identity : {"feeder-intruder", "publisher"}) {
    const Outcome o = feed(tampered_stack(identity), test::test_domain(51));
    EXPECT_FALSE(o.matched) << identity;
    EXPECT_EQ(o.received, 0u) << identity;
    EXPECT_EQ(o.states, 0u) << identity;
  }
}

TEST(SecureInput, AFeederWithAValidIdentityButNoGrantCannotCreateAWriterOnTheInputTopic) {
  DdsParticipantOptions options = DdsParticipantOptions::loopback(test::test_domain(53));
  options.security = test::TestPki::get().options("feeder-intruder");
  auto feeder = make_participant(options);
  EXPECT_THROW(GnssFixWriter(*feeder, kInputTopic, TopicQos{.reliable = true}), std::runtime_error);
  // but its identity is good: the topic of its own boat it may publish.
  EXPECT_NO_THROW(GnssFixWriter(*feeder, "seafuse/intruder_boat/gnss_fix", TopicQos{.reliable = true}));
}

}  // namespace
}  // namespace sf
