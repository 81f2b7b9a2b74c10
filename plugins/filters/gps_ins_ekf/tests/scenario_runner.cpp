#include "scenario_runner.hpp"

#include <cmath>

#include "measurement_models.hpp"
#include "sf/geodesy.hpp"

namespace sf::ins::test {

namespace {

class DiscardLog : public PluginLog {
 public:
  void log(LogLevel, std::string_view) override {}
};

Measurement make(double t_s, TimeNs start, std::string_view sensor, auto payload) {
  Measurement m;
  m.header.sensor = sensor;
  m.header.t_valid_ns = start + seconds_to_ns(t_s);
  m.header.t_receive_ns = m.header.t_valid_ns;
  m.data = payload;
  return m;
}

class FilterSink : public sim::ScenarioSink {
 public:
  FilterSink(const sim::ScenarioConfig& c, GpsInsFilter& f, double rate_hz,
             const std::function<void(const StateError&)>& each, const RunOptions& options)
      : c_(c), filter_(f), every_(std::max(1L, std::lround(c.imu_rate_hz / rate_hz))), each_(each), options_(options) {}

  void truth(const sim::TrueState& s) override { truth_ = s; }

  void imu(const sim::ImuReading& r) override {
    ImuSample s;
    s.omega_b_rps = r.omega_b_rps;
    s.f_b_mps2 = r.f_b_mps2;
    if (options_.separate_magnetometer && r.imu == 0) {
      ImuSample mag;
      mag.has_specific_force = mag.has_angular_rate = false;
      mag.mag_b_gauss = r.mag_b_gauss;
      filter_.process(make(r.t_s, c_.start_ns, "mag", mag), log_);
    } else {
      s.mag_b_gauss = r.mag_b_gauss;
    }
    const bool ready = filter_.process(make(r.t_s, c_.start_ns, r.imu == 0 ? "imu" : "imu_b", s), log_);
    if (!ready || tick_++ % every_ != 0) return;
    const auto state = filter_.state();
    StateError e;
    e.t_s = r.t_s;
    e.truth = truth_;
    e.error = state_error(*state, truth_);
    e.cov = state->cov;
    e.gps_present = gps_present_;
    e.status = state->status;
    each_(e);
  }

  void gps(const sim::GpsReading& g) override {
    gps_present_ = g.valid;
    if (!g.valid) return;
    GnssFix f;
    f.lat_deg = rad_to_deg(g.antenna_llh.x());
    f.lon_deg = rad_to_deg(g.antenna_llh.y());
    f.height_m = g.antenna_llh.z();
    f.fix = FixType::gps;
    f.cov_ned_m2 = g.sigma_ned_m.cwiseAbs2().asDiagonal();
    filter_.process(make(g.t_s, c_.start_ns, "gps", f), log_);
    if (!options_.gps_velocity) return;
    GnssVelocity v;
    v.v_ned_mps = g.v_ned_mps;
    v.v_ned_mps.z() = 0;
    v.has_vertical = false;
    const double var = c_.noise_scale * c_.noise_scale * c_.gps.velocity_sigma_mps * c_.gps.velocity_sigma_mps;
    v.cov_ned_m2ps2 = Eigen::Vector3d(var, var, 0).asDiagonal();
    filter_.process(make(g.t_s, c_.start_ns, "gps", v), log_);
  }

  void speed_log(const sim::SpeedLogReading& r) override {
    if (!options_.speed_log) return;
    WaterSpeed w;
    w.forward_mps = r.water_b_mps.x();
    w.starboard_mps = r.water_b_mps.y();
    w.sigma_mps = c_.noise_scale * c_.speed_log.sigma_mps;
    filter_.process(make(r.t_s, c_.start_ns, "log", w), log_);
  }

  void compass(const sim::CompassReading& r) override {
    if (options_.heading_sensor.empty()) return;
    // What the compass plugin makes of it: deviation and declination applied.
    Attitude a;
    const double magnetic = r.sensor_heading_deg + sim::compass_deviation_deg(c_.compass, r.sensor_heading_deg);
    a.heading_true_deg = std::fmod(magnetic + c_.compass.declination_deg + 360.0, 360.0);
    // The deviation model is evaluated at the sensor, not the magnetic, heading:
    // a residual of ≤ 0.1°, covered by a slightly larger σ.
    a.sigma_heading_deg = std::hypot(c_.noise_scale * c_.compass.sigma_deg, 0.1);
    filter_.process(make(r.t_s, c_.start_ns, options_.heading_sensor, a), log_);
  }

