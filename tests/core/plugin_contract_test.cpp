// The runtime enforces the SDK's contract on a live run (docs/writing-a-plugin.md):
// a plugin that throws, and one that emits a NaN latitude, beside a healthy GPS,
// all on real UDP sockets on loopback.

#include <gtest/gtest.h>

#include <fstream>
#include <thread>

#include <boost/asio/ip/udp.hpp>

#include "config/vessel_config.hpp"
#include "fusion/filter_channel.hpp"
#include "fusion/sensor_channel.hpp"
#include "run/runtime.hpp"
#include "sf/validate.hpp"
#include "sim/nmea_writer.hpp"
#include "temp_dir.hpp"

namespace sf {
namespace {

using namespace std::chrono_literals;

const SensorCounters& counters_of(const RunSummary& s, const std::string& sensor) {
  for (const auto& c : s.sensors)
    if (c.name == sensor) return c.counters;
  throw std::runtime_error("no sensor " + sensor);
}

TEST(PluginContract, APluginThatThrowsAndOneThatEmitsNanAreCountedAndTheRunGoesOn) {
  // Given a live vessel whose linear KF fuses a healthy GPS and a receiver whose
  // plugin emits a NaN latitude now and then, beside a sensor whose plugin throws,
  test::TempDir dir;
  const auto file = dir.write("boat.yaml", std::string(R"(vessel: contract-boat
plugin_path: [)") + SF_TEST_FIXTURE_PLUGIN_DIR +
                                               R"(]
queue: {reorder_window_ms: 20}
sensors:
  - {name: gps, plugin: topcon_gps, transport: {type: udp, bind: 127.0.0.1, port: 47331}}
  - {name: nan_gps, plugin: misbehaving_gnss, transport: {type: udp, bind: 127.0.0.1, port: 47332},
     params: {mode: nan}}
  - {name: thrower, plugin: misbehaving_gnss, transport: {type: udp, bind: 127.0.0.1, port: 47333},
     params: {mode: throw}}
filters:
  - {name: kf, plugin: linear_kf, inputs: [gps, nan_gps]}
outputs:
  files: [{type: csv, path: out/state.csv}]
)");
  Runtime runtime(load_vessel_config(file));
  RunSummary summary;
  std::thread run([&] { summary = runtime.run(); });
  std::this_thread::sleep_for(300ms);  // the sockets bind when run() starts

  boost::asio::io_context io;
  boost::asio::ip::udp::socket sender(io, {boost::asio::ip::make_address("127.0.0.1"), 0});
  const auto to = [](int port) {
    return boost::asio::ip::udp::endpoint(boost::asio::ip::make_address("127.0.0.1"), port);
  };
  // when, over 20 epochs, the GPS sends a fix each, the other receiver a fix and
  // then a NaN latitude every 4th epoch, and the thrower 8 failing lines each (160
  // in all, past the 100 after which its plugin is no longer called),
  const int epochs = 20, nan_every = 4, booms_per_epoch = 8;
  const TimeNs t0 = *utc_to_ns(2026, 6, 15, 9, 0, 0);
  int nans = 0;
  for (int i = 0; i < epochs; ++i) {
    sim::GpsEpoch e;
    e.t_ns = t0 + i * 200'000'000LL;
    e.lat_deg = 46.49 + 1e-6 * i;
    e.lon_deg = 6.62;
    e.height_msl_m = 372;
    sender.send_to(boost::asio::buffer(sim::rmc_sentence(e) + sim::gga_sentence(e)), to(47331));
    std::string other = std::to_string(e.t_ns + 100'000'000) + ",46.49,6.62\n";
    if (i % nan_every == nan_every - 1) {
      other += "nan\n";
      ++nans;
    }
    sender.send_to(boost::asio::buffer(other), to(47332));
    for (int k = 0; k < booms_per_epoch; ++k) sender.send_to(boost::asio::buffer(std::string("boom\n")), to(47333));
    std::this_thread::sleep_for(5ms);
  }
  std::this_thread::sleep_for(300ms);
  runtime.stop();
  run.join();

  // then the thrower's exceptions are counted up to the limit and it is disabled,
  const SensorCounters& thrower = counters_of(summary, "thrower");
  EXPECT_EQ(thrower.plugin_errors, SensorChannel::kMaxPluginErrors);
  EXPECT_TRUE(thrower.plugin_disabled);
  EXPECT_EQ(thrower.bytes, static_cast<std::uint64_t>(epochs * booms_per_epoch * 5));  // all received
  // the NaN fixes are counted and never fused, the good ones are,
  const SensorCounters& nan_gps = counters_of(summary, "nan_gps");
  EXPECT_EQ(nan_gps.invalid_measurements, static_cast<std::uint64_t>(nans));
  EXPECT_EQ(nan_gps.errors_by_reason.at("measurement breaks the SDK contract (not fused)"),
            static_cast<std::uint64_t>(nans));
  EXPECT_EQ(nan_gps.messages, static_cast<std::uint64_t>(epochs));
  EXPECT_EQ(counters_of(summary, "gps").messages, 2u * epochs);
  // and the filter went on with finite states, one per fix of either receiver.
  EXPECT_EQ(summary.states_out, static_cast<std::uint64_t>(2 * epochs));
  std::ifstream csv(dir / "out/state.csv");
  std::string line;
  std::getline(csv, line);  // the header
  int rows = 0;
  while (std::getline(csv, line)) {
    ++rows;
    EXPECT_EQ(line.find("nan"), std::string::npos) << line;
  }
  EXPECT_EQ(rows, 2 * epochs);
}

// A filter whose every call throws after `good` measurements.
class ThrowingFilter : public FilterPlugin {
 public:
  explicit ThrowingFilter(int good) : good_(good) {}
  void process(const Measurement& m, FilterContext& context) override {
    if (seen_++ >= good_) throw std::runtime_error("a bug in the filter");
    FusedState s;
    s.t_ns = m.header.t_valid_ns;
    context.publish(s);
  }
  std::optional<FusedState> predict(TimeNs) const override { throw std::logic_error("predict is broken"); }
  FilterHealthReport health() const override { throw 42; }  // not even a std::exception

 private:
  int good_, seen_ = 0;
};

TEST(PluginContract, AFilterThatThrowsIsCountedThenSwitchedOffAndNothingEscapes) {
  // Given a filter that publishes for 3 measurements and then throws from every call,
  int states = 0;
  FilterChannel channel("bad", nullptr, std::make_unique<ThrowingFilter>(3), [&](const FusedState&) { ++states; });
  Measurement m;
  m.data = GnssFix{};
  // when it is fed 300 measurements, asked for predictions and health, and finished,
  for (int i = 0; i < 300; ++i) {
    m.header.t_valid_ns = i;
    EXPECT_NO_THROW(channel.process(m));
  }
  // then nothing escapes; the failures are counted up to the limit, after which it
  // is no longer called; its 3 states were published.
  EXPECT_EQ(states, 3);
  EXPECT_TRUE(channel.disabled());
  EXPECT_EQ(channel.failures(), FilterChannel::kMaxFailures);
  FilterChannel other("other", nullptr, std::make_unique<ThrowingFilter>(0), [](const FusedState&) {});
  EXPECT_FALSE(other.predict(0).has_value());
  EXPECT_TRUE(other.health().aiding.empty());
  EXPECT_NO_THROW(other.finish());
  EXPECT_EQ(other.failures(), 2u);  // predict and health; finish has nothing to throw
}

TEST(PluginContract, EveryRuleOfTheContractIsChecked) {
  const auto broken = [](auto data) {
    Measurement m;
    m.data = data;
    return contract_violation(m).value_or("");
  };
  const double nan = std::numeric_limits<double>::quiet_NaN();
  GnssFix fix;
  EXPECT_EQ(broken(fix), "");
  fix.lat_deg = 90.5;
  EXPECT_NE(broken(fix).find("latitude"), std::string::npos);
  fix = {};
  fix.lon_deg = -180.5;
  EXPECT_NE(broken(fix).find("longitude"), std::string::npos);
  fix = {};
  fix.height_m = nan;
  EXPECT_NE(broken(fix).find("height"), std::string::npos);
  fix = {};
  fix.cov_ned_m2(1, 1) = -1;
  EXPECT_NE(broken(fix).find("covariance"), std::string::npos);

  GnssVelocity v;
  v.course_deg = 360.0;
  EXPECT_NE(broken(v).find("course"), std::string::npos);

  ImuSample imu;
  EXPECT_EQ(broken(imu), "");
  imu.q_nb = Eigen::Quaterniond(1.0, 0.01, 0.0, 0.0);  // not normalised
  EXPECT_NE(broken(imu).find("unit quaternion"), std::string::npos);
  imu.q_nb.reset();
  imu.mag_b_gauss = Eigen::Vector3d(nan, 0, 0);
  EXPECT_NE(broken(imu).find("magnetic"), std::string::npos);

  Attitude a;
  EXPECT_EQ(broken(a), "");
  a.sigma_heading_deg = 0;
  EXPECT_NE(broken(a).find("sigma"), std::string::npos);
  a = {};
  a.heading_true_deg = -0.1;
  EXPECT_NE(broken(a).find("heading"), std::string::npos);

  WaterQualitySample w;
  EXPECT_NE(broken(w).find("without parameters"), std::string::npos);
  w.parameters = {{"temperature", "degC", nan}};
  EXPECT_NE(broken(w).find("temperature"), std::string::npos);
}

}  // namespace
}  // namespace sf
