// The GPS/INS EKF filter plugin: YAML parameters → GpsInsConfig, and the glue.

#include "gps_ins_filter.hpp"
#include "measurement_models.hpp"
#include "sf/geodesy.hpp"
#include "sf/plugin_export.hpp"

namespace sf {

namespace {

// `vessel_constraints:` (config/example-vessel.yaml documents each key).
ins::VesselConstraintsConfig vessel_constraints_from_yaml(const YamlNode& node, double current_drift) {
  ins::VesselConstraintsConfig c;
  c.current_drift_mps_per_sqrt_s = current_drift;
  Params v(node);
  c.enabled = v.get("enabled", c.enabled);
  c.always = v.get<std::string>("apply", "outage", [](const std::string& a) {
    return a == "outage" || a == "always" ? "" : "must be outage or always";
  }) == "always";
  c.rate_hz = v.get("rate_hz", c.rate_hz, [](const double& r) {
    return r >= 0.01 && r <= 100 ? std::string() : "must be in [0.01, 100] Hz";
  });
  c.sigma_heave_m = v.get("heave_m", c.sigma_heave_m, positive);
  c.sigma_heave_rate_mps = v.get("heave_rate_mps", c.sigma_heave_rate_mps, positive);
  c.sigma_leeway_mps = v.get("leeway_mps", c.sigma_leeway_mps, positive);
  c.sigma_current_mps = v.get("current_prior_mps", c.sigma_current_mps, positive);
  c.water_level_time_constant_s = v.get("water_level_time_constant_s", c.water_level_time_constant_s, positive);
  v.finish();
  return c;
}

ins::GpsInsConfig config_from_yaml(const YamlNode& node) {
  ins::GpsInsConfig c;
  Params p(node);
  {
    Params n(p.at("imu_noise"));
    c.noise.gyro_noise_rps_rthz = n.get("gyro_noise_rps_rthz", c.noise.gyro_noise_rps_rthz, positive);
    c.noise.gyro_bias_walk_rps2_rthz = n.get("gyro_bias_walk_rps2_rthz", c.noise.gyro_bias_walk_rps2_rthz, positive);
    c.noise.accel_noise_mps2_rthz = n.get("accel_noise_mps2_rthz", c.noise.accel_noise_mps2_rthz, positive);
    c.noise.accel_bias_walk_mps3_rthz = n.get("accel_bias_walk_mps3_rthz", c.noise.accel_bias_walk_mps3_rthz, positive);
    n.finish();
  }
  // Both become nanosecond counts: bounded so the conversion stays defined
  // (1e300 was undefined behaviour, as the sensors' latency_ms was before).
  c.alignment_s = p.get("alignment_s", c.alignment_s,
                        [](const double& v) { return v > 0 && v <= 3600 ? std::string() : "must be in (0, 3600] s"; });
  {
    Params i(p.at("initial"));
    c.init_sigma_roll_pitch_deg = i.get("sigma_roll_pitch_deg", c.init_sigma_roll_pitch_deg, positive);
    c.init_sigma_velocity_mps = i.get("sigma_velocity_mps", c.init_sigma_velocity_mps, positive);
    c.init_sigma_gyro_bias_dps = i.get("sigma_gyro_bias_dps", c.init_sigma_gyro_bias_dps, positive);
    c.init_sigma_accel_bias_mps2 = i.get("sigma_accel_bias_mps2", c.init_sigma_accel_bias_mps2, positive);
    c.init_sigma_gyro_scale = i.get("sigma_gyro_scale", c.init_sigma_gyro_scale, positive);
    c.init_sigma_accel_scale = i.get("sigma_accel_scale", c.init_sigma_accel_scale, positive);
    i.finish();
  }
  c.covariance_interval_s = p.get("covariance_interval_s", c.covariance_interval_s, [](const double& v) {
    return v >= 0 && v <= 0.1 ? std::string() : "must be in [0, 0.1] s (0: at every IMU sample)";
  });
  c.heading_source = p.get<std::string>("heading_source", c.heading_source, [](const std::string& v) {
    return v == "auto" || v == "compass" || v == "magnetometer" || v == "gps_course"
               ? ""
               : "must be auto, compass, magnetometer or gps_course";
  });
  c.gps_course_min_speed_mps = p.get("gps_course_min_speed_mps", c.gps_course_min_speed_mps, positive);
  c.sigma_gps_course_deg = p.get("sigma_gps_course_deg", c.sigma_gps_course_deg, positive);
  {
    Params g(p.at("gates"));
    c.gate_gps_position = g.get("gps_position", c.gate_gps_position, gate_probability);
    c.gate_gps_velocity = g.get("gps_velocity", c.gate_gps_velocity, gate_probability);
    c.gate_heading = g.get("heading", c.gate_heading, gate_probability);
    c.gate_magnetometer = g.get("magnetometer", c.gate_magnetometer, gate_probability);
    c.gate_vessel_constraints = g.get("vessel_constraints", c.gate_vessel_constraints, gate_probability);
    g.finish();
  }
  c.gps_reset_after_s = p.get("gps_reset_after_s", c.gps_reset_after_s, positive);
  c.gps_inflate_after_s = p.get("gps_inflate_after_s", c.gps_inflate_after_s, non_negative);
  c.gps_glitch_radius_m = p.get("gps_glitch_radius_m", c.gps_glitch_radius_m, non_negative);
  c.gps_velocity_glitch_mps = p.get("gps_velocity_glitch_mps", c.gps_velocity_glitch_mps, non_negative);
  c.gps_lost_nis_ratio = p.get("gps_lost_nis_ratio", c.gps_lost_nis_ratio, [](const double& v) {
    return v == 0 || v >= 1.5 ? std::string() : "must be 0 (off) or at least 1.5 (a consistent filter averages 1)";
  });
  {
    Params f(p.at("noise_floor"));
    c.floor_gps_position_m = f.get("gps_position_m", c.floor_gps_position_m, non_negative);
    c.floor_gps_velocity_mps = f.get("gps_velocity_mps", c.floor_gps_velocity_mps, non_negative);
    c.floor_heading_deg = f.get("heading_deg", c.floor_heading_deg, non_negative);
    c.floor_magnetometer_gauss = f.get("magnetometer_gauss", c.floor_magnetometer_gauss, non_negative);
    f.finish();
  }
  c.dead_reckoning_after_s = p.get("dead_reckoning_after_s", c.dead_reckoning_after_s, positive);
  {
    Params w(p.at("water_speed"));
    c.water_speed_after_gps_s = w.get("after_gps_s", c.water_speed_after_gps_s, positive);
    c.current_time_constant_s = w.get("current_time_constant_s", c.current_time_constant_s, positive);
    c.current_drift_mps_per_sqrt_s =
        w.get("current_drift_mps_per_sqrt_s", c.current_drift_mps_per_sqrt_s, non_negative);
    w.finish();
  }
  if (YamlNode mag = p.at("magnetometer"); mag.defined()) {
    Params m(mag);
    c.use_magnetometer = m.get("enabled", true);
    const double declination = m.require<double>("declination_deg");
    const double inclination = m.require<double>("inclination_deg");
    const double strength = m.require<double>("strength_gauss", positive);
    c.declination_rad = deg_to_rad(declination);
    c.earth_field_ned_gauss = ins::earth_field_ned(c.declination_rad, deg_to_rad(inclination), strength);
    c.sigma_magnetometer_gauss = m.get("sigma_gauss", c.sigma_magnetometer_gauss, positive);
    c.magnetometer_rate_hz = m.get("rate_hz", c.magnetometer_rate_hz, [](const double& v) {
      return v >= 0.001 && v <= 1000 ? std::string() : "must be in [0.001, 1000] Hz";
    });
    m.finish();
  }
  {
    Params n(p.at("noise_adaptation"));
    c.noise_window =
        n.get<int>("window", c.noise_window, [](const int& v) { return v >= 5 ? "" : "must be at least 5"; });
    c.noise_max_scale = n.get("max_scale", c.noise_max_scale, [](const double& v) {
      return v >= 1 && v <= 1e6 ? std::string() : "must be in [1, 1e6] (1: no adaptation)";
    });
    n.finish();
  }
  c.innovation_window = p.get<int>("innovation_window", c.innovation_window,
                                   [](const int& v) { return v >= 5 ? "" : "must be at least 5"; });
  c.vessel_constraints = vessel_constraints_from_yaml(p.at("vessel_constraints"), c.current_drift_mps_per_sqrt_s);
  {
    Params s(p.at("smoothing"));
    c.smoothing.record = s.get<std::string>("record", c.smoothing.record);
    c.smoothing.max_epoch_interval_s =
        s.get("max_epoch_interval_s", c.smoothing.max_epoch_interval_s,
              [](const double& v) { return v >= 0.01 && v <= 60 ? std::string() : "must be in [0.01, 60] s"; });
    c.smoothing.sample_interval_s = s.get("sample_interval_s", c.smoothing.sample_interval_s, non_negative);
    s.finish();
  }
  p.finish();
  return c;
}

}  // namespace

class GpsInsEkfPlugin : public FilterPlugin {
 public:
  explicit GpsInsEkfPlugin(const FilterSetup& setup) : filter_(config_from_yaml(setup.params), setup.inputs) {}

