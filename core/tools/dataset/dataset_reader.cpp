#include "dataset/dataset_reader.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "evaluation/csv_table.hpp"
#include "sf/geodesy.hpp"
#include "sf/validate.hpp"

namespace sf {

namespace {

// A row's measurement, kept only if it keeps the SDK's contract (sf/validate.hpp)
// as a plugin's must: a latitude of 95° stops evaluate at its file and line.
void add_checked(const CsvTable& t, std::size_t row, Measurement m, Dataset& d) {
  if (const auto why = contract_violation(m)) throw std::runtime_error(t.where(row, -1) + ": " + *why);
  d.measurements.push_back(std::move(m));
}

Measurement stamped(double t_s, const std::string& sensor) {
  Measurement m;
  m.header.t_valid_ns = seconds_to_ns(t_s);
  m.header.t_receive_ns = m.header.t_valid_ns;
  m.header.sensor = sensor;  // the caller's mapping strings outlive the measurements
  return m;
}

std::vector<int> columns(const CsvTable& t, const std::vector<std::string>& names) {
  std::vector<int> c;
  for (const auto& n : names) c.push_back(t.column(n));
  return c;
}

Eigen::Matrix3d C_bs_of(const DatasetOptions& options, const std::string& sensor) {
  const auto it = options.mountings.find(sensor);
  return it == options.mountings.end() ? Eigen::Matrix3d::Identity() : it->second.C_bs();
}

void read_imu(const std::filesystem::path& folder, const std::string& sensor, const Eigen::Matrix3d& C_bs,
              DatasetOptions::ImuStamp stamp, Dataset& d) {
  const CsvTable t = CsvTable::load(folder / "imu.csv", {"t_s", "ax", "ay", "az", "gx", "gy", "gz"});
  const auto c = columns(t, {"t_s", "ax", "ay", "az", "gx", "gy", "gz"});
  for (std::size_t r = 0; r < t.rows(); ++r) {
    t.require(r, c, "an IMU row needs its time, specific force and angular rate");
    double t_s = t.at(r, c[0]);
    if (stamp == DatasetOptions::ImuStamp::start) {
      // The interval ends where the next row starts; the last one lasts as long as the one before.
      if (r + 1 < t.rows())
        t_s = t.at(r + 1, c[0]);
      else if (r > 0)
        t_s += t_s - t.at(r - 1, c[0]);
      if (std::isnan(t_s)) throw std::runtime_error(t.where(r + 1, c[0]) + " is empty: an IMU row needs its time");
    }
    Measurement m = stamped(t_s, sensor);
    ImuSample s;
    s.f_b_mps2 = {t.at(r, c[1]), t.at(r, c[2]), t.at(r, c[3])};
    s.omega_b_rps = {t.at(r, c[4]), t.at(r, c[5]), t.at(r, c[6])};
    rotate_into_body(s, C_bs);
    m.data = s;
    add_checked(t, r, std::move(m), d);
  }
  d.imu_rows = t.rows();
}

void read_gps(const std::filesystem::path& folder, const std::string& sensor, double default_sigma_v, Dataset& d) {
  const CsvTable t = CsvTable::load(folder / "gps.csv",
                                    {"t_s", "lat_deg", "lon_deg", "h_m", "vn", "ve", "vd", "sigma_h_m", "sigma_v_m"});
  const auto c =
      columns(t, {"t_s", "lat_deg", "lon_deg", "h_m", "vn", "ve", "vd", "sigma_h_m", "sigma_v_m", "sigma_vel_mps"});
  for (std::size_t r = 0; r < t.rows(); ++r) {
    t.require(r, {c[0], c[1], c[2], c[3], c[7], c[8]}, "a GPS row needs its time, position and σ");
    const double sh = t.at(r, c[7]), sv = t.at(r, c[8]);
    if (!(sh > 0)) throw std::runtime_error(t.where(r, c[7]) + ": σ must be greater than 0");
    if (!(sv > 0)) throw std::runtime_error(t.where(r, c[8]) + ": σ must be greater than 0");
    Measurement fix = stamped(t.at(r, c[0]), sensor);
    GnssFix f;
    f.lat_deg = t.at(r, c[1]);
    f.lon_deg = t.at(r, c[2]);
    f.height_m = f.height_msl_m = t.at(r, c[3]);
    f.fix = FixType::gps;
    f.cov_ned_m2 = Eigen::Vector3d(sh * sh, sh * sh, sv * sv).asDiagonal();
    f.cov_from_receiver = true;
    fix.data = f;
    add_checked(t, r, std::move(fix), d);
    if (CsvTable::empty(t.at(r, c[4])) || CsvTable::empty(t.at(r, c[5]))) continue;
    const double sigma = CsvTable::empty(t.at(r, c[9])) ? default_sigma_v : t.at(r, c[9]);
    if (!(sigma > 0)) throw std::runtime_error(t.where(r, c[9]) + ": σ must be greater than 0");
    Measurement vel = stamped(t.at(r, c[0]), sensor);
    GnssVelocity v;
    v.has_vertical = !CsvTable::empty(t.at(r, c[6]));
    v.v_ned_mps = {t.at(r, c[4]), t.at(r, c[5]), v.has_vertical ? t.at(r, c[6]) : 0.0};
    v.speed_mps = v.v_ned_mps.head<2>().norm();
    v.course_deg = std::fmod(rad_to_deg(std::atan2(v.v_ned_mps.y(), v.v_ned_mps.x())) + 360.0, 360.0);
    const double var = sigma * sigma;
    v.cov_ned_m2ps2 = Eigen::Vector3d(var, var, v.has_vertical ? var : 0.0).asDiagonal();
    vel.data = v;
    add_checked(t, r, std::move(vel), d);
  }
  d.gps_rows = t.rows();
}

void read_magnetometer(const std::filesystem::path& file, const std::string& sensor, const Eigen::Matrix3d& C_bs,
                       Dataset& d) {
  const CsvTable t = CsvTable::load(file, {"t_s", "mx", "my", "mz"});
  const auto c = columns(t, {"t_s", "mx", "my", "mz"});
  for (std::size_t r = 0; r < t.rows(); ++r) {
    t.require(r, c, "a magnetometer row needs its time and three components");
    Measurement m = stamped(t.at(r, c[0]), sensor);
    ImuSample s;
    s.has_specific_force = s.has_angular_rate = false;
    // The layout gives µT; the SDK carries Gauss (1 G = 100 µT).
    s.mag_b_gauss = Eigen::Vector3d(t.at(r, c[1]), t.at(r, c[2]), t.at(r, c[3])) / 100.0;
    rotate_into_body(s, C_bs);
    m.data = s;
    add_checked(t, r, std::move(m), d);
  }
  d.mag_rows = t.rows();
}

void read_heading(const std::filesystem::path& file, const std::string& sensor, Dataset& d) {
  const CsvTable t = CsvTable::load(file, {"t_s", "heading_deg", "sigma_deg"});
  const auto c = columns(t, {"t_s", "heading_deg", "sigma_deg"});
  for (std::size_t r = 0; r < t.rows(); ++r) {
    t.require(r, c, "a heading row needs its time, heading and σ");
    if (!(t.at(r, c[2]) > 0)) throw std::runtime_error(t.where(r, c[2]) + ": σ must be greater than 0");
    Measurement m = stamped(t.at(r, c[0]), sensor);
    Attitude a;
    a.heading_true_deg = t.at(r, c[1]);
    a.sigma_heading_deg = t.at(r, c[2]);
    m.data = a;
    add_checked(t, r, std::move(m), d);
  }
  d.heading_rows = t.rows();
}

}  // namespace

Dataset load_dataset(const std::filesystem::path& folder, const DatasetMapping& map, const DatasetOptions& options) {
  Dataset d;
  if (!map.imu.empty()) read_imu(folder, map.imu, C_bs_of(options, map.imu), options.imu_stamp, d);
  if (!map.gps.empty()) read_gps(folder, map.gps, options.gps_velocity_sigma_mps, d);
  if (!map.mag.empty() && std::filesystem::exists(folder / "mag.csv"))
    read_magnetometer(folder / "mag.csv", map.mag, C_bs_of(options, map.mag), d);
  if (!map.heading.empty() && std::filesystem::exists(folder / "heading.csv"))
    read_heading(folder / "heading.csv", map.heading, d);
  if (std::filesystem::exists(folder / "truth.csv")) d.truth = folder / "truth.csv";
  std::stable_sort(d.measurements.begin(), d.measurements.end(), [](const Measurement& a, const Measurement& b) {
    return a.header.t_valid_ns < b.header.t_valid_ns;
  });
  return d;
}

}  // namespace sf
