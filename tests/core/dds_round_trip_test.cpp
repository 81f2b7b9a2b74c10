// A fused state through real Fast DDS participants on loopback, field by field.

#include <gtest/gtest.h>

#include <condition_variable>
#include <mutex>
#include <thread>

#include "dds/fused_state_topic.hpp"
#include "dds/participant.hpp"
#include "temp_dir.hpp"

namespace sf {
namespace {

using namespace std::chrono_literals;

FusedState sample(int i) {
  FusedState s;
  s.filter = "kf";
  s.t_ns = 1781514000000000000 + i * 200'000'000LL;
  s.lat_deg = 46.49 + 1e-6 * i;
  s.lon_deg = 6.62 - 2e-6 * i;
  s.height_m = 421.5 + 0.01 * i;
  s.v_ned_mps = {2.0, -0.5 * i, 0.01};
  s.q_nb = Eigen::Quaterniond(Eigen::AngleAxisd(0.1 * i, Eigen::Vector3d::UnitZ()));
  s.rpy_deg = {0.5, -1.0, 5.7 * i};
  for (int r = 0; r < 9; ++r)
    for (int c = 0; c < 9; ++c) s.cov(r, c) = r == c ? 1.0 + r : 0.01 * (r + 1) * (c + 1);
  s.status = kPositionValid | kVelocityValid | (i % 2 ? std::uint32_t{kDeadReckoning} : 0u);
  s.faulty_inputs = static_cast<std::uint32_t>(i);
  return s;
}

TEST(DdsRoundTrip, EveryFieldArrivesAsPublished) {
  const int domain = test::test_domain();
  auto publisher_participant = make_participant(DdsParticipantOptions::loopback(domain));
  auto subscriber_participant = make_participant(DdsParticipantOptions::loopback(domain));
  const std::string topic = "seafuse/test_boat/state";
  const TopicQos reliable{true, 100};

  std::mutex mutex;
  std::condition_variable cv;
  std::vector<msg::FusedState> received;
  FusedStateReader reader(*subscriber_participant, topic, reliable, [&](const msg::FusedState& m) {
    std::lock_guard lock(mutex);
    received.push_back(m);
    cv.notify_all();
  });
  FusedStateWriter writer(*publisher_participant, topic, reliable);
  for (int i = 0; i < 100 && (writer.matched() == 0 || reader.matched() == 0); ++i)
    std::this_thread::sleep_for(50ms);
  ASSERT_EQ(writer.matched(), 1) << "no discovery over loopback within 5 s";

  const int n = 20;
  for (int i = 0; i < n; ++i) writer.write(to_message(sample(i), "test-boat"));
  {
    std::unique_lock lock(mutex);
    ASSERT_TRUE(cv.wait_for(lock, 5s, [&] { return received.size() == n; })) << received.size();
  }
  for (int i = 0; i < n; ++i) {
    const FusedState sent = sample(i);
    const msg::FusedState& m = received[i];
    EXPECT_EQ(m.vessel(), "test-boat");
    const FusedState got = from_message(m);
    EXPECT_EQ(got.filter, "kf");
    EXPECT_EQ(got.t_ns, sent.t_ns);
    EXPECT_EQ(got.lat_deg, sent.lat_deg);  // bit-exact: CDR carries IEEE doubles unchanged
    EXPECT_EQ(got.lon_deg, sent.lon_deg);
    EXPECT_EQ(got.height_m, sent.height_m);
    EXPECT_EQ(got.v_ned_mps, sent.v_ned_mps);
    EXPECT_EQ(got.q_nb.coeffs(), sent.q_nb.coeffs());
    EXPECT_EQ(got.rpy_deg, sent.rpy_deg);
    EXPECT_EQ(got.cov, sent.cov);
    EXPECT_EQ(got.status, sent.status);
    EXPECT_EQ(got.faulty_inputs, sent.faulty_inputs);
    EXPECT_EQ(m.h95_m(), horizontal_95_m(sent.cov.topLeftCorner<2, 2>()));
    EXPECT_EQ(m.v95_m(), vertical_95_m(sent.cov(2, 2)));
  }
}

TEST(DdsRoundTrip, ParticipantsOnAnotherDomainSeeNothing) {
  const int domain = test::test_domain(1);
  auto a = make_participant(DdsParticipantOptions::loopback(domain));
  auto b = make_participant(DdsParticipantOptions::loopback(domain == 229 ? 100 : domain + 1));
  std::atomic<int> count{0};
  FusedStateReader reader(*b, "t", TopicQos{}, [&](const msg::FusedState&) { ++count; });
  FusedStateWriter writer(*a, "t", TopicQos{});
  std::this_thread::sleep_for(1s);
  for (int i = 0; i < 10; ++i) writer.write(to_message(sample(i), "x"));
  std::this_thread::sleep_for(300ms);
  EXPECT_EQ(writer.matched(), 0);
  EXPECT_EQ(count, 0);
}

}  // namespace
}  // namespace sf
