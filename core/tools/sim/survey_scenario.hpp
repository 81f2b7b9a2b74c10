#pragma once
// A simulated survey as a time-ordered stream of true states and sensor
// readings (before any wire format), so tests can run filters in-process and
// `seafuse sim` can write each device's recording from the same stream.

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

#include "sf/time.hpp"
#include "sim/imu_error_model.hpp"
#include "sim/vessel_motion.hpp"

namespace sf::sim {

struct GpsSimConfig {
  double rate_hz = 5.0;
  /// Per-axis horizontal σ = HDOP · UERE / √2, vertical σ = vdop_over_hdop · HDOP · UERE:
  /// the topcon_gps plugin's default model, so the reported covariance is honest.
  double uere_m = 3.5;
  double vdop_over_hdop = 1.5;
  double velocity_sigma_mps = 0.05;
  Eigen::Vector3d lever_arm_b_m{0.0, 0.0, -1.2};
};

struct CompassSimConfig {
  double rate_hz = 10.0;
  double sigma_deg = 0.5;
  double declination_deg = 2.5;  ///< Lake Geneva, 2026 (≈ 2.5–3° E)
  /// Deviation (magnetic − sensor heading): a·sin ψ_m + b·cos 2ψ_m, degrees.
  double deviation_sin_deg = 2.0;
  double deviation_cos2_deg = 0.8;
  double latency_s = 0.020;
};

/// A water-quality sonde (YSI 6-series) towed or mounted below the waterline.
struct SondeSimConfig {
  bool enabled = true;
  double rate_hz = 1.0;
  Eigen::Vector3d lever_arm_b_m{0.5, 0.0, 0.6};  ///< 0.6 m below the reference point (the waterline)
  /// First-order response time of the optical DO probe (its readings lag the water).
  double do_response_s = 8.0;
  /// Where a turbid, cooler, fresher inflow enters (NED metres from the survey's start).
  double plume_north_m = -50.0, plume_east_m = 150.0, plume_radius_m = 40.0;
  double utc_offset_h = 2.0;  ///< the sonde's clock runs on local time (Central European Summer Time)
  double latency_s = 0.1;     ///< a 100-byte line at 9600 baud
};

/// A single-beam echo sounder over a smooth lake bottom (bottom_depth_m()).
struct SounderSimConfig {
  bool enabled = true;
  double rate_hz = 2.0;
  /// 1 m aft of the reference point (the waterline), 0.5 m below it: the draft.
  Eigen::Vector3d lever_arm_b_m{-1.0, 0.0, 0.5};
  double sigma_m = 0.03;          ///< one ping's noise
  double sigma_fraction = 0.002;  ///< ∝ range: the sound speed known to 3 m/s in 1500
  double latency_s = 0.05;
};

/// A speed log (through the water) in the scenario's current.
struct SpeedLogSimConfig {
  bool enabled = true;
  double rate_hz = 1.0;
  double sigma_mps = 0.03;
  double latency_s = 0.1;
  double scale_error = 0.0;  ///< the log reads (1 + this) × the true speed through the water
};

/// Timing errors a real installation has (`seafuse calibrate timing` estimates
/// them): each is a sensor's time stamp minus the true time of what it reports,
/// against the GPS positions' time. Zero: every stamp true.
struct TimingErrorConfig {
  /// The IMU's samples carry this offset (negative: stamped early).
  double imu_stamp_offset_s = 0.0;
  /// The receiver's velocity lags its positions: the velocity stamped t is the
  /// antenna's at t − this (its Doppler filter's delay).
  double gps_velocity_lag_s = 0.0;
  /// The compass's heading stamped t is the heading at t − this: a delay its
  /// configured latency does not account for.
  double compass_lag_s = 0.0;
};

struct ScenarioConfig {
  std::uint64_t seed = 1;
  TimeNs start_ns = 0;
  /// Lake Geneva, 2 km off Lausanne-Ouchy, on the water (surface 372 m above sea
  /// level; geoid separation there ≈ 49.5 m, assumed).
  double origin_lat_deg = 46.4900;
  double origin_lon_deg = 6.6200;
  double water_msl_m = 372.0;
  double geoid_separation_m = 49.5;
  LawnmowerConfig path;
  WaveConfig waves;
  /// The water's velocity over ground: a weak lake current, 0.16 m/s to the ENE.
  /// The boat crabs into it to hold its lines (vessel_motion.hpp).
  Eigen::Vector3d water_current_ned_mps{0.05, 0.15, 0.0};
  double imu_rate_hz = 100.0;
  ImuErrorConfig imu;
  GpsSimConfig gps;
  CompassSimConfig compass;
  SondeSimConfig sonde;
  SounderSimConfig sounder;
  SpeedLogSimConfig speed_log;
  /// The Earth's field: inclination (down positive) and strength at the lake.
  double field_inclination_deg = 63.0;
  double field_strength_gauss = 0.47;
  double noise_scale = 1.0;  ///< multiplies every sensor noise
  TimingErrorConfig timing;

