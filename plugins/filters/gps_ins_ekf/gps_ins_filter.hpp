#pragma once
// The GPS/INS filter's control: which measurement to fuse and when (the EKF core
// does the how). Alignment, the primary IMU, gates, the reset to GPS, dead
// reckoning, fault isolation, and the fused state. No I/O: measurements in,
// states out.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "coarse_alignment.hpp"
#include "error_state_kf.hpp"
#include "fault_monitor.hpp"
#include "gps_ins_config.hpp"
#include "gps_restart.hpp"
#include "noise_scale.hpp"
#include "recent_gps.hpp"
#include "sf/filter_plugin.hpp"
#include "smoothing_record.hpp"
#include "track_monitor.hpp"
#include "vessel_constraints.hpp"
#include "water_current.hpp"

namespace sf::ins {

class GpsInsFilter {
 public:
  GpsInsFilter(GpsInsConfig config, std::vector<FilterInput> inputs);

  /// Fuses one measurement (in time order). True when a new state is ready: after
  /// each sample of the primary IMU, once aligned.
  bool process(const Measurement& m, PluginLog& log);
  /// After the last measurement: completes the smoother's record, if kept.
  void finish();

  bool aligned() const { return aligned_; }
  std::optional<FusedState> state() const;
  std::optional<FusedState> predict(TimeNs t_ns) const;
  const ErrorStateKf& kf() const { return kf_; }
  int primary_imu() const { return primary_; }
  std::uint32_t faulty_inputs() const;

  struct Counters {
    std::uint64_t rejected_position = 0, rejected_velocity = 0, rejected_heading = 0, rejected_magnetometer = 0,
                  rejected_water_speed = 0, rejected_vessel_constraints = 0;
    /// Updates applied, per kind: what proves an aiding path runs at all.
    std::uint64_t fused_position = 0, fused_velocity = 0, fused_heading = 0, fused_magnetometer = 0,
                  fused_water_speed = 0, fused_vessel_constraints = 0;
    /// Speed-log readings that taught the current (while fixes came).
    std::uint64_t current_samples = 0;
    std::uint64_t gps_resets = 0, gps_inflations = 0, covariance_repairs = 0, imu_switches = 0, imu_gaps = 0;
  };
  const Counters& counters() const { return counters_; }
  const FilterHealthReport& health() const { return health_.report(); }
  const VesselConstraints& vessel_constraints() const { return constraints_; }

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
  void on_water_speed(const Measurement& m, const WaterSpeed& w);
  /// No fix accepted for dead_reckoning_after_s (or none yet).
  bool dead_reckoning(TimeNs t) const;
  /// At the primary IMU's samples: learn the water while fixes hold; fuse the
  /// surface vessel's constraints when they are due.
  void apply_vessel_constraints(TimeNs t);
  void try_initialise(TimeNs t_ns, PluginLog& log);
  /// True when the covariance moved too (it may gather samples first).
  bool propagate_to(TimeNs t_ns);
  /// A GPS test's outcome, for the health report and the track monitors;
  /// restarts from GPS when a monitor says the filter has lost track.
  /// `innovation`: in metres (position, NED) or m/s (velocity); `block` the
  /// error-state block a covariance inflation applies to.
  void review_gps_test(TrackMonitor& monitor, const char* kind, TimeNs t, const UpdateResult& r, double gate,
                       const NoiseScale& noise, const Vector3& innovation, int block, PluginLog& log);
  void restart_from_gps_now(TimeNs t, const std::string& reason, PluginLog& log);
  struct HeadingChoice {
    double yaw_rad, sigma_rad;
    const char* source;
  };
  /// The alignment's heading from the configured source, if it has one now.
  std::optional<HeadingChoice> initial_heading(TimeNs t, const RecentGps::Velocity* velocity) const;
  /// Aiding-sensor fault bookkeeping after a window changed.
  void review_aiding_faults(PluginLog& log);
  bool aiding_abnormal() const;
  FusedState make_state(const ErrorStateKf& kf, TimeNs t_ns) const;

  GpsInsConfig config_;
  std::vector<Input> inputs_;
  double gate_pos_ = 0, gate_vel_2d_ = 0, gate_vel_3d_ = 0, gate_heading_ = 0, gate_mag_ = 0, gate_water_1d_ = 0;
  double gate_constraints_2d_ = 0, gate_constraints_3d_ = 0;
  ErrorStateKf kf_;
  CoarseAlignment alignment_;
  bool aligned_ = false;
  int primary_ = -1;
  TimeNs t_ns_ = 0;
  ImuInput last_imu_;
  RecentGps gps_;  ///< for the alignment and a restart
  // Latest heading data seen during alignment.
  std::optional<std::pair<TimeNs, double>> latest_compass_rad_;  ///< true heading of the body
  std::optional<Vector3> latest_mag_b_;
  double sigma_yaw_at_alignment_rad_ = 0;
  TrackMonitor position_track_, velocity_track_;
  TimeNs last_gps_accept_ns_ = 0;
  TimeNs covariance_repaired_ns_ = -1;
  Counters counters_;
  AidingHealthTracker health_;
  WaterCurrentTracker current_;
  VesselConstraints constraints_;
  std::unique_ptr<SmoothingRecorder> recorder_;  ///< config_.smoothing.record set
};

}  // namespace sf::ins
