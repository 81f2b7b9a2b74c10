#include "sim/survey_scenario.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <random>
#include <stdexcept>

#include "sf/geodesy.hpp"

namespace sf::sim {

double compass_deviation_deg(const CompassSimConfig& c, double psi_m_deg) {
  const double a = deg_to_rad(psi_m_deg);
  return c.deviation_sin_deg * std::sin(a) + c.deviation_cos2_deg * std::cos(2 * a);
}

Eigen::Vector3d earth_field_ned(const ScenarioConfig& c) {
  const double d = deg_to_rad(c.compass.declination_deg), i = deg_to_rad(c.field_inclination_deg);
  return c.field_strength_gauss * Eigen::Vector3d(std::cos(i) * std::cos(d), std::cos(i) * std::sin(d), std::sin(i));
}

const std::vector<std::pair<std::string, std::string>>& sonde_columns() {
  static const std::vector<std::pair<std::string, std::string>> columns{
      {"Temp", "C"}, {"SpCond", "uS/cm"}, {"ODOsat", "%"},     {"ODO", "mg/L"},
      {"pH", ""},    {"Turbid+", "NTU"},  {"Depth", "meters"}, {"Battery", "volts"}};
  return columns;
}

const std::vector<int>& sonde_decimals() {
  static const std::vector<int> decimals{2, 1, 1, 2, 2, 1, 3, 1};
  return decimals;
}

namespace {

// The water the sonde sees: temperature and conductivity rising to the east, DO
// saturation rising to the north, and a cool, fresh, turbid inflow plume.
std::vector<double> water_at(const SondeSimConfig& c, double north, double east, double t_s, double depth) {
  const double d2 =
      (north - c.plume_north_m) * (north - c.plume_north_m) + (east - c.plume_east_m) * (east - c.plume_east_m);
  const double plume = std::exp(-d2 / (2 * c.plume_radius_m * c.plume_radius_m));
  const double temp = 18.0 + 0.004 * east + 0.2 * std::sin(2 * kPi * north / 300.0) - 1.5 * plume;
  const double spcond = 350.0 + 0.05 * east - 80.0 * plume;
  const double do_sat = 95.0 - 0.01 * north - 12.0 * plume;
  // Oxygen solubility in fresh water (mg/L) at temperature T °C (a standard cubic fit).
  const double solubility = 14.62 - 0.3898 * temp + 0.006969 * temp * temp - 0.00005897 * temp * temp * temp;
  const double do_mgl = do_sat / 100.0 * solubility;
  const double ph = 8.1 + 0.0005 * east - 0.2 * plume;
  const double turbidity = 2.0 + 40.0 * plume;
  const double battery = 12.6 - 0.0005 * t_s;
  return {temp, spcond, do_sat, do_mgl, ph, turbidity, depth, battery};
}

// Where the beam from the transducer (NED position `p`, from the origin and the
// mean surface) along `u` meets the bottom: the range r with p_d + r u_d =
// D(p_n + r u_n, p_e + r u_e), by fixed-point iteration (it contracts while the
// bottom's slope along the beam is below the beam's steepness, always here).
double beam_range_m(const Eigen::Vector3d& p, const Eigen::Vector3d& u) {
  double r = (bottom_depth_m(p.x(), p.y()) - p.z()) / u.z();
  for (int i = 0; i < 20; ++i) {
    const double next = (bottom_depth_m(p.x() + r * u.x(), p.y() + r * u.y()) - p.z()) / u.z();
    if (std::abs(next - r) < 1e-9) return next;
    r = next;
  }
  return r;
}

// The antenna's velocity and the heading over the last seconds, so that a sensor
// with a lag reports them as they were (TimingErrorConfig).
class LaggedSignals {
 public:
  void add(double t, const Eigen::Vector3d& v_antenna_ned, double heading_deg) {
    samples_.push_back({t, v_antenna_ned, heading_deg});
    while (samples_.size() > 2 && samples_[1].t < t - kKeptS) samples_.pop_front();
  }
  Eigen::Vector3d velocity_at(double t) const {
    const auto [a, b, w] = bracket(t);
    return (1 - w) * a.v + w * b.v;
  }
  double heading_deg_at(double t) const {
    const auto [a, b, w] = bracket(t);
    // Across north, interpolate the short way round.
    const double step = std::remainder(b.heading_deg - a.heading_deg, 360.0);
    return a.heading_deg + w * step;
  }