  // Scenario switches.
  double gps_outage_start_s = -1, gps_outage_s = 0;
  double gps_jump_start_s = -1, gps_jump_s = 0, gps_jump_east_m = 0;
  bool second_imu = false;
  /// From this time the second IMU's gyro z bias grows by this much per second.
  double faulty_imu_start_s = -1, faulty_imu_gyro_ramp_dps_per_s = 0;
};

struct ImuReading {
  int imu = 0;  ///< 0 or 1 (the second IMU)
  double t_s = 0;
  Eigen::Vector3d omega_b_rps, f_b_mps2, mag_b_gauss;
};

struct GpsReading {
  double t_s = 0;
  bool valid = true;            ///< false during an outage (the receiver reports no fix)
  Eigen::Vector3d antenna_llh;  ///< noisy
  Eigen::Vector3d sigma_ned_m;
  double hdop = 1.0;
  int satellites = 10;
  Eigen::Vector3d v_ned_mps;  ///< noisy antenna velocity
};

/// One sonde line's true field values (at the probe, before any lag) and what the
/// sonde reports (noise and the DO probe's lag included), in sonde_columns() order.
struct SondeReading {
  double t_s = 0;
  Eigen::Vector3d probe_llh;  ///< the probe's true position
  std::vector<double> truth, reported;
};

/// The simulated sonde's columns as a 6-series header names them: (name, unit).
const std::vector<std::pair<std::string, std::string>>& sonde_columns();
/// Decimals printed per column.
const std::vector<int>& sonde_decimals();

struct SounderReading {
  double t_s = 0;
  double range_m = 0;  ///< measured along the beam, noisy
  double true_range_m = 0;
  Eigen::Vector3d bottom_llh;      ///< the bottom point the beam reaches (φ, λ rad, h m)
  double bottom_depth_m = 0;       ///< that point's depth below the mean water surface
  double water_temperature_c = 0;  ///< at the transducer
};

struct SpeedLogReading {
  double t_s = 0;
  Eigen::Vector2d water_b_mps;   ///< through the water, forward and starboard, noisy
  Eigen::Vector2d ground_b_mps;  ///< over ground, forward and starboard, noisy
  double heading_true_deg = 0;
};

/// The simulated lake's depth below its mean surface at a point of the local
/// plane around the origin: a 5 m swell every 300 m north, sloping down to the east.
double bottom_depth_m(double north_m, double east_m);

struct CompassReading {
  double t_s = 0;
  double sensor_heading_deg = 0;  ///< what the compass reports (magnetic, before deviation)
};

class ScenarioSink {
 public:
  virtual ~ScenarioSink() = default;
  virtual void truth(const TrueState&) {}
  virtual void imu(const ImuReading&) {}
  virtual void gps(const GpsReading&) {}
  virtual void compass(const CompassReading&) {}
  virtual void sonde(const SondeReading&) {}
  virtual void sounder(const SounderReading&) {}
  virtual void speed_log(const SpeedLogReading&) {}
};

/// The deviation the simulated compass has, degrees (magnetic − sensor), at a
/// magnetic heading: what a compass swing would measure.
double compass_deviation_deg(const CompassSimConfig& c, double magnetic_heading_deg);

/// The Earth's field in NED, Gauss, from the scenario's declination and inclination.
Eigen::Vector3d earth_field_ned(const ScenarioConfig& c);

/// Runs the scenario at the IMU rate; truth() is called at every IMU tick.
void run_scenario(const ScenarioConfig& config, ScenarioSink& sink);

}  // namespace sf::sim
