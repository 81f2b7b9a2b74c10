// The water-quality topic keeps the survey for subscribers that join late.

#include <gtest/gtest.h>

#include <cmath>
#include <condition_variable>
#include <mutex>
#include <thread>

#include "dds/participant.hpp"
#include "dds/water_quality_topic.hpp"
#include "temp_dir.hpp"

namespace sf {
namespace {

using namespace std::chrono_literals;

GeoreferencedSample sample(int i) {
  GeoreferencedSample s;
  s.sensor = "sonde";
  s.seq = static_cast<std::uint64_t>(i);
  s.t_ns = 1781514000000000000 + i * 1'000'000'000LL;
  s.lat_deg = 46.49 + 1e-5 * i;
  s.lon_deg = 6.62;
  s.height_m = 420.9;
  s.sigma_north_m = s.sigma_east_m = 0.3;
  s.sigma_down_m = 1.1;
  s.h95_m = 0.73;
  s.v95_m = 2.2;
  s.flags = i % 3 == 0 ? std::uint32_t{kSampleDeadReckoning} : 0u;
  s.filter = "ekf";
  s.parameters = {{"temperature", "degC", 18.0 + 0.01 * i}, {"turbidity", "NTU", 2.0 + i}};
  return s;
}

TEST(DdsWaterQuality, ALateSubscriberReceivesTheSurveySoFar) {
  const int domain = test::test_domain(7);
  auto boat = make_participant(DdsParticipantOptions::loopback(domain));
  WaterQualityWriter writer(*boat, "seafuse/wq_test/water_quality", water_quality_qos(1000));
  // Given 50 samples published before any shore station exists,
  const int n = 50;
  for (int i = 0; i < n; ++i) writer.write(to_message(sample(i), "wq-boat"));
  std::this_thread::sleep_for(200ms);
  // when a station joins afterwards,
  auto shore = make_participant(DdsParticipantOptions::loopback(domain));
  std::mutex mutex;
  std::condition_variable cv;
  std::vector<GeoreferencedSample> received;
  WaterQualityReader reader(*shore, "seafuse/wq_test/water_quality", water_quality_qos(1000),
                            [&](const msg::WaterQualitySample& m) {
                              std::lock_guard lock(mutex);
                              EXPECT_EQ(m.vessel(), "wq-boat");
                              received.push_back(from_message(m));
                              cv.notify_all();
                            });
  // then it receives every earlier sample, in order, field by field.
  std::unique_lock lock(mutex);
  ASSERT_TRUE(cv.wait_for(lock, 10s, [&] { return received.size() == static_cast<std::size_t>(n); }))
      << "received " << received.size();
  for (int i = 0; i < n; ++i) {
    const GeoreferencedSample sent = sample(i), got = received[i];
    EXPECT_EQ(got.seq, sent.seq);
    EXPECT_EQ(got.t_ns, sent.t_ns);
    EXPECT_EQ(got.lat_deg, sent.lat_deg);
    EXPECT_EQ(got.h95_m, sent.h95_m);
    EXPECT_EQ(got.flags, sent.flags);
    ASSERT_EQ(got.parameters.size(), 2u);
    EXPECT_EQ(got.parameters[1].name, "turbidity");
    EXPECT_EQ(got.parameters[1].unit, "NTU");
    EXPECT_EQ(got.parameters[1].value, sent.parameters[1].value);
  }
}

TEST(DdsWaterQuality, EachSampleCarriesTheIhoOrderItsUncertaintyMeetsAtItsDepth) {
  // Given a sample 6 m uncertain (95 %, horizontally): beyond order 1a/1b's
  // fixed 5 m, so order 2 where no depth is known,
  GeoreferencedSample s = sample(0);
  s.h95_m = 6.0;
  s.parameters = {{"temperature", "degC", 18.0}};
  EXPECT_EQ(to_message(s, "boat").iho_s44_order(), "2");
  // and 1a/1b in 40 m of water (5 m + 5 % of 40 m = 7 m).
  s.parameters.push_back({"depth", "m", 40.0});
  EXPECT_EQ(to_message(s, "boat").iho_s44_order(), "1a/1b");
  s.h95_m = 0.73;
  EXPECT_EQ(to_message(s, "boat").iho_s44_order(), "exclusive");
  s.h95_m = std::nan("");  // no fix
  EXPECT_EQ(to_message(s, "boat").iho_s44_order(), "none");
}

}  // namespace
}  // namespace sf