  void process(const Measurement& m, FilterContext& context) override {
    if (filter_.process(m, context.log()) && context.wants_state(m.header.t_valid_ns)) {
      if (auto s = filter_.state()) context.publish(*s);
    }
  }

  std::optional<FusedState> predict(TimeNs t_ns) const override { return filter_.predict(t_ns); }
  FilterHealthReport health() const override { return filter_.health(); }

  void finish(FilterContext& context) override {
    filter_.finish();
    const auto& c = filter_.counters();
    context.log().info("fused: " + std::to_string(c.fused_position) + " positions, " +
                       std::to_string(c.fused_velocity) + " velocities, " + std::to_string(c.fused_heading) +
                       " headings, " + std::to_string(c.fused_magnetometer) + " magnetometer, " +
                       std::to_string(c.fused_water_speed) + " water speed");
    context.log().info("rejected: " + std::to_string(c.rejected_position) + " positions, " +
                       std::to_string(c.rejected_velocity) + " velocities, " + std::to_string(c.rejected_heading) +
                       " headings, " + std::to_string(c.rejected_magnetometer) + " magnetometer; " +
                       std::to_string(c.gps_resets) + " resets to GPS, " + std::to_string(c.gps_inflations) +
                       " covariance inflations, " + std::to_string(c.covariance_repairs) + " covariance repairs, " +
                       std::to_string(c.imu_switches) + " IMU switches");
    if (!filter_.aligned()) context.log().warn("never aligned (needs IMU, a fix, and a heading source)");
  }

 private:
  ins::GpsInsFilter filter_;
};

}  // namespace sf

SF_FILTER_PLUGIN("gps_ins_ekf", sf::GpsInsEkfPlugin)
