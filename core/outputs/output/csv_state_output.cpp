#include "output/csv_state_output.hpp"

#include <stdexcept>

#include <fmt/format.h>

#include "json/json_conversion.hpp"
#include "sf/geodesy.hpp"

namespace sf {

namespace {

std::ofstream open_for_writing(const std::filesystem::path& path) {
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path());
  std::ofstream out(path, std::ios::trunc);
  if (!out) throw std::runtime_error(path.string() + ": cannot open for writing");
  return out;
}

}  // namespace

CsvStateOutput::CsvStateOutput(std::filesystem::path path) : path_(std::move(path)), out_(open_for_writing(path_)) {
  out_ << header() << '\n';
}

const char* CsvStateOutput::header() {
  return "time_utc,t_ns,filter,lat_deg,lon_deg,height_m,v_north_mps,v_east_mps,v_down_mps,"
         "roll_deg,pitch_deg,yaw_deg,sigma_north_m,sigma_east_m,sigma_down_m,h95_m,v95_m,"
         "status,faulty_inputs,sigma_roll_deg,sigma_pitch_deg,sigma_yaw_deg";
}

namespace {

// Roll, pitch and yaw 1σ from the attitude error covariance (about the NED
// axes): tilt about the axes of the heading frame, then yaw about down.
Eigen::Vector3d attitude_sigma_deg(const FusedState& s) {
  const double yaw = deg_to_rad(s.rpy_deg.z());
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();  // NED → heading frame
  R.topLeftCorner<2, 2>() << std::cos(yaw), std::sin(yaw), -std::sin(yaw), std::cos(yaw);
  const Eigen::Matrix3d cov = R * s.cov.block<3, 3>(6, 6) * R.transpose();
  return cov.diagonal().cwiseMax(0.0).cwiseSqrt() * (180.0 / kPi);
}

}  // namespace

void CsvStateOutput::on_state(const FusedState& s) {
  const Eigen::Vector3d sigma = s.cov.diagonal().head<3>().cwiseSqrt();
  // Empty where the filter does not estimate it (the linear KF has no tilt).
  const Eigen::Vector3d att_sigma = attitude_sigma_deg(s);
  const auto tilt = [&](double v) { return s.has(kAttitudeValid) ? fmt::format("{:.4f}", v) : std::string(); };
  out_ << fmt::format(
      "{},{},{},{:.9f},{:.9f},{:.3f},{:.3f},{:.3f},{:.3f},{:.3f},{:.3f},{:.3f},"
      "{:.3f},{:.3f},{:.3f},{:.3f},{:.3f},{:#x},{:#x},{},{},{}\n",
      format_iso8601(s.t_ns), s.t_ns, s.filter, s.lat_deg, s.lon_deg, s.height_m, s.v_ned_mps.x(), s.v_ned_mps.y(),
      s.v_ned_mps.z(), s.rpy_deg.x(), s.rpy_deg.y(), s.rpy_deg.z(), sigma.x(), sigma.y(), sigma.z(),
      horizontal_95_m(s.cov.topLeftCorner<2, 2>()), vertical_95_m(s.cov(2, 2)), s.status, s.faulty_inputs,
      tilt(att_sigma.x()), tilt(att_sigma.y()),
      s.has(kHeadingValid) ? fmt::format("{:.4f}", att_sigma.z()) : std::string());
}

JsonLinesOutput::JsonLinesOutput(std::filesystem::path path, bool measurements)
    : path_(std::move(path)), measurements_(measurements), out_(open_for_writing(path_)) {}

void JsonLinesOutput::on_state(const FusedState& state) {
  if (!measurements_) out_ << to_json(state).dump() << '\n';
}

void JsonLinesOutput::on_measurement(const Measurement& measurement) { out_ << to_json(measurement).dump() << '\n'; }

}  // namespace sf
