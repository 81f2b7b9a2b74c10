// DDS-Security between loopback participants (governance: no unauthenticated
// participants, join access control, everything encrypted): the fleet's
// subscriber receives every sample; a participant without security, or one whose
// certificate comes from another CA, receives nothing.

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "dds/fused_state_topic.hpp"
#include "dds/participant.hpp"
#include "test_pki.hpp"

namespace sf {
namespace {

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

constexpr int kSamples = 20;
const std::string kTopic = "seafuse/secure_boat/state";
// Reliable and transient local: an outsider matched even late would still be
// handed every sample written so far, so "nothing received" means "not matched".
const TopicQos kQos{.reliable = true, .history_depth = 100, .transient_local = true};

FusedState sample(int i) {
  FusedState s;
  s.filter = "ekf";
  s.t_ns = 1781514000000000000 + i * 100'000'000LL;
  s.lat_deg = 46.49 + 1e-6 * i;
  s.lon_deg = 6.62 - 2e-6 * i;
  s.height_m = 421.5 + 0.01 * i;
  s.v_ned_mps = {1.5, -0.1 * i, 0.02};
  s.status = kPositionValid | kVelocityValid;
  s.faulty_inputs = static_cast<std::uint32_t>(i);
  return s;
}

// Samples arriving on a DDS thread, waited for on the test's thread.
class Inbox {
 public:
  void add(const msg::FusedState& m) {
    std::lock_guard lock(mutex_);
    samples_.push_back(m);
    cv_.notify_all();
  }
  bool wait_for(std::size_t n, std::chrono::milliseconds timeout) {
    std::unique_lock lock(mutex_);
    return cv_.wait_for(lock, timeout, [&] { return samples_.size() >= n; });
  }
  std::vector<msg::FusedState> samples() const {
    std::lock_guard lock(mutex_);
    return samples_;
  }

