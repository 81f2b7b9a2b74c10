// The measurement contract (sf/validate.hpp) for the survey kinds: each rule
// broken once, and a measurement that keeps them all passing.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "sf/validate.hpp"

namespace sf {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

template <class T>
std::string violation(T payload) {
  Measurement m;
  m.data = std::move(payload);
  return contract_violation(m).value_or("");
}

TEST(Contract, KindsNameThemselves) {
  for (std::size_t k = 0; k < kMeasurementKindCount; ++k)
    EXPECT_NE(to_string(static_cast<MeasurementKind>(k)), "unknown") << k;
  EXPECT_TRUE(is_survey_record(MeasurementKind::depth));
  EXPECT_TRUE(is_survey_record(MeasurementKind::quantity));
  EXPECT_FALSE(is_survey_record(MeasurementKind::water_speed));  // navigation: kept in time order for a filter
  EXPECT_FALSE(is_survey_record(MeasurementKind::imu));
}

TEST(Contract, DepthSounding) {
  EXPECT_EQ(violation(DepthSounding{12.6, 0.07, 0.5}), "");
  EXPECT_NE(violation(DepthSounding{-0.1, 0.07, {}}), "");
  EXPECT_NE(violation(DepthSounding{kNaN, 0.07, {}}), "");
  EXPECT_NE(violation(DepthSounding{12.6, 0.0, {}}), "");
  EXPECT_NE(violation(DepthSounding{12.6, 0.07, kNaN}), "");
}

TEST(Contract, WaterSpeed) {
  EXPECT_EQ(violation(WaterSpeed{2.1, 0.1, 0.05, 359.9}), "");
  EXPECT_NE(violation(WaterSpeed{kNaN, {}, 0.05, {}}), "");
  EXPECT_NE(violation(WaterSpeed{2.1, kNaN, 0.05, {}}), "");
  EXPECT_NE(violation(WaterSpeed{2.1, {}, -1.0, {}}), "");
  EXPECT_NE(violation(WaterSpeed{2.1, {}, 0.05, 360.0}), "");
}

TEST(Contract, WaterCurrent) {
  WaterCurrent c;
  c.v_ned_mps = {0.3, -0.1, 0.0};
  EXPECT_EQ(violation(c), "");
  c.depth_m = -2.0;
  EXPECT_NE(violation(c), "");
  c.depth_m.reset();
  c.cov_ned_m2ps2(1, 1) = -1e-3;
  EXPECT_NE(violation(c), "");
}

TEST(Contract, Quantity) {
  EXPECT_EQ(violation(Quantity{"water_temperature", "degC", {15.5}, {}}), "");
  EXPECT_EQ(violation(Quantity{"current_ne", "m/s", {0.3, -0.1}, {0.02, 0.02}}), "");
  EXPECT_NE(violation(Quantity{"Water temperature", "degC", {15.5}, {}}), "");  // not [a-z0-9_]
  EXPECT_NE(violation(Quantity{"2nd_echo", "m", {15.5}, {}}), "");              // a digit first
  EXPECT_NE(violation(Quantity{"depth", "m", {}, {}}), "");                     // no value
  EXPECT_NE(violation(Quantity{"depth", "m", std::vector<double>(kMaxQuantityValues + 1, 1.0), {}}), "");
  EXPECT_NE(violation(Quantity{"depth", "m", {1.0, kNaN}, {}}), "");
  EXPECT_NE(violation(Quantity{"depth", "m", {1.0, 2.0}, {0.1}}), "");  // a sigma per value, or none
  EXPECT_NE(violation(Quantity{"depth", "m", {1.0}, {0.0}}), "");
  EXPECT_NE(violation(Quantity{"depth", std::string(33, 'm'), {1.0}, {}}), "");
}

}  // namespace
}  // namespace sf
