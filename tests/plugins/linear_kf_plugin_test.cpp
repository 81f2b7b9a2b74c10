// The linear KF as the runtime loads it (the .so through the plugin loader): what
// its inputs' mountings mean to it.

#include <gtest/gtest.h>

#include <cmath>

#include "plugins/plugin_loader.hpp"
#include "sf/filter_plugin.hpp"

namespace sf {
namespace {

struct Collect final : FilterContext, PluginLog {
  void publish(const FusedState& state) override { states.push_back(state); }
  PluginLog& log() override { return *this; }
  void log(LogLevel, std::string_view) override {}
  std::vector<FusedState> states;
};

template <class T>
Measurement at(TimeNs t, std::string_view sensor, T data) {
  Measurement m;
  m.header.sensor = sensor;
  m.header.t_valid_ns = t;
  m.header.t_receive_ns = t;
  m.data = std::move(data);
  return m;
}

// The heading the filter gives after a second of a compass reading `reading_deg`,
// the compass mounted with `compass_yaw_deg` of yaw.
double fused_heading_deg(double reading_deg, double compass_yaw_deg) {
  PluginLoader loader({SF_TEST_PLUGIN_DIR});
  auto library = loader.load("linear_kf", PluginKind::filter);
  Mounting compass;
  compass.rpy_deg = {0.0, 0.0, compass_yaw_deg};
  const FilterSetup setup{
      "kf", {{"gps", Mounting{}}, {"compass", compass}}, YamlNode{YAML::Load("{heading: {}}"), "test.yaml", "params"}};
  auto filter = library->descriptor().make_filter(setup);
  Collect context;
  GnssFix fix;
  fix.lat_deg = 46.5;
  fix.lon_deg = 6.6;
  fix.fix = FixType::gps;
  fix.cov_ned_m2 = Eigen::Matrix3d::Identity();
  filter->process(at(0, "gps", fix), context);
  for (int i = 1; i <= 10; ++i)
    filter->process(at(i * kNsPerSecond / 10, "compass", Attitude{reading_deg, 1.0, std::nullopt, std::nullopt, 1.0}),
                    context);
  const auto state = filter->predict(kNsPerSecond);
  EXPECT_TRUE(state && (state->status & kHeadingValid));
  return state ? state->rpy_deg.z() : std::nan("");
}

TEST(LinearKfPlugin, ACompassMountedAtAnAngleGivesTheBowsHeadingNotItsOwn) {
  // Given compass readings of 100° (the compass's own axis), the fused heading is
  // 100° for a compass along the bow, and the bow's 10° for one mounted 90° to
  // starboard; with no gyro the readings are all there is, so the fused heading
  // is the mean of identical readings: exact to rounding.
  EXPECT_NEAR(fused_heading_deg(100.0, 0.0), 100.0, 1e-9);
  EXPECT_NEAR(fused_heading_deg(100.0, 90.0), 10.0, 1e-9);
  // and across north: 30° read on a compass mounted 45° to starboard is 345°.
  EXPECT_NEAR(fused_heading_deg(30.0, 45.0), 345.0, 1e-9);
}

}  // namespace
}  // namespace sf
