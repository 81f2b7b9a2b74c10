// The shore radio link's cap: a participant with max_bytes_per_s never lets its
// writers send faster than that, measured by a real subscriber over UDP loopback.

#include <fastrtps/xmlparser/XMLProfileManager.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <mutex>
#include <thread>
#include <vector>

#include "dds/fused_state_topic.hpp"
#include "dds/participant.hpp"
#include "dds/participant_links.hpp"
#include "temp_dir.hpp"

namespace sf {
namespace {

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

constexpr long long kCapBytesPerS = 20000;
// The writer's history holds everything it writes, so nothing is overwritten
// before the capped link has carried it (at the cap, ≈ 190 s of data).
constexpr int kHistory = 4000;
// Received rates are measured over this window from the first arrival.
constexpr double kWindowS = 4.0;
// Loopback delivery delay, which can move a burst into the window (generous).
constexpr double kDeliveryJitterS = 0.05;

msg::FusedState state(int i) {
  FusedState s;
  s.filter = "ekf";
  s.t_ns = 1781514000000000000 + i * 10'000'000LL;
  s.lat_deg = 46.49 + 1e-7 * i;
  s.lon_deg = 6.62;
  s.height_m = 421.5;
  s.rpy_deg = {0.3, -0.2, 0.01 * i};
  for (int r = 0; r < 9; ++r) s.cov(r, r) = 0.1 * (r + 1);
  s.status = kPositionValid | kVelocityValid;
  return to_message(s, "shore-link");
}

int index_of(const msg::FusedState& m) { return static_cast<int>((m.t_ns() - 1781514000000000000) / 10'000'000LL); }

std::uint32_t serialized_size(const msg::FusedState& m) {
  msg::FusedStatePubSubType type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.m_typeSize);
  EXPECT_TRUE(type.serialize(const_cast<msg::FusedState*>(&m), &payload));
  return payload.length;
}

struct Measured {
  double payload_bytes_per_s = 0;
  double span_s = 0;
  int samples_in_window = 0;
  int received = 0;
  int written = 0;
  bool in_order_without_gaps = true;
};

// A writer participant (capped when cap > 0) writes as fast as it can; a reader
// participant records when each sample arrives. UDP only (no shared memory), so
// the bytes go through the transport the radio would carry.
Measured run(int domain, long long cap) {
  // Fast DDS hands samples between participants of one process directly, past the
  // transports and the flow controller: the cap would not be seen at all. A shore
  // station is another machine, so turn that off (for this test process).
  eprosima::fastrtps::LibrarySettingsAttributes library;
  library.intraprocess_delivery = eprosima::fastrtps::INTRAPROCESS_OFF;
  eprosima::fastrtps::xmlparser::XMLProfileManager::library_settings(library);
  DdsParticipantOptions options = DdsParticipantOptions::loopback(domain);
  options.shared_memory = false;
  auto shore = make_participant(options);
  options.max_bytes_per_s = cap;
  auto vessel = make_participant(options);
  const std::string topic = "seafuse/link_test/state";
  const TopicQos qos{true, kHistory};

  std::mutex mutex;
  std::vector<std::pair<Clock::time_point, int>> arrivals;
  arrivals.reserve(kHistory);
  FusedStateReader reader(*shore, topic, qos, [&](const msg::FusedState& m) {
    const auto now = Clock::now();
    std::lock_guard lock(mutex);
    arrivals.emplace_back(now, index_of(m));
  });
  FusedStateWriter writer(*vessel, topic, qos);
  for (int i = 0; i < 200 && (writer.matched() == 0 || reader.matched() == 0); ++i) std::this_thread::sleep_for(50ms);
  EXPECT_EQ(writer.matched(), 1) << "no discovery over loopback within 10 s";

  Measured out;
  // As fast as it can: write() only queues (asynchronous publication).
  const auto start = Clock::now();
  for (; out.written < kHistory && Clock::now() - start < 5s; ++out.written) writer.write(state(out.written));
  // Until the window has passed, or everything has arrived.
  for (auto t = Clock::now(); Clock::now() - t < 10s; std::this_thread::sleep_for(20ms)) {
    std::lock_guard lock(mutex);
    if (static_cast<int>(arrivals.size()) == out.written) break;
    if (!arrivals.empty() && Clock::now() - arrivals.front().first > 1.1 * kWindowS * 1s) break;
  }

  std::lock_guard lock(mutex);
  out.received = static_cast<int>(arrivals.size());
  if (arrivals.empty()) return out;
  const auto first = arrivals.front().first;
  const auto window_end = first + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(kWindowS));
  for (std::size_t k = 0; k < arrivals.size(); ++k) {
    if (arrivals[k].second != static_cast<int>(k)) out.in_order_without_gaps = false;
    if (arrivals[k].first <= window_end) ++out.samples_in_window;
  }
  // The window ends at the last arrival when everything came sooner (no cap).
  const auto end = std::min(window_end, arrivals.back().first);
  out.span_s = std::chrono::duration<double>(end - first).count();
  const double bytes = static_cast<double>(out.samples_in_window) * serialized_size(state(0));
  out.payload_bytes_per_s = out.span_s > 0 ? bytes / out.span_s : 0;
  return out;
}

