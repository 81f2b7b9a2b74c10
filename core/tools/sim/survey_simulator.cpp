#include "sim/survey_simulator.hpp"

#include <cmath>
#include <fstream>
#include <memory>
#include <optional>
#include <random>
#include <stdexcept>

#include <fmt/format.h>

#include "sf/geodesy.hpp"
#include "sf/nmea.hpp"
#include "sim/compass_writer.hpp"
#include "sim/gx2_writer.hpp"
#include "sim/nmea_writer.hpp"
#include "sim/ysi_writer.hpp"
#include "transport/capture_file.hpp"

namespace sf::sim {

namespace {

constexpr double kGx2TicksPerSecond = 19'660'800.0;
constexpr double kStandardGravity = 9.80665;

std::ofstream create(const std::filesystem::path& path) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw std::runtime_error(path.string() + ": cannot create");
  return out;
}

std::span<const std::uint8_t> bytes_of(const std::string& s) {
  return {reinterpret_cast<const std::uint8_t*>(s.data()), s.size()};
}

class FileSink : public ScenarioSink {
 public:
  FileSink(const SurveyConfig& config, const std::filesystem::path& dir, SurveyFiles& files)
      : config_(config), c_(config.scenario), files_(files), rng_(c_.seed ^ 0x5eaf05e), uniform_(0.0, 1.0) {
    files_.gps = dir / "gps_main.nmea";
    files_.imu = dir / "imu.sfcap";
    files_.compass = dir / "compass.sfcap";
    files_.truth = dir / "truth.csv";
    gps_ = create(files_.gps);
    imu_.emplace(files_.imu);
    compass_.emplace(files_.compass);
    truth_ = create(files_.truth);
    truth_ << kTruthHeader;
    if (c_.sonde.enabled) {
      files_.sonde = dir / "sonde.sfcap";
      files_.sonde_truth = dir / "sonde_truth.csv";
      sonde_.emplace(files_.sonde);
      sonde_truth_ = create(files_.sonde_truth);
      sonde_truth_ << "t_s,probe_lat_deg,probe_lon_deg,probe_h_m";
      for (const auto& [name, unit] : sonde_columns()) sonde_truth_ << "," << name;
      sonde_truth_ << "\n";
    }
    if (c_.sounder.enabled) {
      files_.sounder = dir / "sounder.sfcap";
      files_.sounder_truth = dir / "sounder_truth.csv";
      sounder_.emplace(files_.sounder);
      sounder_truth_ = create(files_.sounder_truth);
      sounder_truth_ << "t_s,bottom_lat_deg,bottom_lon_deg,bottom_h_m,bottom_depth_m,range_m\n";
    }
    if (c_.speed_log.enabled) {
      files_.speed_log = dir / "speed_log.sfcap";
      speed_log_.emplace(files_.speed_log);
    }
    if (c_.second_imu) {
      files_.imu_b = dir / "imu_b.sfcap";
      imu_b_.emplace(files_.imu_b);
    }
    if (config.write_dataset) {
      files_.dataset = dir / "dataset";
      std::filesystem::create_directories(files_.dataset);
      ds_imu_ = create(files_.dataset / "imu.csv");
      ds_imu_ << "t_s,ax,ay,az,gx,gy,gz\n";
      ds_gps_ = create(files_.dataset / "gps.csv");
      ds_gps_ << "t_s,lat_deg,lon_deg,h_m,vn,ve,vd,sigma_h_m,sigma_v_m\n";
      ds_mag_ = create(files_.dataset / "mag.csv");
      ds_mag_ << "t_s,mx,my,mz\n";
      ds_heading_ = create(files_.dataset / "heading.csv");
      ds_heading_ << "t_s,heading_deg,sigma_deg\n";
      ds_truth_ = create(files_.dataset / "truth.csv");
      ds_truth_ << kTruthHeader;
    }
  }

