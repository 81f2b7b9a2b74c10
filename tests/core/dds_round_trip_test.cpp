// A fused state, a sounding and keyed quantities through real Fast DDS
// participants on loopback, field by field.

#include <gtest/gtest.h>

#include <cmath>

#include <condition_variable>
#include <mutex>
#include <thread>

#include "dds/fused_state_topic.hpp"
#include "dds/measurement_topics.hpp"
#include "dds/participant.hpp"
#include "sf/iho_s44.hpp"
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
  for (int i = 0; i < 100 && (writer.matched() == 0 || reader.matched() == 0); ++i) std::this_thread::sleep_for(50ms);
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
    EXPECT_EQ(m.iho_s44_order(), iho_s44_name(iho_s44_order(m.h95_m(), std::nan(""))));
  }
}

// Waits until `done` holds for `received` (guarded by `mutex`), at most 5 s.
template <class T, class Done>
bool wait_for(std::mutex& mutex, std::condition_variable& cv, const std::vector<T>& received, Done done) {
  std::unique_lock lock(mutex);
  return cv.wait_for(lock, 5s, [&] { return done(received); });
}

TEST(DdsRoundTrip, QuantitiesAreInstancesOfTheirOwnPerSensorAndName) {
  const int domain = test::test_domain();
  auto pub = make_participant(DdsParticipantOptions::loopback(domain));
  auto sub = make_participant(DdsParticipantOptions::loopback(domain));
  // Keep-last 1, transient-local: a late joiner gets the newest sample of each instance.
  const TopicQos latest{.reliable = true, .history_depth = 1, .transient_local = true};
  QuantityWriter writer(*pub, "seafuse/test_boat/quantity", latest);
  for (int i = 0; i < 3; ++i) {
    Measurement m;
    m.header.sensor = "sounder";
    m.header.t_valid_ns = 1'000'000'000LL * i;
    m.header.seq = static_cast<std::uint64_t>(i);
    writer.write(to_message(m, Quantity{"water_temperature", "degC", {15.0 + i}, {}}, "test-boat"));
    writer.write(to_message(m, Quantity{"current_ne", "m/s", {0.1 * i, -0.2}, {0.01, 0.02}}, "test-boat"));
  }
  std::mutex mutex;
  std::condition_variable cv;
  std::vector<msg::Quantity> received;
  TopicReader<msg::Quantity, msg::QuantityPubSubType> reader(*sub, "seafuse/test_boat/quantity", latest,
                                                             [&](const msg::Quantity& q) {
                                                               std::lock_guard lock(mutex);
                                                               received.push_back(q);
                                                               cv.notify_all();
                                                             });
  ASSERT_TRUE(wait_for(mutex, cv, received, [](const auto& r) { return r.size() >= 2; }));
  std::this_thread::sleep_for(300ms);  // nothing more comes: one sample per instance
  std::lock_guard lock(mutex);
  ASSERT_EQ(received.size(), 2u) << "a keyless type would keep one sample for the whole topic";
  for (const auto& q : received) {
    std::string why;
    const auto m = from_message(q, why);
    ASSERT_TRUE(m) << why;
    const auto& got = std::get<Quantity>(m->data);
    EXPECT_EQ(q.seq(), 2u);  // the newest of its instance
    EXPECT_EQ(m->header.t_valid_ns, 2'000'000'000LL);
    if (got.name == "water_temperature") {
      EXPECT_EQ(got.values, std::vector<double>{17.0});
      EXPECT_EQ(got.unit, "degC");
    } else {
      EXPECT_EQ(got.name, "current_ne");
      EXPECT_EQ(got.values, (std::vector<double>{0.2, -0.2}));
      EXPECT_EQ(got.sigmas, (std::vector<double>{0.01, 0.02}));
    }
  }
}

TEST(DdsRoundTrip, ASoundingArrivesAsPublishedAndABrokenOneIsRefused) {
  Measurement m;
  m.header.t_valid_ns = 1781514000000000000;
  m.header.t_receive_ns = m.header.t_valid_ns + 50'000'000;
  const msg::DepthSounding sent = to_message(m, DepthSounding{12.6, 0.07, 0.5}, "test-boat");
  std::string why;
  const auto back = from_message(sent, why);
  ASSERT_TRUE(back) << why;
  const auto& d = std::get<DepthSounding>(back->data);
  EXPECT_EQ(d.depth_m, 12.6);
  EXPECT_EQ(d.sigma_m, 0.07);
  EXPECT_EQ(d.draft_m, 0.5);
  EXPECT_EQ(back->header.t_receive_ns, m.header.t_receive_ns);
  msg::DepthSounding broken = sent;
  broken.depth_m(-3.0);
  EXPECT_FALSE(from_message(broken, why));
  EXPECT_NE(why.find("negative"), std::string::npos) << why;
}

TEST(DdsRoundTrip, ASpeedLogReadingAndACurrentCrossTheBusWithTheirOptionalFields) {
  // Given a speed log's reading with a heading but no athwartships speed, and a
  // current measured at 2.5 m with a full covariance, published reliably,
  const int domain = test::test_domain();
  auto pub = make_participant(DdsParticipantOptions::loopback(domain));
  auto sub = make_participant(DdsParticipantOptions::loopback(domain));
  const TopicQos qos{.reliable = true, .history_depth = 1000, .transient_local = false};  // the topics' default
  std::mutex mutex;
  std::condition_variable cv;
  std::vector<msg::WaterSpeed> speeds;
  std::vector<msg::WaterCurrent> currents;
  TopicReader<msg::WaterSpeed, msg::WaterSpeedPubSubType> speed_reader(*sub, "seafuse/test_boat/water_speed", qos,
                                                                       [&](const msg::WaterSpeed& w) {
                                                                         std::lock_guard lock(mutex);
                                                                         speeds.push_back(w);
                                                                         cv.notify_all();
                                                                       });
  TopicReader<msg::WaterCurrent, msg::WaterCurrentPubSubType> current_reader(*sub, "seafuse/test_boat/water_current",
                                                                             qos, [&](const msg::WaterCurrent& c) {
                                                                               std::lock_guard lock(mutex);
                                                                               currents.push_back(c);
                                                                               cv.notify_all();
                                                                             });
  WaterSpeedWriter speed_writer(*pub, "seafuse/test_boat/water_speed", qos);
  WaterCurrentWriter current_writer(*pub, "seafuse/test_boat/water_current", qos);
  Eigen::Matrix3d cov;
  cov << 0.01, 0.002, 0, 0.002, 0.02, 0, 0, 0, 0.03;
  Measurement m;
  m.header.sensor = "log";
  m.header.t_valid_ns = 1781514000000000000;
  m.header.t_receive_ns = m.header.t_valid_ns + 20'000'000;
  for (int i = 0; i < 50 && (speed_writer.matched() == 0 || current_writer.matched() == 0); ++i)
    std::this_thread::sleep_for(100ms);
  // when each is written once,
  speed_writer.write(to_message(m, WaterSpeed{2.4, std::nullopt, 0.05, 271.5}, "test-boat"));
  current_writer.write(to_message(m, WaterCurrent{Eigen::Vector3d(0.3, -0.1, 0.0), cov, 2.5}, "test-boat"));
  // then each arrives once and converts back to what was sent, absent fields absent.
  {
    std::unique_lock lock(mutex);
    ASSERT_TRUE(cv.wait_for(lock, 5s, [&] { return !speeds.empty() && !currents.empty(); }));
  }
  std::string why;
  const auto speed = from_message(speeds.front(), why);
  ASSERT_TRUE(speed) << why;
  const auto& w = std::get<WaterSpeed>(speed->data);
  EXPECT_EQ(w.forward_mps, 2.4);
  EXPECT_FALSE(w.starboard_mps.has_value());
  EXPECT_EQ(w.sigma_mps, 0.05);
  EXPECT_EQ(w.heading_true_deg, 271.5);
  EXPECT_EQ(speed->header.t_receive_ns, m.header.t_receive_ns);
  EXPECT_EQ(speeds.front().header().sensor(), "log");
  const auto current = from_message(currents.front(), why);
  ASSERT_TRUE(current) << why;
  const auto& c = std::get<WaterCurrent>(current->data);
  EXPECT_EQ(c.v_ned_mps, Eigen::Vector3d(0.3, -0.1, 0.0));
  EXPECT_EQ(c.cov_ned_m2ps2, cov);  // row-major on the wire: the off-diagonal stays where it was
  EXPECT_EQ(c.depth_m, 2.5);
  // and a reading the SDK's contract refuses (a negative σ) is refused on arrival too.
  msg::WaterSpeed broken = speeds.front();
  broken.sigma_mps(-1.0);
  EXPECT_FALSE(from_message(broken, why));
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
