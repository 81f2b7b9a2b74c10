#include "dataset/dataset_reader.hpp"

#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <fmt/format.h>

#include "evaluation/csv_reader.hpp"
#include "sf/geodesy.hpp"
#include "sf/validate.hpp"

namespace sf {

// One file of a dataset: its rows turned into measurements as they are taken.
class DatasetStream {
 public:
  DatasetStream(const std::filesystem::path& file, const std::vector<std::string>& required) : csv_(file, required) {}
  virtual ~DatasetStream() = default;

  /// The earliest measurement not yet taken; null at the end of the file.
  const Measurement* peek() {
    while (head_ == pending_.size()) {
      if (ended_) return nullptr;
      pending_.clear();  // keeps its capacity: no allocation per row
      head_ = 0;
      if (!read_row()) {
        ended_ = true;
        at_end();
      }
    }
    return &pending_[head_];
  }
  Measurement take() { return std::move(pending_[head_++]); }
  std::size_t rows() const { return rows_; }

 protected:
  /// Reads one row and emits its measurements; false at the end of the file.
  virtual bool read_row() = 0;
  /// Called once at the end of the file, for a row held back.
  virtual void at_end() {}

  template <std::size_t N>
  std::array<int, N> columns(const std::array<const char*, N>& names) const {
    std::array<int, N> c{};
    for (std::size_t i = 0; i < N; ++i) c[i] = csv_.column(names[i]);
    return c;
  }

  /// The current row's t_s, which may not go back from the row above's.
  double row_time(int column) {
    const double t_s = csv_.time_s(column);
    if (t_s < last_row_t_s_)
      throw std::runtime_error(
          fmt::format("{}: {} s is before the row above ({} s): the rows of a dataset "
                      "file go forward in time",
                      csv_.where(column), t_s, last_row_t_s_));
    last_row_t_s_ = t_s;
    return t_s;
  }

  /// A measurement of a row at `line`, kept only if it keeps the SDK's contract
  /// (sf/validate.hpp) as a plugin's must: a latitude of 95° stops evaluate at
  /// its file and line.
  void emit(double t_s, std::string_view sensor, decltype(Measurement::data) data, int line) {
    Measurement& m = pending_.emplace_back();
    m.header.t_valid_ns = seconds_to_ns(t_s);
    m.header.t_receive_ns = m.header.t_valid_ns;
    m.header.sensor = sensor;
    m.data = std::move(data);
    if (const auto why = contract_violation(m)) throw std::runtime_error(csv_.where(line, -1) + ": " + *why);
  }

  CsvReader csv_;
  std::size_t rows_ = 0;

 private:
  std::vector<Measurement> pending_;
  std::size_t head_ = 0;
  bool ended_ = false;
  double last_row_t_s_ = -std::numeric_limits<double>::infinity();
};

namespace {

Eigen::Matrix3d C_bs_of(const DatasetOptions& options, const std::string& sensor) {
  const auto it = options.mountings.find(sensor);
  return it == options.mountings.end() ? Eigen::Matrix3d::Identity() : it->second.C_bs();
}

class ImuStream : public DatasetStream {
 public:
  ImuStream(const std::filesystem::path& folder, std::string_view sensor, const Eigen::Matrix3d& C_bs,
            DatasetOptions::ImuStamp stamp)
      : DatasetStream(folder / "imu.csv", {"t_s", "ax", "ay", "az", "gx", "gy", "gz"}),
        c_(columns<7>({"t_s", "ax", "ay", "az", "gx", "gy", "gz"})),
        sensor_(sensor),
        C_bs_(C_bs),
        stamp_(stamp) {}