  void truth(const TrueState& s) override {
    // Truth rows at truth_rate_hz (both files share the layout).
    const long every = std::max(1L, std::lround(c_.imu_rate_hz / config_.truth_rate_hz));
    if (truth_tick_++ % every != 0) return;
    const std::string row =
        fmt::format("{:.6f},{:.10f},{:.10f},{:.4f},{:.5f},{:.5f},{:.5f},{:.5f},{:.5f},{:.5f}\n", utc_s(s.t_s),
                    rad_to_deg(s.p_llh.x()), rad_to_deg(s.p_llh.y()), s.p_llh.z(), s.v_ned_mps.x(), s.v_ned_mps.y(),
                    s.v_ned_mps.z(), rad_to_deg(s.rpy_rad.x()), rad_to_deg(s.rpy_rad.y()), rad_to_deg(s.rpy_rad.z()));
    truth_ << row;
    if (ds_truth_.is_open()) ds_truth_ << row;
  }

  void imu(const ImuReading& r) override {
    Gx2Values v;
    v.accel_g = r.f_b_mps2 / kStandardGravity;
    v.rate_rps = r.omega_b_rps;
    v.mag_gauss = r.mag_b_gauss;
    // The unit booted 100 s before the survey; its crystal runs 20 ppm fast, and
    // the timer wraps every 2³² ticks (≈ 218 s).
    const double ticks = (r.t_s + 100.0) * kGx2TicksPerSecond * (1.0 + 20e-6);
    v.timer_ticks = static_cast<std::uint32_t>(static_cast<std::uint64_t>(ticks) & 0xffffffffu);
    const auto frame = gx2_reply(config_.gx2_command, v);
    // Received after its transmission time at 115200 baud plus USB jitter up to 1 ms.
    const double latency = frame.size() * 10.0 / 115200.0 + 1e-3 * uniform_(rng_);
    (r.imu == 0 ? *imu_ : *imu_b_).write(c_.start_ns + seconds_to_ns(r.t_s + latency), frame);
    if (r.imu != 0) return;
    ++files_.imu_frames;
    if (ds_imu_.is_open()) {
      ds_imu_ << fmt::format("{:.6f},{:.6f},{:.6f},{:.6f},{:.7f},{:.7f},{:.7f}\n", utc_s(r.t_s), r.f_b_mps2.x(),
                             r.f_b_mps2.y(), r.f_b_mps2.z(), r.omega_b_rps.x(), r.omega_b_rps.y(), r.omega_b_rps.z());
      // The dataset layout gives the field in µT (1 Gauss = 100 µT), at 10 Hz.
      if (mag_tick_++ % 10 == 0)
        ds_mag_ << fmt::format("{:.6f},{:.4f},{:.4f},{:.4f}\n", utc_s(r.t_s), 100 * r.mag_b_gauss.x(),
                               100 * r.mag_b_gauss.y(), 100 * r.mag_b_gauss.z());
    }
  }

