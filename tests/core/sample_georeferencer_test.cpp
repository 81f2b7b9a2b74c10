// Placing survey records: interpolation, lever arm, flags; soundings at the
// bottom point their beam reaches; quantities as columns.

#include <gtest/gtest.h>

#include <cmath>

#include "sf/geodesy.hpp"
#include "survey/sample_georeferencer.hpp"

namespace sf {
namespace {

FusedState state(TimeNs t, double north_m, double heading_deg, double sigma_m = 0.5) {
  const LocalTangentPlane plane(46.49, 6.62, 421.5);
  const Eigen::Vector3d lla = plane.lla_deg_from_ned({north_m, 0.0, 0.0});
  FusedState s;
  s.filter = "ekf";
  s.t_ns = t;
  s.lat_deg = lla.x();
  s.lon_deg = lla.y();
  s.height_m = lla.z();
  s.v_ned_mps = {2.0, 0.0, 0.0};
  s.q_nb = Eigen::Quaterniond(Eigen::AngleAxisd(deg_to_rad(heading_deg), Eigen::Vector3d::UnitZ()));
  s.rpy_deg = {0, 0, heading_deg};
  s.cov.diagonal().head<3>().setConstant(sigma_m * sigma_m);
  s.cov.diagonal().segment<3>(3).setConstant(0.01);
  s.cov.diagonal().tail<3>().setConstant(deg_to_rad(1.0) * deg_to_rad(1.0));
  s.status = kPositionValid | kVelocityValid | kAttitudeValid | kHeadingValid;
  return s;
}

Measurement sample(TimeNs t, double temperature = 18.0) {
  Measurement m;
  m.header.sensor = "sonde";
  m.header.t_valid_ns = t;
  m.data = WaterQualitySample{{{"temperature", "degC", temperature}}};
  return m;
}

struct Fixture {
  Eigen::Vector3d lever{0.0, 0.0, 0.0};
  std::optional<FusedState> prediction;
  std::vector<GeoreferencedSample> out;
  SampleGeoreferencer g{"ekf",
                        5.0,
                        30.0,
                        [this](std::string_view) { return lever; },
                        [this](TimeNs) { return prediction; },
                        [this](const GeoreferencedSample& s) { out.push_back(s); }};
};

Eigen::Vector3d ned_of(const GeoreferencedSample& s) {
  return LocalTangentPlane(46.49, 6.62, 421.5).ned_from_lla_deg(s.lat_deg, s.lon_deg, s.height_m);
}

TEST(SampleGeoreferencer, APositionIsInterpolatedBetweenTheStatesAroundTheSample) {
  Fixture f;
  f.g.on_state(state(0, 0.0, 0));
  f.g.on_sample(sample(300'000'000));  // 0.3 s: between the states at 0 and 1 s
  EXPECT_TRUE(f.out.empty());          // it waits for the state after it
  f.g.on_state(state(1'000'000'000, 2.0, 0));
  ASSERT_EQ(f.out.size(), 1u);
  EXPECT_NEAR(ned_of(f.out[0]).x(), 0.6, 1e-6);  // 30 % of the way from 0 to 2 m
  EXPECT_EQ(f.out[0].flags, 0u);
  EXPECT_NEAR(f.out[0].sigma_north_m, 0.5, 1e-9);
  EXPECT_EQ(f.out[0].parameters.at(0).value, 18.0);
}

TEST(SampleGeoreferencer, ASampleBeforeTheFirstStateIsCarriedBackAtItsVelocityOrHasNoFix) {
  Fixture f;
  f.g.on_sample(sample(7'000'000'000));  // 3 s before the first state
  f.g.on_sample(sample(2'000'000'000));  // 8 s before: beyond max_wait (5 s)
  f.g.on_state(state(10'000'000'000, 20.0, 0));
  f.g.on_sample(sample(9'000'000'000));  // 1 s before, arriving after it
  ASSERT_EQ(f.out.size(), 3u);
  // 2 m/s north for 3 s back: 6 m south of the state; σ² = 0.25 + 3²·0.01 m².
  EXPECT_NEAR(ned_of(f.out[0]).x(), 20.0 - 6.0, 1e-6);
  EXPECT_NEAR(f.out[0].sigma_north_m, std::sqrt(0.25 + 9 * 0.01), 1e-9);
  EXPECT_EQ(f.out[0].flags, static_cast<std::uint32_t>(kSampleExtrapolated | kSampleStateGap));
  EXPECT_TRUE(f.out[1].has(kSampleNoFix));
  EXPECT_TRUE(std::isnan(f.out[1].lat_deg));
  EXPECT_NEAR(ned_of(f.out[2]).x(), 18.0, 1e-6);
  EXPECT_EQ(f.out[2].flags, static_cast<std::uint32_t>(kSampleExtrapolated));
}

TEST(SampleGeoreferencer, TheProbeLeverArmTurnsWithTheHeadingAndAddsAttitudeUncertainty) {
  Fixture f;
  f.lever = {1.0, 0.0, 0.6};  // 1 m forward, 0.6 m down
  f.g.on_state(state(0, 0.0, 90));
  f.g.on_state(state(1'000'000'000, 0.0, 90));
  f.g.on_sample(sample(500'000'000));
  ASSERT_EQ(f.out.size(), 1u);
  const Eigen::Vector3d p = ned_of(f.out[0]);
  // Heading east: forward is east.
  EXPECT_NEAR(p.x(), 0.0, 1e-6);
  EXPECT_NEAR(p.y(), 1.0, 1e-6);
  EXPECT_NEAR(p.z(), 0.6, 1e-6);
  // A 1° heading σ swings a 1 m arm by 1 m × 0.01745 rad across it (north here):
  // σ_N² = 0.5² + 0.01745² (and the down offset adds roll/pitch terms to north/east).
  const double arm_sigma = deg_to_rad(1.0);
  EXPECT_NEAR(f.out[0].sigma_north_m * f.out[0].sigma_north_m,
              0.25 + arm_sigma * arm_sigma + 0.36 * arm_sigma * arm_sigma, 1e-9);
}

TEST(SampleGeoreferencer, WithoutAnyStateTheSampleIsKeptAndFlaggedNoFix) {
  Fixture f;
  f.g.on_sample(sample(0));
  f.g.on_time(10'000'000'000);  // 10 s later still no state: waited long enough
  ASSERT_EQ(f.out.size(), 1u);
  EXPECT_TRUE(f.out[0].has(kSampleNoFix));
  EXPECT_TRUE(std::isnan(f.out[0].lat_deg));
  EXPECT_EQ(f.out[0].parameters.at(0).value, 18.0);  // the water is measured, position or not
}

TEST(SampleGeoreferencer, WhenNoStateFollowsInTimeThePredictionPlacesItFlaggedExtrapolated) {
  Fixture f;
  f.g.on_state(state(0, 0.0, 0));
  f.prediction = state(2'000'000'000, 4.0, 0, 3.0);  // what the filter predicts for t = 2 s
  f.g.on_sample(sample(2'000'000'000));
  f.g.on_time(6'000'000'000);  // 4 s: not yet past max_wait (5 s)
  EXPECT_TRUE(f.out.empty());
  f.g.on_time(7'500'000'000);
  ASSERT_EQ(f.out.size(), 1u);
  EXPECT_TRUE(f.out[0].has(kSampleExtrapolated));
  EXPECT_NEAR(ned_of(f.out[0]).x(), 4.0, 1e-6);
  EXPECT_NEAR(f.out[0].sigma_north_m, 3.0, 1e-9);
}

TEST(SampleGeoreferencer, ALaggedSampleArrivingLateStillFindsTheStatesOfItsTime) {
  Fixture f;
  for (int i = 0; i <= 20; ++i) f.g.on_state(state(i * 1'000'000'000LL, 2.0 * i, 0));
  // A DO reading that describes the water 8 s before it arrived (t = 20 s).
  f.g.on_sample(sample(12'250'000'000));
  ASSERT_EQ(f.out.size(), 1u);
  EXPECT_NEAR(ned_of(f.out[0]).x(), 24.5, 1e-6);
  EXPECT_EQ(f.out[0].flags, 0u);
}

TEST(SampleGeoreferencer, StatesOfOtherFiltersAreIgnoredAndDeadReckoningIsFlagged) {
  Fixture f;
  FusedState other = state(0, 100.0, 0);
  other.filter = "kf";
  f.g.on_state(other);
  FusedState a = state(0, 0.0, 0), b = state(1'000'000'000, 2.0, 0);
  b.status |= kDeadReckoning;
  f.g.on_state(a);
  f.g.on_state(b);
  f.g.on_sample(sample(500'000'000));
  ASSERT_EQ(f.out.size(), 1u);
  EXPECT_NEAR(ned_of(f.out[0]).x(), 1.0, 1e-6);
  EXPECT_TRUE(f.out[0].has(kSampleDeadReckoning));
}

Measurement sounding(TimeNs t, double depth_m, double sigma_m, std::optional<double> draft_m) {
  Measurement m;
  m.header.sensor = "sounder";
  m.header.t_valid_ns = t;
  m.data = DepthSounding{depth_m, sigma_m, draft_m};
  return m;
}

double value_of(const GeoreferencedSample& g, std::string_view name) {
  for (const auto& p : g.parameters)
    if (p.name == name) return p.value;
  ADD_FAILURE() << "no parameter " << name;
  return std::nan("");
}

TEST(SampleGeoreferencer, ASoundingOfALevelBoatIsTheBottomBelowTheTransducer) {
  Fixture f;
  f.lever = {1.0, 0.0, 0.5};  // transducer 1 m forward of the reference, 0.5 m down
  f.g.on_state(state(0, 0.0, 0));
  f.g.on_state(state(1'000'000'000, 0.0, 0));
  f.g.on_sample(sounding(500'000'000, 20.0, 0.1, 0.5));
  ASSERT_EQ(f.out.size(), 1u);
  const GeoreferencedSample& g = f.out[0];
  EXPECT_EQ(g.record, SurveyRecord::sounding);
  const Eigen::Vector3d p = ned_of(g);
  EXPECT_NEAR(p.x(), 1.0, 1e-6);
  EXPECT_NEAR(p.y(), 0.0, 1e-6);
  EXPECT_NEAR(p.z(), 20.5, 1e-6);                  // the bottom: 0.5 m arm + 20 m of beam below the reference
  EXPECT_NEAR(value_of(g, "depth"), 20.5, 1e-12);  // draft + depth below the transducer
  EXPECT_NEAR(value_of(g, "depth_below_transducer"), 20.0, 1e-12);
  // Level: the beam is vertical, so its σ adds to the position's down σ; a 1°
  // tilt σ moves a point 1 m forward by 1 m × σ vertically, and a point 20.5 m
  // down by 20.5 m × σ sideways (roll), plus 1 m × σ from the yaw.
  const double a = deg_to_rad(1.0);
  EXPECT_NEAR(g.sigma_down_m * g.sigma_down_m, 0.25 + 0.01 + 1.0 * a * a, 1e-9);
  EXPECT_NEAR(g.sigma_east_m * g.sigma_east_m, 0.25 + (20.5 * 20.5 + 1.0) * a * a, 1e-9);
  EXPECT_NEAR(g.sigma_north_m * g.sigma_north_m, 0.25 + 20.5 * 20.5 * a * a, 1e-9);
  EXPECT_NEAR(value_of(g, "sigma_depth"), 0.1, 1e-12);  // level: a tilt changes depth to second order
  EXPECT_EQ(g.flags, 0u);
}

TEST(SampleGeoreferencer, ARolledBoatSoundsAPointBesideIt) {
  Fixture f;
  f.lever = {1.0, 0.0, 0.5};
  const double roll = deg_to_rad(10.0);
  FusedState s0 = state(0, 0.0, 0), s1 = state(1'000'000'000, 0.0, 0);
  for (FusedState* s : {&s0, &s1}) {
    s->q_nb = Eigen::Quaterniond(Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()));  // starboard down
    s->rpy_deg = {10.0, 0.0, 0.0};
  }
  f.g.on_state(s0);
  f.g.on_state(s1);
  f.g.on_sample(sounding(500'000'000, 20.0, 0.1, 0.5));
  ASSERT_EQ(f.out.size(), 1u);
  const GeoreferencedSample& g = f.out[0];
  // The body's down axis leans to port: (0, −sin φ, cos φ) in NED. (ned_of's
  // tangent plane leaves the ellipsoid by y²/2R ≈ 1 µm 3.6 m out: 10 µm tolerance.)
  const Eigen::Vector3d p = ned_of(g);
  constexpr double kPlaneTol = 1e-5;
  EXPECT_NEAR(p.x(), 1.0, kPlaneTol);
  EXPECT_NEAR(p.y(), -20.5 * std::sin(roll), kPlaneTol);
  EXPECT_NEAR(p.z(), 20.5 * std::cos(roll), kPlaneTol);
  EXPECT_NEAR(value_of(g, "depth"), 0.5 + 20.0 * std::cos(roll), 1e-12);
  // d(depth)/d(roll) = −d sin φ; the sounder's σ projects by cos φ.
  const double a = deg_to_rad(1.0);
  const double depth_var = 0.01 * std::cos(roll) * std::cos(roll) + std::pow(20.0 * std::sin(roll) * a, 2);
  EXPECT_NEAR(value_of(g, "sigma_depth"), std::sqrt(depth_var), 1e-9);
}

TEST(SampleGeoreferencer, ASoundingWithoutDraftHasTheBottomHeightButNoDepthBelowTheSurface) {
  Fixture f;
  f.g.on_state(state(0, 0.0, 0));
  f.g.on_state(state(1'000'000'000, 0.0, 0));
  f.g.on_sample(sounding(500'000'000, 12.0, 0.05, std::nullopt));
  ASSERT_EQ(f.out.size(), 1u);
  EXPECT_NEAR(ned_of(f.out[0]).z(), 12.0, 1e-6);
  for (const auto& p : f.out[0].parameters) EXPECT_NE(p.name, "depth");
}

TEST(SampleGeoreferencer, AQuantityBecomesAColumnPerValueAndSigma) {
  Fixture f;
  f.g.on_state(state(0, 0.0, 0));
  f.g.on_state(state(1'000'000'000, 0.0, 0));
  Measurement m;
  m.header.sensor = "adcp";
  m.header.t_valid_ns = 500'000'000;
  m.data = Quantity{"current_ne", "m/s", {0.3, -0.1}, {0.02, 0.03}};
  f.g.on_sample(m);
  ASSERT_EQ(f.out.size(), 1u);
  EXPECT_EQ(f.out[0].record, SurveyRecord::quantity);
  EXPECT_EQ(value_of(f.out[0], "current_ne_0"), 0.3);
  EXPECT_EQ(value_of(f.out[0], "current_ne_1"), -0.1);
  EXPECT_EQ(value_of(f.out[0], "current_ne_1_sigma"), 0.03);
  EXPECT_NEAR(ned_of(f.out[0]).x(), 0.0, 1e-6);
}

TEST(SampleGeoreferencer, AWaterCurrentIsAQuantityRecordWithItsComponentsAndSigmas) {
  Fixture f;
  f.g.on_state(state(0, 0.0, 0));
  f.g.on_state(state(1'000'000'000, 0.0, 0));
  Measurement m;
  m.header.sensor = "adcp";
  m.header.t_valid_ns = 500'000'000;
  WaterCurrent c;
  c.v_ned_mps = {0.05, 0.15, 0.0};
  c.cov_ned_m2ps2 = Eigen::Vector3d(0.01 * 0.01, 0.02 * 0.02, 0.005 * 0.005).asDiagonal();
  c.depth_m = 3.0;
  m.data = c;
  f.g.on_sample(m);
  ASSERT_EQ(f.out.size(), 1u);
  EXPECT_EQ(f.out[0].record, SurveyRecord::quantity);
  EXPECT_EQ(value_of(f.out[0], "water_current_east"), 0.15);
  EXPECT_NEAR(value_of(f.out[0], "water_current_east_sigma"), 0.02, 1e-15);
  EXPECT_EQ(value_of(f.out[0], "water_current_depth"), 3.0);
}

}  // namespace
}  // namespace sf
