// Fast DDS (seafuse) → Eclipse Cyclone DDS: a client from another vendor, with
// types compiled by its own IDL compiler, receives our topics with every field
// intact.

#include <gtest/gtest.h>

#include <cmath>

#include <atomic>
#include <cstdio>
#include <memory>
#include <sstream>
#include <thread>

#include "child_process.hpp"
#include "dds/fused_state_topic.hpp"
#include "dds/participant.hpp"
#include "dds/water_quality_topic.hpp"
#include "sf/iho_s44.hpp"
#include "temp_dir.hpp"

namespace sf {
namespace {

using namespace std::chrono_literals;

using test::Child;

FusedState state(int i) {
  FusedState s;
  s.filter = "ekf";
  s.t_ns = 1781514000000000000 + i * 10'000'000LL;
  s.lat_deg = 46.49 + 1.234567e-7 * i;
  s.lon_deg = 6.62 - 3.3e-8 * i;
  s.height_m = 421.5 + 1.0 / 3.0;
  s.v_ned_mps = {2.0, -0.1 * i, 1e-3};
  s.q_nb = Eigen::Quaterniond(Eigen::AngleAxisd(0.01 * i, Eigen::Vector3d(0.1, 0.2, 0.97).normalized()));
  s.rpy_deg = {0.3, -0.2, 0.7 * i};
  for (int r = 0; r < 9; ++r)
    for (int c = 0; c < 9; ++c) s.cov(r, c) = r == c ? 0.1 * (r + 1) : 1e-3 * (r + c);
  s.status = kPositionValid | kVelocityValid | kAttitudeValid | kHeadingValid;
  s.faulty_inputs = i % 4;
  return s;
}

TEST(CycloneInterop, ACycloneSubscriberReceivesTheFusedStateFieldByField) {
  const int domain = test::test_domain(11);
  const int n = 20;
  Child echo(std::string(SF_CYCLONE_ECHO) + " state " + std::to_string(domain) + " seafuse/x_boat/state " +
             std::to_string(n) + " 20");
  auto participant = make_participant(DdsParticipantOptions::loopback(domain));
  FusedStateWriter writer(*participant, "seafuse/x_boat/state", TopicQos{true, 100, false});
  ASSERT_EQ(echo.line(), "matched") << "the Cyclone reader found no writer over loopback within 20 s";
  // A volatile reader gets what is written once both sides have matched, and
  // Cyclone may still drop the first samples it sees before the writer's first
  // heartbeat; so publish at 100 Hz until the reader has its n samples, and
  // identify each received sample by its time.
  std::atomic<bool> done{false};
  std::thread publisher([&] {
    for (int i = 0; i < 2000 && !done; ++i) {
      writer.write(to_message(state(i), "x-boat"));
      std::this_thread::sleep_for(10ms);
    }
  });
  const auto lines = echo.lines();
  done = true;
  publisher.join();
  ASSERT_EQ(lines.size(), static_cast<std::size_t>(n));
  long long previous = -1;
  for (const auto& line : lines) {
    std::stringstream in(line);
    std::string vessel, filter;
    long long t;
    in >> vessel >> filter >> t;
    const long long i = (t - state(0).t_ns) / 10'000'000LL;
    ASSERT_GT(i, previous) << "samples arrive once each, in order";
    previous = i;
    const FusedState sent = state(static_cast<int>(i));
    EXPECT_EQ(vessel, "x-boat");
    EXPECT_EQ(filter, "ekf");
    EXPECT_EQ(t, sent.t_ns);
    std::vector<double> v;
    for (double x; v.size() < 3 + 3 + 4 + 3 + 81 + 2 && in >> x;) v.push_back(x);
    std::string order;
    unsigned status, faulty;
    in >> order >> status >> faulty;
    ASSERT_EQ(v.size(), 96u);
    // %.17g prints doubles exactly: every field must be bit-identical.
    EXPECT_EQ(v[0], sent.lat_deg);
    EXPECT_EQ(v[1], sent.lon_deg);
    EXPECT_EQ(v[2], sent.height_m);
    for (int k = 0; k < 3; ++k) EXPECT_EQ(v[3 + k], sent.v_ned_mps[k]);
    EXPECT_EQ(v[6], sent.q_nb.w());
    EXPECT_EQ(v[7], sent.q_nb.x());
    for (int k = 0; k < 3; ++k) EXPECT_EQ(v[10 + k], sent.rpy_deg[k]);
    for (int k = 0; k < 81; ++k) EXPECT_EQ(v[13 + k], sent.cov(k / 9, k % 9)) << "cov[" << k << "]";
    EXPECT_EQ(v[94], horizontal_95_m(sent.cov.topLeftCorner<2, 2>()));
    EXPECT_EQ(order, iho_s44_name(iho_s44_order(v[94], std::nan(""))));
    EXPECT_EQ(status, sent.status);
    EXPECT_EQ(faulty, sent.faulty_inputs);
  }
}

TEST(CycloneInterop, ALateCycloneSubscriberReceivesEarlierWaterQualitySamples) {
  const int domain = test::test_domain(12);
  auto participant = make_participant(DdsParticipantOptions::loopback(domain));
  WaterQualityWriter writer(*participant, "seafuse/x_boat/water_quality", water_quality_qos(1000));
  // Given samples published before any Cyclone client existed,
  const int n = 10;
  for (int i = 0; i < n; ++i) {
    GeoreferencedSample s;
    s.sensor = "sonde";
    s.seq = static_cast<std::uint64_t>(i);
    s.t_ns = 1781514000000000000 + i * 1'000'000'000LL;
    s.lat_deg = 46.49 + 1e-6 * i;
    s.lon_deg = 6.62;
    s.height_m = 420.9;
    s.h95_m = 0.61;
    s.filter = "ekf";
    s.parameters = {{"temperature", "degC", 18.0 + 0.125 * i}, {"turbidity", "NTU", 2.5}};
    writer.write(to_message(s, "x-boat"));
  }
  // when one starts (transient local, reliable),
  Child echo(std::string(SF_CYCLONE_ECHO) + " water_quality " + std::to_string(domain) +
             " seafuse/x_boat/water_quality " + std::to_string(n) + " 20");
  ASSERT_EQ(echo.line(), "matched");
  const auto lines = echo.lines();
  // then it receives all of them.
  ASSERT_EQ(lines.size(), static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    std::stringstream in(lines[i]);
    std::string vessel, sensor, filter, order, name1, unit1, name2, unit2;
    unsigned long long seq;
    long long t;
    double lat, lon, h, sn, se, sd, h95, v95, v1, v2;
    unsigned flags, count;
    in >> vessel >> sensor >> seq >> t >> lat >> lon >> h >> sn >> se >> sd >> h95 >> v95 >> order >> flags >> filter >>
        count >> name1 >> unit1 >> v1 >> name2 >> unit2 >> v2;
    EXPECT_EQ(sensor, "sonde");
    EXPECT_EQ(seq, static_cast<unsigned long long>(i));
    EXPECT_EQ(lat, 46.49 + 1e-6 * i);
    EXPECT_EQ(h95, 0.61);
    EXPECT_EQ(order, "exclusive");  // 0.61 m within the 1 m of the exclusive order
    EXPECT_EQ(count, 2u);
    EXPECT_EQ(name1, "temperature");
    EXPECT_EQ(unit1, "degC");
    EXPECT_EQ(v1, 18.0 + 0.125 * i);
    EXPECT_EQ(name2, "turbidity");
  }
}

}  // namespace
}  // namespace sf