  void gps(const GpsReading& g) override {
    GpsEpoch e;
    e.t_ns = c_.start_ns + seconds_to_ns(g.t_s);
    std::vector<std::string> sentences;
    if (!g.valid) {
      // An outage: the receiver keeps talking, with fix quality 0 and no position.
      ++files_.gps_no_fix_epochs;
      sentences.push_back(no_fix_gga(e.t_ns));
    } else {
      ++files_.gps_epochs;
      e.lat_deg = rad_to_deg(g.antenna_llh.x());
      e.lon_deg = rad_to_deg(g.antenna_llh.y());
      e.geoid_separation_m = c_.geoid_separation_m;
      e.height_msl_m = g.antenna_llh.z() - c_.geoid_separation_m;
      e.hdop = g.hdop;
      e.satellites = g.satellites;
      const Eigen::Vector2d v = g.v_ned_mps.head<2>();
      e.speed_mps = v.norm();
      e.course_deg = std::fmod(rad_to_deg(std::atan2(v.y(), v.x())) + 360.0, 360.0);
      sentences.push_back(gga_sentence(e));
      sentences.push_back(gst_sentence(e.t_ns, g.sigma_ned_m));
      sentences.push_back(rmc_sentence(e));
      if (ds_gps_.is_open())
        ds_gps_ << fmt::format("{:.6f},{:.10f},{:.10f},{:.4f},{:.4f},{:.4f},,{:.3f},{:.3f}\n", utc_s(g.t_s), e.lat_deg,
                               e.lon_deg, g.antenna_llh.z(), g.v_ned_mps.x(), g.v_ned_mps.y(), g.sigma_ned_m.x(),
                               g.sigma_ned_m.z());
    }
    for (std::string& s : sentences) {
      if (uniform_(rng_) < config_.corrupt_fraction) {
        // Flip one bit of one character between '$' and '*': the checksum catches it.
        const std::size_t star = s.find('*');
        const auto at = 1 + static_cast<std::size_t>(uniform_(rng_) * static_cast<double>(star - 1));
        s[at] = static_cast<char>(s[at] ^ 0x04);
        ++files_.corrupted_sentences;
      }
      gps_ << s;
    }
  }

  void sonde(const SondeReading& r) override {
    const TimeNs received = c_.start_ns + seconds_to_ns(r.t_s + c_.sonde.latency_s + 0.01 * uniform_(rng_));
    // The sonde prints its header when the run starts, and again every ten minutes.
    if (files_.sonde_lines % 600 == 0) sonde_->write(received - 1'000'000, bytes_of(ysi_header_lines(sonde_columns())));
    const TimeNs sonde_clock = c_.start_ns + seconds_to_ns(r.t_s + 3600.0 * c_.sonde.utc_offset_h);
    sonde_->write(received, bytes_of(ysi_data_line(sonde_clock, r.reported, sonde_decimals())));
    ++files_.sonde_lines;
    sonde_truth_ << fmt::format("{:.6f},{:.10f},{:.10f},{:.4f}", utc_s(r.t_s), rad_to_deg(r.probe_llh.x()),
                                rad_to_deg(r.probe_llh.y()), r.probe_llh.z());
    for (double v : r.truth) sonde_truth_ << fmt::format(",{:.4f}", v);
    sonde_truth_ << "\n";
  }

  // DPT (depth below the transducer, the transducer's depth as a positive offset)
  // and DBT each ping, MTW once a second: what a survey sounder sends by default.
  void sounder(const SounderReading& r) override {
    const TimeNs received = c_.start_ns + seconds_to_ns(r.t_s + c_.sounder.latency_s + 2e-3 * uniform_(sounder_rng_));
    const double range = std::round(r.range_m * 100.0) / 100.0;  // the sounder's 1 cm resolution
    std::string lines = nmea::with_checksum(fmt::format("SDDPT,{:.2f},{:.2f}", range, c_.sounder.lever_arm_b_m.z()));
    lines +=
        nmea::with_checksum(fmt::format("SDDBT,{:.1f},f,{:.2f},M,{:.1f},F", range / 0.3048, range, range / 1.8288));
    if (files_.sounder_pings++ % std::max(1L, std::lround(c_.sounder.rate_hz)) == 0)
      lines += nmea::with_checksum(fmt::format("SDMTW,{:.1f},C", r.water_temperature_c));
    sounder_->write(received, bytes_of(lines));
    sounder_truth_ << fmt::format("{:.6f},{:.10f},{:.10f},{:.4f},{:.4f},{:.4f}\n", utc_s(r.t_s),
                                  rad_to_deg(r.bottom_llh.x()), rad_to_deg(r.bottom_llh.y()), r.bottom_llh.z(),
                                  r.bottom_depth_m, r.true_range_m);
  }

