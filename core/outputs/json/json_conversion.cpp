#include "json/json_conversion.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace sf {

namespace {

using nlohmann::json;

json vec(const Eigen::Vector3d& v) { return json::array({v.x(), v.y(), v.z()}); }

template <int N>
json matrix_rows(const Eigen::Matrix<double, N, N>& m) {
  json rows = json::array();
  for (int i = 0; i < N; ++i) {
    json row = json::array();
    for (int j = 0; j < N; ++j) row.push_back(m(i, j));
    rows.push_back(row);
  }
  return rows;
}

json payload(const GnssFix& f) {
  return {{"lat_deg", f.lat_deg},
          {"lon_deg", f.lon_deg},
          {"height_m", f.height_m},
          {"height_msl_m", f.height_msl_m},
          {"fix", to_string(f.fix)},
          {"satellites", f.satellites},
          {"hdop", f.hdop},
          {"cov_ned_m2", matrix_rows<3>(f.cov_ned_m2)},
          {"cov_from_receiver", f.cov_from_receiver},
          {"has_height", f.has_height},
          {"geoid", to_string(f.geoid)},
          {"sources", f.sources}};
}

json payload(const GnssVelocity& v) {
  return {{"v_ned_mps", vec(v.v_ned_mps)},
          {"has_vertical", v.has_vertical},
          {"speed_mps", v.speed_mps},
          {"course_deg", v.course_deg},
          {"cov_ned_m2ps2", matrix_rows<3>(v.cov_ned_m2ps2)}};
}

json payload(const ImuSample& s) {
  json j = {{"f_b_mps2", vec(s.f_b_mps2)}, {"omega_b_rps", vec(s.omega_b_rps)}};
  if (s.mag_b_gauss) j["mag_b_gauss"] = vec(*s.mag_b_gauss);
  if (s.q_nb) j["q_nb_wxyz"] = json::array({s.q_nb->w(), s.q_nb->x(), s.q_nb->y(), s.q_nb->z()});
  return j;
}

json payload(const Attitude& a) {
  json j = {{"heading_true_deg", a.heading_true_deg}, {"sigma_heading_deg", a.sigma_heading_deg}};
  if (a.roll_deg) j["roll_deg"] = *a.roll_deg;
  if (a.pitch_deg) j["pitch_deg"] = *a.pitch_deg;
  if (a.roll_deg || a.pitch_deg) j["sigma_roll_pitch_deg"] = a.sigma_roll_pitch_deg;
  return j;
}

json payload(const WaterQualitySample& w) {
  json params = json::array();
  for (const auto& p : w.parameters) params.push_back({{"name", p.name}, {"unit", p.unit}, {"value", p.value}});
  return {{"parameters", params}};
}

json payload(const DepthSounding& d) {
  json j = {{"depth_m", d.depth_m}, {"sigma_m", d.sigma_m}};
  if (d.draft_m) j["draft_m"] = *d.draft_m;
  return j;
}

json payload(const WaterSpeed& w) {
  json j = {{"forward_mps", w.forward_mps}, {"sigma_mps", w.sigma_mps}};
  if (w.starboard_mps) j["starboard_mps"] = *w.starboard_mps;
  if (w.heading_true_deg) j["heading_true_deg"] = *w.heading_true_deg;
  return j;
}

json payload(const WaterCurrent& c) {
  json j = {{"v_ned_mps", vec(c.v_ned_mps)}, {"cov_ned_m2ps2", matrix_rows<3>(c.cov_ned_m2ps2)}};
  if (c.depth_m) j["depth_m"] = *c.depth_m;
  return j;
}

json payload(const Quantity& q) {
  json j = {{"name", q.name}, {"unit", q.unit}, {"values", q.values}};
  if (!q.sigmas.empty()) j["sigmas"] = q.sigmas;
  return j;
}

}  // namespace