 private:
  static constexpr double kKeptS = 3.0;
  struct Sample {
    double t;
    Eigen::Vector3d v;
    double heading_deg;
  };
  struct Bracket {
    const Sample &a, &b;
    double w;
  };
  // Before the first sample (a lag at the start): the first.
  Bracket bracket(double t) const {
    if (t <= samples_.front().t || samples_.size() == 1) return {samples_.front(), samples_.front(), 0.0};
    std::size_t i = samples_.size() - 1;
    while (i > 0 && samples_[i - 1].t > t) --i;
    const Sample &a = samples_[i - 1], &b = samples_[i];
    return {a, b, std::clamp((t - a.t) / (b.t - a.t), 0.0, 1.0)};
  }
  std::deque<Sample> samples_;
};

}  // namespace

double bottom_depth_m(double north_m, double east_m) {
  return 15.0 + 5.0 * std::sin(2 * kPi * north_m / 300.0) + 0.03 * east_m;
}

void run_scenario(const ScenarioConfig& c, ScenarioSink& sink) {
  const double h = c.water_msl_m + c.geoid_separation_m;
  VesselMotion motion(c.path, c.waves, c.origin_lat_deg, c.origin_lon_deg, h, c.water_current_ned_mps);
  ImuErrorConfig imu_config = c.imu;
  for (double* noise :
       {&imu_config.gyro_noise_rps_rthz, &imu_config.accel_noise_mps2_rthz, &imu_config.mag_noise_gauss})
    *noise *= c.noise_scale;
  ImuErrors imu_a(imu_config, c.seed * 7919 + 1), imu_b(imu_config, c.seed * 7919 + 2);
  std::mt19937_64 rng(c.seed);
  // The sounder draws from a stream of its own, so that adding it left every other
  // sensor's noise as it was for a seed.
  std::mt19937_64 sounder_rng(c.seed * 7919 + 3);
  std::mt19937_64 speed_log_rng(c.seed * 7919 + 4);
  std::normal_distribution<double> gauss(0.0, 1.0);
  const Eigen::Vector3d field_n = earth_field_ned(c);

  const auto ticks = static_cast<long>(std::llround(c.path.duration_s * c.imu_rate_hz));
  const double dt = 1.0 / c.imu_rate_hz;
  const long gps_every = std::max(1L, std::lround(c.imu_rate_hz / c.gps.rate_hz));
  const long compass_every = std::max(1L, std::lround(c.imu_rate_hz / c.compass.rate_hz));
  const long sonde_every = std::max(1L, std::lround(c.imu_rate_hz / c.sonde.rate_hz));
  const long sounder_every = std::max(1L, std::lround(c.imu_rate_hz / c.sounder.rate_hz));
  const long speed_log_every = std::max(1L, std::lround(c.imu_rate_hz / c.speed_log.rate_hz));
  static const std::vector<double> kSondeNoise{0.01, 0.5, 0.2, 0.02, 0.01, 0.3, 0.005, 0.02};
  std::vector<double> do_lagged;  // the DO probe's first-order response state
  const double lat0 = deg_to_rad(c.origin_lat_deg), lon0 = deg_to_rad(c.origin_lon_deg);
  double hdop = 0.9;
  const TimingErrorConfig& timing = c.timing;
  if (timing.gps_velocity_lag_s < 0 || timing.gps_velocity_lag_s > 2 || timing.compass_lag_s < 0 ||
      timing.compass_lag_s > 2)
    throw std::invalid_argument("the simulated GPS velocity and compass lags must be within [0, 2] s");
  LaggedSignals lagged;

  for (long k = 0; k <= ticks; ++k) {
    const double t = k * dt;
    const TrueState& s = motion.advance_to(t);
    sink.truth(s);
    const Eigen::Vector3d mag_true = s.C_nb.transpose() * field_n;
    const Eigen::Vector3d& l = c.gps.lever_arm_b_m;
    const Eigen::Vector3d v_antenna = s.v_ned_mps + s.C_nb * s.omega_nb_b_rps.cross(l);
    lagged.add(t, v_antenna, rad_to_deg(s.rpy_rad.z()));

    ImuReading r;
    r.t_s = t + timing.imu_stamp_offset_s;
    imu_a.measure(s.imu_omega_b_rps, s.imu_f_b_mps2, dt, r.omega_b_rps, r.f_b_mps2);
    r.mag_b_gauss = imu_a.measure_field(mag_true);
    sink.imu(r);
    if (c.second_imu) {
      if (c.faulty_imu_start_s >= 0 && t >= c.faulty_imu_start_s)
        imu_b.add_gyro_bias({0.0, 0.0, deg_to_rad(c.faulty_imu_gyro_ramp_dps_per_s) * dt});
      ImuReading r2;
      r2.imu = 1;
      r2.t_s = t + timing.imu_stamp_offset_s;
      imu_b.measure(s.imu_omega_b_rps, s.imu_f_b_mps2, dt, r2.omega_b_rps, r2.f_b_mps2);
      r2.mag_b_gauss = imu_b.measure_field(mag_true);
      sink.imu(r2);
    }

    if (k % gps_every == 0) {
      GpsReading g;
      g.t_s = t;
      hdop = std::clamp(hdop + 0.01 * gauss(rng), 0.7, 1.4);
      g.hdop = hdop;
      g.satellites = 12 - static_cast<int>(std::lround((hdop - 0.7) * 6));
      const double sh = c.noise_scale * hdop * c.gps.uere_m / std::sqrt(2.0);
      const double sv = c.noise_scale * c.gps.vdop_over_hdop * hdop * c.gps.uere_m;
      g.sigma_ned_m = {sh, sh, sv};
      Eigen::Vector3d offset_ned = s.C_nb * l + Eigen::Vector3d(sh * gauss(rng), sh * gauss(rng), sv * gauss(rng));
      if (c.gps_jump_start_s >= 0 && t >= c.gps_jump_start_s && t < c.gps_jump_start_s + c.gps_jump_s)
        offset_ned.y() += c.gps_jump_east_m;
      const double M = wgs84::meridian_radius_m(s.p_llh.x()) + s.p_llh.z();
      const double N = wgs84::prime_vertical_radius_m(s.p_llh.x()) + s.p_llh.z();
      g.antenna_llh =
          s.p_llh + Eigen::Vector3d(offset_ned.x() / M, offset_ned.y() / (N * std::cos(s.p_llh.x())), -offset_ned.z());
      const double sv_mps = c.noise_scale * c.gps.velocity_sigma_mps;
      g.v_ned_mps = (timing.gps_velocity_lag_s > 0 ? lagged.velocity_at(t - timing.gps_velocity_lag_s) : v_antenna) +
                    sv_mps * Eigen::Vector3d(gauss(rng), gauss(rng), gauss(rng));
      g.valid = !(c.gps_outage_start_s >= 0 && t >= c.gps_outage_start_s && t < c.gps_outage_start_s + c.gps_outage_s);
      sink.gps(g);
    }

    if (c.sonde.enabled && k % sonde_every == 0) {
      SondeReading sr;
      sr.t_s = t;
      const Eigen::Vector3d offset = s.C_nb * c.sonde.lever_arm_b_m;
      const double M = wgs84::meridian_radius_m(s.p_llh.x()) + s.p_llh.z();
      const double N = wgs84::prime_vertical_radius_m(s.p_llh.x()) + s.p_llh.z();
      sr.probe_llh = s.p_llh + Eigen::Vector3d(offset.x() / M, offset.y() / (N * std::cos(s.p_llh.x())), -offset.z());
      const double north = (sr.probe_llh.x() - lat0) * M;
      const double east = (sr.probe_llh.y() - lon0) * N * std::cos(s.p_llh.x());
      sr.truth = water_at(c.sonde, north, east, t, offset.z() + 0.0);
      // The DO probe answers with a first-order lag; everything gets its noise.
      if (do_lagged.empty()) do_lagged = {sr.truth[2], sr.truth[3]};
      const double a = std::min(1.0, (1.0 / c.sonde.rate_hz) / c.sonde.do_response_s);
      do_lagged[0] += a * (sr.truth[2] - do_lagged[0]);
      do_lagged[1] += a * (sr.truth[3] - do_lagged[1]);
      sr.reported = sr.truth;
      sr.reported[2] = do_lagged[0];
      sr.reported[3] = do_lagged[1];
      for (std::size_t i = 0; i < sr.reported.size(); ++i)
        sr.reported[i] += c.noise_scale * kSondeNoise[i] * gauss(rng);
      sink.sonde(sr);
    }

    if (c.sounder.enabled && k % sounder_every == 0) {
      const double M = wgs84::meridian_radius_m(s.p_llh.x()) + s.p_llh.z();
      const double N = wgs84::prime_vertical_radius_m(s.p_llh.x()) + s.p_llh.z();
      // The transducer in the plane of the origin and the mean surface (down +).
      const Eigen::Vector3d ref((s.p_llh.x() - lat0) * M, (s.p_llh.y() - lon0) * N * std::cos(s.p_llh.x()),
                                h - s.p_llh.z());
      const Eigen::Vector3d transducer = ref + s.C_nb * c.sounder.lever_arm_b_m;
      const Eigen::Vector3d beam = s.C_nb.col(2);  // the body's down axis
      SounderReading sr;
      sr.t_s = t;
      sr.true_range_m = beam_range_m(transducer, beam);
      const double sigma = std::hypot(c.sounder.sigma_m, c.sounder.sigma_fraction * sr.true_range_m);
      sr.range_m = sr.true_range_m + c.noise_scale * sigma * gauss(sounder_rng);
      const Eigen::Vector3d bottom = transducer + sr.true_range_m * beam;
      sr.bottom_depth_m = bottom.z();
      // Back to WGS-84 as an offset from the reference point (tens of metres: the
      // radii at the bottom's own height leave µm).
      const Eigen::Vector3d offset = bottom - ref;
      const double h_bottom = s.p_llh.z() - offset.z();
      const double Mb = wgs84::meridian_radius_m(s.p_llh.x()) + h_bottom;
      const double Nb = wgs84::prime_vertical_radius_m(s.p_llh.x()) + h_bottom;
      sr.bottom_llh =
          s.p_llh + Eigen::Vector3d(offset.x() / Mb, offset.y() / (Nb * std::cos(s.p_llh.x())), -offset.z());
      sr.water_temperature_c = water_at(c.sonde, transducer.x(), transducer.y(), t, transducer.z())[0];
      sink.sounder(sr);
    }

    if (c.speed_log.enabled && k % speed_log_every == 0) {
      SpeedLogReading lr;
      lr.t_s = t;
      const Eigen::Vector3d water_b = s.C_nb.transpose() * (s.v_ned_mps - c.water_current_ned_mps);
      const Eigen::Vector3d ground_b = s.C_nb.transpose() * s.v_ned_mps;
      const double sigma = c.noise_scale * c.speed_log.sigma_mps;
      const Eigen::Vector2d noise(gauss(speed_log_rng), gauss(speed_log_rng));
      lr.water_b_mps = (1.0 + c.speed_log.scale_error) * water_b.head<2>() + sigma * noise;
      lr.ground_b_mps = ground_b.head<2>() + sigma * noise;
      lr.heading_true_deg = std::fmod(rad_to_deg(s.rpy_rad.z()) + 360.0, 360.0);
      sink.speed_log(lr);
    }

    if (k % compass_every == 0) {
      CompassReading cr;
      cr.t_s = t;
      const double true_heading =
          timing.compass_lag_s > 0 ? lagged.heading_deg_at(t - timing.compass_lag_s) : rad_to_deg(s.rpy_rad.z());
      const double magnetic = true_heading - c.compass.declination_deg;
      const double sensor =
          magnetic - compass_deviation_deg(c.compass, magnetic) + c.noise_scale * c.compass.sigma_deg * gauss(rng);
      cr.sensor_heading_deg = std::fmod(std::fmod(sensor, 360.0) + 360.0, 360.0);
      sink.compass(cr);
    }
  }
}

}  // namespace sf::sim