  // VBW (water and ground speed, both axes) and VHW (forward water speed with the
  // heading), as a Doppler or electromagnetic log sends them.
  void speed_log(const SpeedLogReading& r) override {
    constexpr double kKnotsPerMps = 3600.0 / 1852.0;
    const TimeNs received = c_.start_ns + seconds_to_ns(r.t_s + c_.speed_log.latency_s);
    const Eigen::Vector2d w = r.water_b_mps * kKnotsPerMps, g = r.ground_b_mps * kKnotsPerMps;
    std::string lines =
        nmea::with_checksum(fmt::format("VWVBW,{:.2f},{:.2f},A,{:.2f},{:.2f},A", w.x(), w.y(), g.x(), g.y()));
    // Headings to 0.1°, kept in [0, 360) after rounding (359.96 would print 360.0).
    const auto tenth = [](double deg) { return std::fmod(std::round(deg * 10.0) / 10.0 + 360.0, 360.0); };
    const double magnetic = tenth(r.heading_true_deg - c_.compass.declination_deg);
    lines += nmea::with_checksum(fmt::format("VWVHW,{:.1f},T,{:.1f},M,{:.2f},N,{:.2f},K", tenth(r.heading_true_deg),
                                             magnetic, w.x(), r.water_b_mps.x() * 3.6));
    speed_log_->write(received, bytes_of(lines));
    ++files_.speed_log_readings;
  }

  void compass(const CompassReading& r) override {
    const std::string line = hdg_sentence(r.sensor_heading_deg);
    const double latency = c_.compass.latency_s + 5e-3 * uniform_(rng_);
    compass_->write(c_.start_ns + seconds_to_ns(r.t_s + latency), bytes_of(line));
    ++files_.compass_lines;
    if (ds_heading_.is_open()) {
      // The dataset layout carries true heading: the sensor's, corrected as the
      // compass plugin would (deviation, declination).
      const double magnetic = r.sensor_heading_deg + compass_deviation_deg(c_.compass, r.sensor_heading_deg);
      const double heading = std::fmod(magnetic + c_.compass.declination_deg + 360.0, 360.0);
      ds_heading_ << fmt::format("{:.6f},{:.2f},{:.2f}\n", utc_s(r.t_s), heading, c_.compass.sigma_deg);
    }
  }

 private:
  static constexpr const char* kTruthHeader = "t_s,lat_deg,lon_deg,h_m,vn,ve,vd,roll_deg,pitch_deg,yaw_deg\n";

  double utc_s(double t_s) const { return ns_to_seconds(c_.start_ns) + t_s; }

  const SurveyConfig& config_;
  const ScenarioConfig& c_;
  SurveyFiles& files_;
  std::mt19937_64 rng_, sounder_rng_{c_.seed ^ 0x50d};  // the sounder's: the others' streams stay as they were
  std::uniform_real_distribution<double> uniform_;
  std::ofstream gps_, truth_, ds_imu_, ds_gps_, ds_mag_, ds_heading_, ds_truth_, sonde_truth_, sounder_truth_;
  std::optional<CaptureWriter> imu_, imu_b_, compass_, sonde_, sounder_, speed_log_;
  long truth_tick_ = 0, mag_tick_ = 0;
};

}  // namespace

std::vector<std::pair<double, double>> compass_swing(const CompassSimConfig& c, double step_deg) {
  std::vector<std::pair<double, double>> table;
  for (double sensor = 0; sensor < 360.0 - 1e-9; sensor += step_deg) {
    // magnetic = sensor + deviation(magnetic): a fixed point, reached in a few steps.
    double magnetic = sensor;
    for (int i = 0; i < 5; ++i) magnetic = sensor + compass_deviation_deg(c, magnetic);
    table.emplace_back(sensor, magnetic - sensor);
  }
  return table;
}

SurveyFiles write_survey(const SurveyConfig& config, const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir);
  SurveyFiles files;
  {
    FileSink sink(config, dir, files);
    run_scenario(config.scenario, sink);
  }
  return files;
}

}  // namespace sf::sim
