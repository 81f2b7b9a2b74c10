// DDS as a transport: a GNSS receiver published by another vendor's DDS program
// (Cyclone, types from our IDL) is a sensor of the vessel: its fixes go through
// the queue into a filter, and appear among the measurements with their values.

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "child_process.hpp"
#include "config/vessel_config.hpp"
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

}  // namespace
}  // namespace sf