 private:
  bool read_row() override {
    if (!csv_.next()) return false;
    ++rows_;
    csv_.require(c_, "an IMU row needs its time, specific force and angular rate");
    const double t_s = row_time(c_[0]);
    ImuSample s;
    s.f_b_mps2 = {csv_.at(c_[1]), csv_.at(c_[2]), csv_.at(c_[3])};
    s.omega_b_rps = {csv_.at(c_[4]), csv_.at(c_[5]), csv_.at(c_[6])};
    rotate_into_body(s, C_bs_);
    if (stamp_ == DatasetOptions::ImuStamp::end) {
      emit(t_s, sensor_, s, csv_.line());
      return true;
    }
    // Stamped at its start: the row above's interval ends where this one starts.
    if (held_) {
      interval_s_ = t_s - held_->t_s;
      emit(t_s, sensor_, held_->sample, held_->line);
    }
    held_ = Held{s, t_s, csv_.line()};
    return true;
  }
  void at_end() override {
    // The last row lasts as long as the one before it.
    if (held_) emit(held_->t_s + interval_s_, sensor_, held_->sample, held_->line);
  }

  struct Held {
    ImuSample sample;
    double t_s;
    int line;
  };
  std::array<int, 7> c_;
  std::string_view sensor_;
  Eigen::Matrix3d C_bs_;
  DatasetOptions::ImuStamp stamp_;
  std::optional<Held> held_;
  double interval_s_ = 0;
};

class GpsStream : public DatasetStream {
 public:
  GpsStream(const std::filesystem::path& folder, std::string_view sensor, double default_sigma_v)
      : DatasetStream(folder / "gps.csv",
                      {"t_s", "lat_deg", "lon_deg", "h_m", "vn", "ve", "vd", "sigma_h_m", "sigma_v_m"}),
        c_(columns<10>(
            {"t_s", "lat_deg", "lon_deg", "h_m", "vn", "ve", "vd", "sigma_h_m", "sigma_v_m", "sigma_vel_mps"})),
        sensor_(sensor),
        default_sigma_v_(default_sigma_v) {}

 private:
  bool read_row() override {
    if (!csv_.next()) return false;
    ++rows_;
    csv_.require({c_[0], c_[1], c_[2], c_[3], c_[7], c_[8]}, "a GPS row needs its time, position and σ");
    const double t_s = row_time(c_[0]);
    const double sh = positive_sigma(c_[7]), sv = positive_sigma(c_[8]);
    GnssFix f;
    f.lat_deg = csv_.at(c_[1]);
    f.lon_deg = csv_.at(c_[2]);
    f.height_m = f.height_msl_m = csv_.at(c_[3]);
    f.fix = FixType::gps;
    f.cov_ned_m2 = Eigen::Vector3d(sh * sh, sh * sh, sv * sv).asDiagonal();
    f.cov_from_receiver = true;
    emit(t_s, sensor_, f, csv_.line());
    if (CsvReader::empty(csv_.at(c_[4])) || CsvReader::empty(csv_.at(c_[5]))) return true;
    const double sigma = CsvReader::empty(csv_.at(c_[9])) ? default_sigma_v_ : positive_sigma(c_[9]);
    GnssVelocity v;
    v.has_vertical = !CsvReader::empty(csv_.at(c_[6]));
    v.v_ned_mps = {csv_.at(c_[4]), csv_.at(c_[5]), v.has_vertical ? csv_.at(c_[6]) : 0.0};
    v.speed_mps = v.v_ned_mps.head<2>().norm();
    v.course_deg = std::fmod(rad_to_deg(std::atan2(v.v_ned_mps.y(), v.v_ned_mps.x())) + 360.0, 360.0);
    const double var = sigma * sigma;
    v.cov_ned_m2ps2 = Eigen::Vector3d(var, var, v.has_vertical ? var : 0.0).asDiagonal();
    emit(t_s, sensor_, v, csv_.line());
    return true;
  }
  double positive_sigma(int column) const {
    const double sigma = csv_.at(column);
    if (!(sigma > 0)) throw std::runtime_error(csv_.where(column) + ": σ must be greater than 0");
    return sigma;
  }

  std::array<int, 10> c_;
  std::string_view sensor_;
  double default_sigma_v_;
};

class MagnetometerStream : public DatasetStream {
 public:
  MagnetometerStream(const std::filesystem::path& file, std::string_view sensor, const Eigen::Matrix3d& C_bs)
      : DatasetStream(file, {"t_s", "mx", "my", "mz"}),
        c_(columns<4>({"t_s", "mx", "my", "mz"})),
        sensor_(sensor),
        C_bs_(C_bs) {}

