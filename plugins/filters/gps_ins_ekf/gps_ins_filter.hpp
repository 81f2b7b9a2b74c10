#pragma once
// The GPS/INS filter's control: which measurement to fuse and when (the EKF core
// does the how). Alignment, the primary IMU, gates, the reset to GPS, dead
// reckoning, fault isolation, and the fused state. No I/O: measurements in,
// states out.

#include <cstdint>
#include <deque>
#include <optional>
#include <string>
#include <vector>

#include "coarse_alignment.hpp"
#include "error_state_kf.hpp"
#include "fault_monitor.hpp"
#include "gps_restart.hpp"
#include "noise_scale.hpp"
#include "sf/filter_plugin.hpp"
#include "track_monitor.hpp"

namespace sf::ins {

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
  bool use_magnetometer = false;
  Vector3 earth_field_ned_gauss = Vector3::Zero();
  double sigma_magnetometer_gauss = 0.01;
  double magnetometer_rate_hz = 5.0;
  /// Declination applied to a magnetometer heading at alignment (rad, E positive).
  double declination_rad = 0.0;
  double max_imu_step_s = 0.02;  ///< longer gaps are integrated in steps of this
  int innovation_window = 20;
};

class GpsInsFilter {
 public:
  GpsInsFilter(GpsInsConfig config, std::vector<FilterInput> inputs);

  /// Fuses one measurement (in time order). True when a new state is ready: after
  /// each sample of the primary IMU, once aligned.
  bool process(const Measurement& m, PluginLog& log);

  bool aligned() const { return aligned_; }
  std::optional<FusedState> state() const;
  std::optional<FusedState> predict(TimeNs t_ns) const;
  const ErrorStateKf& kf() const { return kf_; }
  int primary_imu() const { return primary_; }
  std::uint32_t faulty_inputs() const;

  struct Counters {
    std::uint64_t rejected_position = 0, rejected_velocity = 0, rejected_heading = 0,
                  rejected_magnetometer = 0;
    /// Updates applied, per kind: what proves an aiding path runs at all.
    std::uint64_t fused_position = 0, fused_velocity = 0, fused_heading = 0, fused_magnetometer = 0;
    std::uint64_t gps_resets = 0, gps_inflations = 0, covariance_repairs = 0, imu_switches = 0, imu_gaps = 0;
  };
  const Counters& counters() const { return counters_; }
  const FilterHealthReport& health() const { return health_.report(); }

 private:
  struct Input {
    Input(const FilterInput& in, const GpsInsConfig& c)
        : sensor(in.sensor),
          mounting(in.mounting),
          C_bs(in.mounting.C_bs()),
          position(3, c.innovation_window),
          heading(1, c.innovation_window),
          position_noise(c.noise_window, c.noise_max_scale),
          velocity_noise(c.noise_window, c.noise_max_scale),
          heading_noise(c.noise_window, c.noise_max_scale),
          magnetometer_noise(c.noise_window, c.noise_max_scale) {}
    std::string sensor;
    Mounting mounting;
    Matrix3 C_bs;
    InnovationWindow position, heading;
    NoiseScale position_noise, velocity_noise, heading_noise, magnetometer_noise;
    std::optional<ImuCrossCheck> imu_check;
    bool faulty = false;
    bool is_gps = false, is_compass = false, is_imu = false;
    TimeNs last_magnetometer_ns = 0;
  };

  int index_of(std::string_view sensor) const;
  void on_imu(int index, const Measurement& m, const ImuSample& s, PluginLog& log);
  void on_fix(int index, const Measurement& m, const GnssFix& f, PluginLog& log);
  void on_velocity(int index, const Measurement& m, const GnssVelocity& v, PluginLog& log);
  void on_attitude(int index, const Measurement& m, const Attitude& a, PluginLog& log);
  void on_inertial(int index, TimeNs t, const ImuInput& u, PluginLog& log);
  void on_magnetometer(int index, TimeNs t, const Vector3& mag_b, PluginLog& log);
  void try_initialise(TimeNs t_ns, PluginLog& log);
  void propagate_to(TimeNs t_ns);
  /// A GPS test's outcome, for the health report and the track monitors;
  /// restarts from GPS when a monitor says the filter has lost track.
  /// `innovation`: in metres (position, NED) or m/s (velocity); `block` the
  /// error-state block a covariance inflation applies to.
  void review_gps_test(TrackMonitor& monitor, const char* kind, TimeNs t, const UpdateResult& r, double gate,
                       const NoiseScale& noise, const Vector3& innovation, int block, PluginLog& log);
  void restart_from_gps_now(TimeNs t, const std::string& reason, PluginLog& log);
  /// Remembers GPS data for the alignment and a restart; during the alignment,
  /// derives a velocity from successive fixes for a receiver that gives none.
  void remember_fix(int index, TimeNs t, const GnssFix& f);
  /// Aiding-sensor fault bookkeeping after a window changed.
  void review_aiding_faults(PluginLog& log);
  bool aiding_abnormal() const;
  FusedState make_state(const ErrorStateKf& kf, TimeNs t_ns) const;

  GpsInsConfig config_;
  std::vector<Input> inputs_;
  double gate_pos_ = 0, gate_vel_2d_ = 0, gate_vel_3d_ = 0, gate_heading_ = 0, gate_mag_ = 0;
  ErrorStateKf kf_;
  CoarseAlignment alignment_;
  bool aligned_ = false;
  int primary_ = -1;
  TimeNs t_ns_ = 0;
  ImuInput last_imu_;
  // Latest aiding data seen during alignment.
  struct Latest {
    TimeNs t_ns = 0;
    GnssFix fix;
    int input = -1;
  };
  std::optional<Latest> latest_fix_;
  std::optional<std::pair<TimeNs, GnssVelocity>> latest_velocity_;
  /// Fixes of the last few seconds before alignment (a velocity from positions).
  std::deque<Latest> recent_fixes_;
  std::optional<std::pair<TimeNs, GnssVelocity>> derived_velocity_;
  double sigma_yaw_at_alignment_rad_ = 0;
  TrackMonitor position_track_, velocity_track_;
  std::optional<std::pair<TimeNs, double>> latest_compass_rad_;  ///< true heading of the body
  std::optional<Vector3> latest_mag_b_;
  TimeNs last_gps_accept_ns_ = 0;
  TimeNs covariance_repaired_ns_ = -1;
  Counters counters_;
  AidingHealthTracker health_;
};

}  // namespace sf::ins
