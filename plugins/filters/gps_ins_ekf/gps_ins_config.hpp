#pragma once
// What the GPS/INS filter is told: its noise model, initial uncertainty,
// gates, recovery and aiding settings (gps_ins_ekf_plugin.cpp reads them from
// the vessel file; config/example-vessel.yaml documents each key).

#include <string>

#include "ins_types.hpp"

namespace sf::ins {

/// A surface vessel's constraints on the dead reckoning (vessel_constraints.hpp;
/// docs/gps_ins_ekf.md, "Vessel constraints" derives each default).
struct VesselConstraintsConfig {
  bool enabled = true;
  /// false: only while dead reckoning (no fix accepted for dead_reckoning_after_s).
  bool always = false;
  double rate_hz = 1.0;
  double sigma_heave_m = 0.3;         ///< the height about the water's level
  double sigma_heave_rate_mps = 0.2;  ///< the vertical velocity about zero
  double sigma_leeway_mps = 0.1;      ///< across the bow, through the water
  double sigma_current_mps = 0.3;     ///< the current before anything is learnt
  double current_drift_mps_per_sqrt_s = 0.002;
  double water_level_time_constant_s = 60.0;
};

/// The record a smoother reads after the survey (smoothing_record.hpp;
/// docs/smoothing.md). Off while `record` is empty.
struct SmoothingConfig {
  std::string record;  ///< base path: <record>.epochs and <record>.samples
  double max_epoch_interval_s = 1.0;
  double sample_interval_s = 0.0;  ///< 0: every IMU sample
};

struct GpsInsConfig {
  ImuNoise noise;
  double alignment_s = 5.0;
  double init_sigma_roll_pitch_deg = 2.0;
  double init_sigma_velocity_mps = 1.0;
  double init_sigma_gyro_bias_dps = 0.3;
  double init_sigma_accel_bias_mps2 = 0.1;
  double init_sigma_gyro_scale = 0.01;
  double init_sigma_accel_scale = 0.005;
  /// auto (compass, else magnetometer, else GPS course), compass, magnetometer, gps_course.
  std::string heading_source = "auto";
  double gps_course_min_speed_mps = 1.0;
  double sigma_gps_course_deg = 5.0;
  /// Gate probabilities per measurement type; 0 turns a gate off.
  double gate_gps_position = 0.9999;
  double gate_gps_velocity = 0.9999;
  double gate_heading = 0.9999;
  double gate_magnetometer = 0.9999;
  double gate_vessel_constraints = 0.9999;
  /// Gating and recovery (track_monitor.hpp): after gps_inflate_after_s of
  /// rejected GPS tests whose innovation lies within the glitch radius the
  /// covariance grows by it; after gps_reset_after_s of rejections, or when the
  /// last innovation_window accepted tests average more than gps_lost_nis_ratio
  /// NIS per dof (0: never), position and velocity restart from the GPS.
  double gps_inflate_after_s = 1.0;
  double gps_glitch_radius_m = 5.0;
  double gps_velocity_glitch_mps = 1.0;
  double gps_reset_after_s = 10.0;
  double gps_lost_nis_ratio = 4.0;
  /// Noise floors, 1σ: a measurement's stated σ below one is raised to it
  /// (docs/gps_ins_ekf.md says why each is what it is).
  double floor_gps_position_m = 0.03;
  double floor_gps_velocity_mps = 0.02;
  double floor_heading_deg = 0.1;
  double floor_magnetometer_gauss = 0.001;
  /// Each aiding sensor's stated noise scaled by what its innovations show
  /// (noise_scale.hpp), over about this many accepted tests, at most by
  /// noise_max_scale (1: never).
  int noise_window = 50;
  double noise_max_scale = 100.0;
  /// With no accepted fix for this long, states say kDeadReckoning.
  double dead_reckoning_after_s = 2.0;
  /// A speed log aids the dead reckoning: its readings (corrected by the current
  /// learnt while fixes came) are fused once no fix has been accepted for this long.
  double water_speed_after_gps_s = 2.0;
  double current_time_constant_s = 120.0;       ///< the current's mean remembers this long
  double current_drift_mps_per_sqrt_s = 0.002;  ///< how fast it may change unseen (≈ 0.05 m/s in 10 min)
  bool use_magnetometer = false;
  Vector3 earth_field_ned_gauss = Vector3::Zero();
  double sigma_magnetometer_gauss = 0.01;
  double magnetometer_rate_hz = 5.0;
  /// Declination applied to a magnetometer heading at alignment (rad, E positive).
  double declination_rad = 0.0;
  double max_imu_step_s = 0.02;  ///< longer gaps are integrated in steps of this
  /// The covariance is propagated once per this much IMU time, the mean at every
  /// sample (ErrorStateKf::set_covariance_interval; 0: every sample).
  double covariance_interval_s = 0.04;
  int innovation_window = 20;
  VesselConstraintsConfig vessel_constraints;
  SmoothingConfig smoothing;
};

}  // namespace sf::ins