 private:
  bool read_row() override {
    if (!csv_.next()) return false;
    ++rows_;
    csv_.require(c_, "a magnetometer row needs its time and three components");
    const double t_s = row_time(c_[0]);
    ImuSample s;
    s.has_specific_force = s.has_angular_rate = false;
    // The layout gives µT; the SDK carries Gauss (1 G = 100 µT).
    s.mag_b_gauss = Eigen::Vector3d(csv_.at(c_[1]), csv_.at(c_[2]), csv_.at(c_[3])) / 100.0;
    rotate_into_body(s, C_bs_);
    emit(t_s, sensor_, s, csv_.line());
    return true;
  }

  std::array<int, 4> c_;
  std::string_view sensor_;
  Eigen::Matrix3d C_bs_;
};

class HeadingStream : public DatasetStream {
 public:
  HeadingStream(const std::filesystem::path& file, std::string_view sensor)
      : DatasetStream(file, {"t_s", "heading_deg", "sigma_deg"}),
        c_(columns<3>({"t_s", "heading_deg", "sigma_deg"})),
        sensor_(sensor) {}

 private:
  bool read_row() override {
    if (!csv_.next()) return false;
    ++rows_;
    csv_.require(c_, "a heading row needs its time, heading and σ");
    const double t_s = row_time(c_[0]);
    if (!(csv_.at(c_[2]) > 0)) throw std::runtime_error(csv_.where(c_[2]) + ": σ must be greater than 0");
    Attitude a;
    a.heading_true_deg = csv_.at(c_[1]);
    a.sigma_heading_deg = csv_.at(c_[2]);
    emit(t_s, sensor_, a, csv_.line());
    return true;
  }

  std::array<int, 3> c_;
  std::string_view sensor_;
};

enum Stream : std::size_t { kImu, kGps, kMag, kHeading, kStreams };

}  // namespace

DatasetReader::DatasetReader(const std::filesystem::path& folder, const DatasetMapping& map,
                             const DatasetOptions& options)
    : streams_(kStreams) {
  if (!map.imu.empty())
    streams_[kImu] = std::make_unique<ImuStream>(folder, map.imu, C_bs_of(options, map.imu), options.imu_stamp);
  if (!map.gps.empty()) streams_[kGps] = std::make_unique<GpsStream>(folder, map.gps, options.gps_velocity_sigma_mps);
  if (!map.mag.empty() && std::filesystem::exists(folder / "mag.csv"))
    streams_[kMag] = std::make_unique<MagnetometerStream>(folder / "mag.csv", map.mag, C_bs_of(options, map.mag));
  if (!map.heading.empty() && std::filesystem::exists(folder / "heading.csv"))
    streams_[kHeading] = std::make_unique<HeadingStream>(folder / "heading.csv", map.heading);
  if (std::filesystem::exists(folder / "truth.csv")) truth_ = folder / "truth.csv";
}

DatasetReader::~DatasetReader() = default;
DatasetReader::DatasetReader(DatasetReader&&) noexcept = default;

std::optional<Measurement> DatasetReader::next() {
  // A merge of the files by time; at equal times the earlier stream first.
  DatasetStream* earliest = nullptr;
  TimeNs earliest_ns = 0;
  for (const auto& s : streams_) {
    if (!s) continue;
    const Measurement* m = s->peek();
    if (m != nullptr && (earliest == nullptr || m->header.t_valid_ns < earliest_ns)) {
      earliest = s.get();
      earliest_ns = m->header.t_valid_ns;
    }
  }
  if (earliest == nullptr) return std::nullopt;
  return earliest->take();
}

std::size_t DatasetReader::rows_of(std::size_t stream) const { return streams_[stream] ? streams_[stream]->rows() : 0; }
std::size_t DatasetReader::imu_rows() const { return rows_of(kImu); }
std::size_t DatasetReader::gps_rows() const { return rows_of(kGps); }
std::size_t DatasetReader::mag_rows() const { return rows_of(kMag); }
std::size_t DatasetReader::heading_rows() const { return rows_of(kHeading); }

}  // namespace sf