 private:
  mutable std::mutex mutex_;
  std::condition_variable cv_;
  std::vector<msg::FusedState> samples_;
};

// Loopback only (the network rule), secured when `security` is given.
ParticipantPtr participant(int domain, std::optional<DdsSecurityOptions> security) {
  DdsParticipantOptions options = DdsParticipantOptions::loopback(domain);
  options.security = std::move(security);
  return make_participant(options);
}

// Polls a condition that another thread makes true; false when time runs out.
template <class Condition>
bool eventually(Condition condition, std::chrono::milliseconds timeout) {
  const auto deadline = Clock::now() + timeout;
  while (!condition()) {
    if (Clock::now() > deadline) return false;
    std::this_thread::sleep_for(20ms);
  }
  return true;
}

void expect_published_values(const std::vector<msg::FusedState>& received) {
  ASSERT_EQ(received.size(), static_cast<std::size_t>(kSamples));
  for (int i = 0; i < kSamples; ++i) {
    const FusedState sent = sample(i);
    const FusedState got = from_message(received[i]);
    EXPECT_EQ(received[i].vessel(), "secure-boat");
    EXPECT_EQ(got.filter, "ekf");
    EXPECT_EQ(got.t_ns, sent.t_ns);
    EXPECT_EQ(got.lat_deg, sent.lat_deg);
    EXPECT_EQ(got.lon_deg, sent.lon_deg);
    EXPECT_EQ(got.height_m, sent.height_m);
    EXPECT_EQ(got.v_ned_mps, sent.v_ned_mps);
    EXPECT_EQ(got.status, sent.status);
    EXPECT_EQ(got.faulty_inputs, sent.faulty_inputs);
  }
}

// A third participant on the same domain and topic as the boat and the shore.
struct Outsider {
  std::optional<DdsSecurityOptions> security;  ///< nullopt: no DDS-Security at all
};

struct Outcome {
  std::vector<msg::FusedState> shore;
  std::size_t outsider_samples = 0;
  int outsider_matched = 0;
  int writer_matched = 0;
};

// The boat writes kSamples states once the shore has matched. An outsider is
// then given the time the shore needed to receive everything (from the start,
// discovery included), twice over and at least 3 s, to receive any.
Outcome publish(int domain, const DdsSecurityOptions& boat_security, const DdsSecurityOptions& shore_security,
                const std::optional<Outsider>& outsider = std::nullopt) {
  const auto start = Clock::now();
  auto boat = participant(domain, boat_security);
  auto shore = participant(domain, shore_security);
  ParticipantPtr outsider_participant = outsider ? participant(domain, outsider->security) : nullptr;

  Inbox shore_inbox, outsider_inbox;
  FusedStateReader shore_reader(*shore, kTopic, kQos, [&](const msg::FusedState& m) { shore_inbox.add(m); });
  std::optional<FusedStateReader> outsider_reader;
  if (outsider_participant) {
    outsider_reader.emplace(*outsider_participant, kTopic, kQos,
                            [&](const msg::FusedState& m) { outsider_inbox.add(m); });
  }
  FusedStateWriter writer(*boat, kTopic, kQos);

  Outcome outcome;
  // Secure discovery includes the authentication handshake: allow it time.
  if (!eventually([&] { return writer.matched() >= 1 && shore_reader.matched() == 1; }, 30s)) {
    ADD_FAILURE() << "the boat and the shore did not match within 30 s. Fast DDS 2.9 never reuses "
                     "participant ids within a process and loopback unicast discovery probes ids 0-3 "
                     "only: run each test case in its own process, as ctest does";
    return outcome;
  }
  for (int i = 0; i < kSamples; ++i) writer.write(to_message(sample(i), "secure-boat"));
  if (!shore_inbox.wait_for(kSamples, 10s))
    ADD_FAILURE() << "the shore received " << shore_inbox.samples().size() << " of " << kSamples;
  const auto shore_took = Clock::now() - start;

  if (outsider_participant) std::this_thread::sleep_for(std::max<Clock::duration>(3s, 2 * shore_took));
  outcome.shore = shore_inbox.samples();
  outcome.outsider_samples = outsider_inbox.samples().size();
  outcome.outsider_matched = outsider_reader ? outsider_reader->matched() : 0;
  outcome.writer_matched = writer.matched();
  return outcome;
}

TEST(SecureDelivery, AnAuthorisedSubscriberReceivesEverySampleWithItsValues) {
  const auto& pki = test::TestPki::get();
  // Given a boat and a shore station with certificates from the fleet's CA
  // When the boat publishes
  const Outcome outcome = publish(test::test_domain(21), pki.options("publisher"), pki.options("subscriber"));
  // Then the shore receives every sample, as published
  expect_published_values(outcome.shore);
  EXPECT_EQ(outcome.writer_matched, 1);
}

TEST(SecureDelivery, AnUnauthenticatedSubscriberReceivesNothing) {
  const auto& pki = test::TestPki::get();
  // Given a participant without DDS-Security reading the same topic on the same domain
  // When the boat publishes and the shore has received everything
  const Outcome outcome =
      publish(test::test_domain(22), pki.options("publisher"), pki.options("subscriber"), Outsider{std::nullopt});
  expect_published_values(outcome.shore);
  // Then the unauthenticated reader has matched nothing and received nothing
  EXPECT_EQ(outcome.outsider_samples, 0u);
  EXPECT_EQ(outcome.outsider_matched, 0);
  EXPECT_EQ(outcome.writer_matched, 1);  // the shore only
}

TEST(SecureDelivery, ASubscriberWithACertificateFromAnotherCaReceivesNothing) {
  const auto& pki = test::TestPki::get();
  // Given an intruder whose files are consistent in their own world (another CA,
  // which signed its governance and permissions too) and whose certificate even
  // claims the shore's subject name: its participant is created, and
  // check_security_files cannot tell it is not ours
  // When the boat publishes and the shore has received everything
  const Outcome outcome = publish(test::test_domain(23), pki.options("publisher"), pki.options("subscriber"),
                                  Outsider{pki.options("intruder", "other-ca")});
  expect_published_values(outcome.shore);
  // Then the intruder fails authentication: it matches nothing and receives nothing
  EXPECT_EQ(outcome.outsider_samples, 0u);
  EXPECT_EQ(outcome.outsider_matched, 0);
  EXPECT_EQ(outcome.writer_matched, 1);
}

TEST(SecureDelivery, AnIdentityCaWithoutDigitalSignatureWorks) {
  // Given identity certificates from a CA whose keyUsage lacks digitalSignature,
  // with governance and permissions signed by a CA that has it: the keyUsage
  // trap is the S/MIME signer's alone, so check_security_files accepts this
  const auto& pki = test::TestPki::get();
  auto with_fleet_documents = [&](DdsSecurityOptions o) {
    o.permissions_ca = pki / "ca.pem";
    o.governance = pki / "governance.p7s";
    o.permissions = pki / "permissions.p7s";
    return o;
  };
  // When the boat publishes, Then the shore receives every sample
  const Outcome outcome =
      publish(test::test_domain(24), with_fleet_documents(pki.options("no-digsig-publisher", "no-digsig-ca")),
              with_fleet_documents(pki.options("no-digsig-subscriber", "no-digsig-ca")));
  expect_published_values(outcome.shore);
}

}  // namespace
}  // namespace sf