 private:
  const sim::ScenarioConfig& c_;
  GpsInsFilter& filter_;
  long every_;
  long tick_ = 0;
  const std::function<void(const StateError&)>& each_;
  const RunOptions& options_;
  sim::TrueState truth_;
  bool gps_present_ = true;
  DiscardLog log_;
};

}  // namespace

Eigen::Matrix<double, 9, 1> state_error(const FusedState& state, const sim::TrueState& truth) {
  Eigen::Matrix<double, 9, 1> error;
  const double lat = truth.p_llh.x(), h = truth.p_llh.z();
  const double M = wgs84::meridian_radius_m(lat) + h, N = wgs84::prime_vertical_radius_m(lat) + h;
  error.segment<3>(0) << (deg_to_rad(state.lat_deg) - lat) * M,
      std::remainder(deg_to_rad(state.lon_deg) - truth.p_llh.y(), 2 * kPi) * N * std::cos(lat), -(state.height_m - h);
  error.segment<3>(3) = state.v_ned_mps - truth.v_ned_mps;
  // C_nb,true = (I + [ψ×]) C_nb,est: ψ is the rotation vector of C_true C_estᵀ, sign
  // chosen so that error = estimate − truth like the other blocks: −ψ.
  const Eigen::AngleAxisd aa(Eigen::Matrix3d(truth.C_nb * state.q_nb.toRotationMatrix().transpose()));
  error.segment<3>(6) = -aa.angle() * aa.axis();
  return error;
}

GpsInsConfig matched_config(const sim::ScenarioConfig& s) {
  GpsInsConfig c;
  c.noise.gyro_noise_rps_rthz = s.noise_scale * s.imu.gyro_noise_rps_rthz;
  c.noise.gyro_bias_walk_rps2_rthz = s.imu.gyro_bias_walk_rps2_rthz;
  c.noise.accel_noise_mps2_rthz = s.noise_scale * s.imu.accel_noise_mps2_rthz;
  c.noise.accel_bias_walk_mps3_rthz = s.imu.accel_bias_walk_mps3_rthz;
  c.init_sigma_gyro_bias_dps = rad_to_deg(s.imu.gyro_bias_sigma_rps);
  c.init_sigma_accel_bias_mps2 = s.imu.accel_bias_sigma_mps2;
  c.init_sigma_gyro_scale = s.imu.gyro_scale_sigma;
  c.init_sigma_accel_scale = s.imu.accel_scale_sigma;
  return c;
}

sim::ScenarioConfig survey(double duration_s, std::uint64_t seed) {
  sim::ScenarioConfig c;
  c.seed = seed;
  c.start_ns = *utc_to_ns(2026, 6, 15, 9, 0, 0);
  c.path.duration_s = duration_s;
  return c;
}

GpsInsConfig with_magnetometer(GpsInsConfig c, const sim::ScenarioConfig& s) {
  c.use_magnetometer = true;
  c.declination_rad = deg_to_rad(s.compass.declination_deg);
  c.earth_field_ned_gauss =
      earth_field_ned(c.declination_rad, deg_to_rad(s.field_inclination_deg), s.field_strength_gauss);
  c.sigma_magnetometer_gauss = s.noise_scale * s.imu.mag_noise_gauss;
  return c;
}

GpsInsFilter run_filter(const sim::ScenarioConfig& scenario, const GpsInsConfig& config, double rate_hz,
                        const std::function<void(const StateError&)>& each, const RunOptions& options) {
  std::vector<FilterInput> inputs{{"imu", {}}, {"gps", {}}, {"compass", {}}};
  inputs[1].mounting.lever_arm_b_m = scenario.gps.lever_arm_b_m;
  if (scenario.second_imu) inputs.push_back({"imu_b", {}});
  inputs.push_back({"mag", {}});
  inputs.push_back({"log", {}});
  GpsInsFilter filter(config, inputs);
  FilterSink sink(scenario, filter, rate_hz, each, options);
  sim::run_scenario(scenario, sink);
  return filter;
}

}  // namespace sf::ins::test
