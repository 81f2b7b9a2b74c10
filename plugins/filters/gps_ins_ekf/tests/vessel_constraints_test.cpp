// The surface vessel's constraints (vessel_constraints.hpp): what they learn
// while fixes come, what they say during an outage, and what they do to the
// dead reckoning of 60 s outages over a dozen simulated surveys, against the
// same filter without them.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "scenario_runner.hpp"
#include "sf/geodesy.hpp"
#include "vessel_constraints.hpp"

namespace sf::ins {
namespace {

constexpr TimeNs kSecond = kNsPerSecond;

// A boat at heading ψ (rad) whose velocity over ground is its velocity through
// the water along the bow plus the current.
NavState crabbing(double heading_rad, double through_water_mps, const Eigen::Vector2d& current) {
  NavState x;
  x.p_llh = {deg_to_rad(46.49), deg_to_rad(6.62), 421.5};
  x.q_nb = Eigen::Quaterniond(Eigen::AngleAxisd(heading_rad, Vector3::UnitZ()));
  x.v_ned_mps << through_water_mps * std::cos(heading_rad) + current.x(),
      through_water_mps * std::sin(heading_rad) + current.y(), 0.0;
  return x;
}

TEST(VesselConstraints, TheCurrentIsLearntFromTheVelocityAcrossTheBowAtTwoHeadings) {
  // Given a boat in a current of (0.10, −0.12) m/s that holds one heading for a
  // minute and then another at right angles,
  const Eigen::Vector2d current(0.10, -0.12);
  VesselConstraints constraints{VesselConstraintsConfig{}};
  TimeNs t = kSecond;
  for (int i = 0; i < 60; ++i, t += kSecond) constraints.learn(t, crabbing(deg_to_rad(30), 2.0, current), 1.0);
  // then one heading shows the current across its bow and leaves the other
  // component to its prior (0.3 m/s: σ² 0.09, plus a minute of drift),
  const Eigen::Vector2d bow(std::cos(deg_to_rad(30)), std::sin(deg_to_rad(30)));
  const Eigen::Vector2d starboard(-bow.y(), bow.x());
  EXPECT_NEAR(starboard.dot(constraints.current_ne_mps()), starboard.dot(current), 1e-3);
  EXPECT_NEAR(bow.dot(constraints.current_covariance() * bow), 0.09, 0.01);
  for (int i = 0; i < 60; ++i, t += kSecond) constraints.learn(t, crabbing(deg_to_rad(120), 2.0, current), 1.0);
  // and the second heading the rest. With exact readings what remains is the
  // prior's pull, σ_leeway² / (n σ_prior²) of the current (2e-4 m/s here).
  EXPECT_NEAR(constraints.current_ne_mps().x(), current.x(), 2e-3);
  EXPECT_NEAR(constraints.current_ne_mps().y(), current.y(), 2e-3);
  // The level is the boat's height.
  ASSERT_TRUE(constraints.water_level_m());
  EXPECT_NEAR(*constraints.water_level_m(), 421.5, 1e-9);
}

TEST(VesselConstraints, TheyAreDueOnlyWhileDeadReckoningAndAtTheirRate) {
  VesselConstraints constraints{VesselConstraintsConfig{}};
  const NavState x = crabbing(0.3, 2.0, Eigen::Vector2d::Zero());
  EXPECT_FALSE(constraints.due(10 * kSecond, false));  // fixes hold: not applied
  ASSERT_TRUE(constraints.due(10 * kSecond, true));
  constraints.measure(10 * kSecond, x);
  EXPECT_FALSE(constraints.due(10 * kSecond + kSecond / 2, true));  // 1 Hz
  EXPECT_TRUE(constraints.due(11 * kSecond, true));
  VesselConstraintsConfig always;
  always.always = true;
  EXPECT_TRUE(VesselConstraints(always).due(10 * kSecond, false));
  VesselConstraintsConfig off;
  off.enabled = false;
  EXPECT_FALSE(VesselConstraints(off).due(10 * kSecond, true));
}

TEST(VesselConstraints, TheInnovationsAreWhatTheStateDepartsFromTheWater) {
  // Given the level and current learnt on two headings,
  const Eigen::Vector2d current(0.10, -0.12);
  VesselConstraints constraints{VesselConstraintsConfig{}};
  TimeNs t = kSecond;
  for (int i = 0; i < 60; ++i, t += kSecond) constraints.learn(t, crabbing(deg_to_rad(30), 2.0, current), 1.0);
  for (int i = 0; i < 60; ++i, t += kSecond) constraints.learn(t, crabbing(deg_to_rad(120), 2.0, current), 1.0);
  // a state moving as the model says gives innovations of nothing,
  NavState x = crabbing(deg_to_rad(250), 1.5, current);
  auto p = constraints.measure(t, x);
  ASSERT_EQ(p.dof, 3);
  EXPECT_LT(p.innovation.cwiseAbs().maxCoeff(), 3e-3);
  // and one 0.8 m high, sinking at 0.1 m/s and slipping 0.2 m/s to starboard
  // gives exactly those departures back, with the signs of target − predicted.
  x.p_llh.z() += 0.8;
  x.v_ned_mps += Vector3(0.0, 0.0, 0.1) + 0.2 * x.C_nb().col(1);
  p = constraints.measure(t + kSecond, x);
  EXPECT_NEAR(p.innovation(0), -0.8, 1e-9);
  EXPECT_NEAR(p.innovation(1), -0.1, 1e-9);
  EXPECT_NEAR(p.innovation(2), -0.2, 3e-3);
}

struct OutageRun {
  double drift_m = 0;       ///< largest horizontal error during the outage
  double drift_sigmas = 0;  ///< the largest error's Mahalanobis distance (horizontal)
  std::uint64_t fused = 0;  ///< vessel-constraint updates applied
};

OutageRun run_outage(std::uint64_t seed, double outage_start_s, bool constraints, bool magnetometer) {
  auto c = test::survey(outage_start_s + 90, seed);
  c.gps_outage_start_s = outage_start_s;
  c.gps_outage_s = 60;
  GpsInsConfig config = magnetometer ? test::with_magnetometer(test::matched_config(c), c) : test::matched_config(c);
  config.vessel_constraints.enabled = constraints;
  OutageRun run;
  const GpsInsFilter f = test::run_filter(c, config, 10.0, [&](const test::StateError& e) {
    if (e.t_s < outage_start_s + 0.5 || e.t_s >= outage_start_s + 60) return;
    const Eigen::Vector2d e_h = e.error.head<2>();
    const Eigen::Matrix2d C = e.cov.topLeftCorner<2, 2>();
    run.drift_m = std::max(run.drift_m, e_h.norm());
    run.drift_sigmas = std::max(run.drift_sigmas, std::sqrt(e_h.dot(C.ldlt().solve(e_h))));
  });
  run.fused = f.counters().fused_vessel_constraints;
  return run;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return 0.5 * (v[(v.size() - 1) / 2] + v[v.size() / 2]);
}

struct Drifts {
  double median_with = 0, worst_with = 0, median_without = 0, worst_without = 0, worst_sigmas = 0;
};

// Twelve surveys (seeds 1–12), each with a 60 s outage starting at a different
// point of its lawnmower (on a line, into a turn, out of one), with the
// constraints and without. The simulated boat heaves 0.15 m and crabs into a
// 0.16 m/s current, so the constraints are not exact in it: the boat slips
// across its bow by the current's share, which the filter must have learnt.
Drifts twelve_outages(bool magnetometer) {
  std::vector<double> with, without;
  Drifts d;
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    const double start_s = 120 + 17 * static_cast<double>(seed);
    const OutageRun on = run_outage(seed, start_s, true, magnetometer);
    const OutageRun off = run_outage(seed, start_s, false, magnetometer);
    std::printf(
        "seed %2llu, outage from %.0f s: drift %.1f m with the constraints (%llu updates, %.1f σ), "
        "%.1f m without\n",
        static_cast<unsigned long long>(seed), start_s, on.drift_m, static_cast<unsigned long long>(on.fused),
        on.drift_sigmas, off.drift_m);
    with.push_back(on.drift_m);
    without.push_back(off.drift_m);
    d.worst_sigmas = std::max(d.worst_sigmas, on.drift_sigmas);
    // Applied once a second from dead_reckoning_after_s (2 s) into the outage to its end.
    EXPECT_GE(on.fused, 56u);
    EXPECT_LE(on.fused, 60u);
    EXPECT_EQ(off.fused, 0u);
  }
  d.median_with = median(with);
  d.median_without = median(without);
  d.worst_with = *std::max_element(with.begin(), with.end());
  d.worst_without = *std::max_element(without.begin(), without.end());
  std::printf(
      "60 s outages over 12 surveys%s: median drift %.1f m with the constraints (worst %.1f m, at most "
      "%.1f σ), %.1f m without (worst %.1f m)\n",
      magnetometer ? ", magnetometer fused" : ", compass heading", d.median_with, d.worst_with, d.worst_sigmas,
      d.median_without, d.worst_without);
  return d;
}

// The stated uncertainty holds the truth: every horizontal error within the
// 2-D 99.99 % ellipse, a Mahalanobis distance of √χ²₂(0.9999) = 4.29.
constexpr double kContained = 4.29;

// With the compass for heading only, what is left is the tilt about the
// starboard axis: the GX2-class gyro's angle random walk (σ = 1e-3 rad/√s) tilts
// the platform as a random walk, and gravity through it drifts the position by
// g σ t^2.5 / √20 = 60 m (1σ) along the track in 60 s. Nothing these constraints
// say observes it (a pitch error shows in the velocity across the bow only
// through the forward speed, 2 m/s × δθ, under the heave's 0.2 m/s), so the
// along-track drift stays and the aim of 15 m is out of reach this way; the
// cross-track and vertical drift go.
TEST(VesselConstraints, TheyShortenTheDriftOfSixtySecondOutagesWithACompassHeading) {
  const Drifts d = twelve_outages(false);
  EXPECT_LT(d.median_with, 0.5 * d.median_without);
  EXPECT_LT(d.worst_with, d.worst_without);
  EXPECT_LT(d.worst_sigmas, kContained);
}

// With the GX2's own magnetometer fused too, its field observes the tilt about
// the axis the constraints leave free (σ 2 mG of 0.47 G, 4 mrad per sample, at
// 5 Hz: about 0.25 mrad over a minute, against 7.6 mrad of random-walk tilt;
// a perfect magnetometer but for white noise, which a boat's is not), and the
// constraints take what remains: the aim, 15 m in the median and in the
// worst of the twelve, holds.
TEST(VesselConstraints, WithTheImusMagnetometerSixtySecondOutagesDriftLessThanFifteenMetres) {
  const Drifts d = twelve_outages(true);
  EXPECT_LT(d.median_with, 15.0);
  EXPECT_LT(d.worst_with, 15.0);
  EXPECT_LT(d.median_with, d.median_without);
  EXPECT_LT(d.worst_with, d.worst_without);
  EXPECT_LT(d.worst_sigmas, kContained);
}

}  // namespace
}  // namespace sf::ins