json to_json(const Measurement& m) {
  json j = {{"kind", to_string(m.kind())},
            {"sensor", m.header.sensor},
            {"seq", m.header.seq},
            {"t_valid", format_iso8601(m.header.t_valid_ns)},
            {"t_valid_ns", m.header.t_valid_ns},
            {"t_receive_ns", m.header.t_receive_ns}};
  j.update(std::visit([](const auto& p) { return payload(p); }, m.data));
  return j;
}

// The status bits by their JSON names (both directions use this one table).
constexpr std::pair<StatusFlag, const char*> kStatusNames[] = {{kPositionValid, "position_valid"},
                                                               {kVelocityValid, "velocity_valid"},
                                                               {kAttitudeValid, "attitude_valid"},
                                                               {kHeadingValid, "heading_valid"},
                                                               {kDeadReckoning, "dead_reckoning"},
                                                               {kAligning, "aligning"},
                                                               {kInitialising, "initialising"},
                                                               {kSensorFault, "sensor_fault"},
                                                               {kCovarianceRepaired, "covariance_repaired"},
                                                               {kSmoothed, "smoothed"},
                                                               {kSmootherDisagrees, "smoother_disagrees"}};

json to_json(const FusedState& s) {
  json status = json::array();
  for (const auto& [flag, name] : kStatusNames)
    if (s.has(flag)) status.push_back(name);
  const Eigen::Matrix2d cov_ne = s.cov.topLeftCorner<2, 2>();
  return {{"filter", s.filter},
          {"t", format_iso8601(s.t_ns)},
          {"t_ns", s.t_ns},
          {"lat_deg", s.lat_deg},
          {"lon_deg", s.lon_deg},
          {"height_m", s.height_m},
          {"v_ned_mps", vec(s.v_ned_mps)},
          {"q_nb_wxyz", json::array({s.q_nb.w(), s.q_nb.x(), s.q_nb.y(), s.q_nb.z()})},
          {"rpy_deg", vec(s.rpy_deg)},
          {"sigma_ned_m", vec(s.cov.diagonal().head<3>().cwiseSqrt())},
          {"h95_m", horizontal_95_m(cov_ne)},
          {"v95_m", vertical_95_m(s.cov(2, 2))},
          {"status", status},
          {"faulty_inputs", s.faulty_inputs},
          {"cov", matrix_rows<9>(s.cov)}};
}

FusedState fused_state_from_json(const json& j) {
  FusedState s;
  s.t_ns = j.at("t_ns").get<TimeNs>();
  s.lat_deg = j.at("lat_deg").get<double>();
  s.lon_deg = j.at("lon_deg").get<double>();
  s.height_m = j.at("height_m").get<double>();
  const auto& v = j.at("v_ned_mps");
  s.v_ned_mps = {v.at(0).get<double>(), v.at(1).get<double>(), v.at(2).get<double>()};
  const auto& q = j.at("q_nb_wxyz");
  s.q_nb =
      Eigen::Quaterniond(q.at(0).get<double>(), q.at(1).get<double>(), q.at(2).get<double>(), q.at(3).get<double>());
  const auto& rpy = j.at("rpy_deg");
  s.rpy_deg = {rpy.at(0).get<double>(), rpy.at(1).get<double>(), rpy.at(2).get<double>()};
  for (const auto& name : j.at("status")) {
    bool known = false;
    for (const auto& [flag, text] : kStatusNames) {
      if (name.get<std::string>() == text) {
        s.status |= flag;
        known = true;
      }
    }
    if (!known) throw std::invalid_argument("unknown status '" + name.get<std::string>() + "'");
  }
  s.faulty_inputs = j.at("faulty_inputs").get<std::uint32_t>();
  const auto& cov = j.at("cov");
  if (cov.size() != 9) throw std::invalid_argument("'cov' must have 9 rows");
  for (int r = 0; r < 9; ++r) {
    if (cov.at(r).size() != 9) throw std::invalid_argument("'cov' rows must have 9 values");
    for (int c = 0; c < 9; ++c) s.cov(r, c) = cov.at(r).at(c).get<double>();
  }
  return s;
}

}  // namespace sf