TEST(LinkCap, ThePeriodIsShortButCarriesSeveralStates) {
  // Given caps from a slow radio to a fast link,
  for (long long cap : {1000LL, 20000LL, 100000LL, 1000000LL, 50000000LL}) {
    // when each becomes a flow controller,
    const auto d = link_cap_descriptor(cap);
    // then it is FIFO, named for the writers, never above the cap on average and
    // less than a byte per period below it,
    EXPECT_STREQ(d.name, kLinkCapFlowController);
    EXPECT_EQ(d.scheduler, eprosima::fastdds::rtps::FlowControllerSchedulerPolicy::FIFO);
    const double rate = d.max_bytes_per_period * 1000.0 / static_cast<double>(d.period_ms);
    EXPECT_LE(rate, static_cast<double>(cap)) << cap;
    EXPECT_GE(rate, static_cast<double>(cap) - 1000.0 / static_cast<double>(d.period_ms)) << cap;
    // between 20 ms and 1 s, and a period carries 4 KiB unless it is already 1 s long.
    EXPECT_GE(d.period_ms, 20u);
    EXPECT_LE(d.period_ms, 1000u);
    if (d.period_ms < 1000) {
      EXPECT_GE(d.max_bytes_per_period, 4096) << cap;
    }
  }
  EXPECT_THROW(link_cap_descriptor(0), std::invalid_argument);
}

TEST(LinkCap, ASubscriberNeverReceivesFasterThanTheCap) {
  // Given a vessel participant capped at 20 kB/s and a writer that queues 4000
  // fused states (≈ 3.3 MB) at once,
  const Measured m = run(test::test_domain(31), kCapBytesPerS);
  ASSERT_GT(m.received, 0) << "nothing arrived through the capped link";
  // then over a 4 s window the payload rate received stays under the cap plus what
  // the controller's bursts allow: each period (≥ period_ms long) sends at most its
  // allowance B, so a window of W s holds at most cap × (W + jitter) + 2B bytes of
  // RTPS messages, which include the payloads and their headers.
  const auto d = link_cap_descriptor(kCapBytesPerS);
  const double tolerance =
      (2.0 * d.max_bytes_per_period + kCapBytesPerS * kDeliveryJitterS) / (kCapBytesPerS * kWindowS);
  std::printf(
      "[ measured ] capped at %lld B/s (%d B every %llu ms): %.0f B/s of payload over %.2f s "
      "(%d states); upper bound %.0f B/s\n",
      kCapBytesPerS, d.max_bytes_per_period, static_cast<unsigned long long>(d.period_ms), m.payload_bytes_per_s,
      m.span_s, m.samples_in_window, kCapBytesPerS * (1 + tolerance));
  RecordProperty("capped_payload_bytes_per_s", static_cast<int>(m.payload_bytes_per_s));
  EXPECT_NEAR(m.span_s, kWindowS, 0.1) << "the link should have been busy for the whole window";
  EXPECT_LE(m.payload_bytes_per_s, kCapBytesPerS * (1 + tolerance));
  // and something flows: at least half the cap arrives as payload (headers and the
  // allowance's unusable remainder take ≈ 20 %).
  EXPECT_GE(m.payload_bytes_per_s, 0.5 * kCapBytesPerS);
  // Reliable, with a history that drops nothing: the states arrive in order, none lost.
  EXPECT_TRUE(m.in_order_without_gaps);
}

TEST(LinkCap, WithoutTheCapTheSameMeasureSeesAFarHigherRate) {
  // Given the same writer and reader with no cap (the control: the measure above
  // would fail if the cap were not applied),
  const Measured m = run(test::test_domain(32), 0);
  ASSERT_GT(m.received, 0);
  std::printf("[ measured ] uncapped: %.0f B/s of payload over %.3f s (%d of %d states)\n", m.payload_bytes_per_s,
              m.span_s, m.samples_in_window, m.written);
  RecordProperty("uncapped_payload_bytes_per_s", static_cast<int>(m.payload_bytes_per_s));
  // then the rate is at least ten times the capped bound.
  EXPECT_GT(m.payload_bytes_per_s, 10.0 * 1.2 * kCapBytesPerS);
  EXPECT_EQ(m.received, m.written) << "reliable, and the reader's history holds them all";
}

}  // namespace
}  // namespace sf
