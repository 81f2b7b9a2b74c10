#include "dds/measurement_topics.hpp"

#include <cmath>

#include "sf/validate.hpp"

namespace sf {

namespace {

msg::MeasurementHeader header(const Measurement& m, const std::string& vessel) {
  msg::MeasurementHeader h;
  h.vessel(vessel);
  h.sensor(std::string(m.header.sensor));
  h.t_valid_ns(m.header.t_valid_ns);
  h.t_receive_ns(m.header.t_receive_ns);
  h.seq(m.header.seq);
  return h;
}

Measurement measurement(const msg::MeasurementHeader& h) {
  Measurement m;
  m.header.t_valid_ns = h.t_valid_ns();
  m.header.t_receive_ns = h.t_receive_ns();
  return m;
}

template <std::size_t N>
std::array<double, N> flat(const Eigen::Matrix<double, 3, 3>& m) {
  std::array<double, N> out{};
  Eigen::Map<Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(out.data()) = m;
  return out;
}
Eigen::Matrix3d matrix(const std::array<double, 9>& a) {
  return Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(a.data());
}
std::array<double, 3> flat(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }
Eigen::Vector3d vector(const std::array<double, 3>& a) { return {a[0], a[1], a[2]}; }

template <class... T>
bool finite(T... values) {
  return (std::isfinite(values) && ...);
}

}  // namespace

msg::GnssFix to_message(const Measurement& m, const GnssFix& f, const std::string& vessel) {
  msg::GnssFix out;
  out.header(header(m, vessel));
  out.lat_deg(f.lat_deg);
  out.lon_deg(f.lon_deg);
  out.height_m(f.height_m);
  out.height_msl_m(f.height_msl_m);
  out.fix(static_cast<std::uint8_t>(f.fix));
  out.satellites(f.satellites);
  out.hdop(f.hdop);
  out.cov_ned_m2(flat<9>(f.cov_ned_m2));
  out.cov_from_receiver(f.cov_from_receiver);
  out.has_height(f.has_height);
  out.geoid(static_cast<std::uint8_t>(f.geoid));
  return out;
}

msg::GnssVelocity to_message(const Measurement& m, const GnssVelocity& v, const std::string& vessel) {
  msg::GnssVelocity out;
  out.header(header(m, vessel));
  out.v_ned_mps(flat(v.v_ned_mps));
  out.has_vertical(v.has_vertical);
  out.speed_mps(v.speed_mps);
  out.course_deg(v.course_deg);
  out.cov_ned_m2ps2(flat<9>(v.cov_ned_m2ps2));
  return out;
}

msg::Imu to_message(const Measurement& m, const ImuSample& imu, const std::string& vessel) {
  msg::Imu out;
  out.header(header(m, vessel));
  out.f_b_mps2(flat(imu.f_b_mps2));
  out.omega_b_rps(flat(imu.omega_b_rps));
  out.has_specific_force(imu.has_specific_force);
  out.has_angular_rate(imu.has_angular_rate);
  out.has_mag(imu.mag_b_gauss.has_value());
  if (imu.mag_b_gauss) out.mag_b_gauss(flat(*imu.mag_b_gauss));
  out.has_orientation(imu.q_nb.has_value());
  if (imu.q_nb) out.q_nb_wxyz({imu.q_nb->w(), imu.q_nb->x(), imu.q_nb->y(), imu.q_nb->z()});
  return out;
}

msg::Attitude to_message(const Measurement& m, const Attitude& a, const std::string& vessel) {
  msg::Attitude out;
  out.header(header(m, vessel));
  out.heading_true_deg(a.heading_true_deg);
  out.sigma_heading_deg(a.sigma_heading_deg);
  out.has_roll_pitch(a.roll_deg.has_value() && a.pitch_deg.has_value());
  out.roll_deg(a.roll_deg.value_or(0));
  out.pitch_deg(a.pitch_deg.value_or(0));
  out.sigma_roll_pitch_deg(a.sigma_roll_pitch_deg);
  return out;
}

std::optional<Measurement> from_message(const msg::GnssFix& in, std::string& why) {
  GnssFix f;
  f.lat_deg = in.lat_deg();
  f.lon_deg = in.lon_deg();
  f.height_m = in.height_m();
  f.height_msl_m = in.height_msl_m();
  f.satellites = in.satellites();
  f.hdop = in.hdop();
  f.cov_ned_m2 = matrix(in.cov_ned_m2());
  f.cov_from_receiver = in.cov_from_receiver();
  f.has_height = in.has_height();
  if (in.geoid() > static_cast<std::uint8_t>(GeoidSource::configured)) {
    why = "geoid source " + std::to_string(in.geoid()) + " is not 0, 1 or 2";
    return std::nullopt;
  }
  f.geoid = static_cast<GeoidSource>(in.geoid());
  if (in.fix() > static_cast<std::uint8_t>(FixType::simulation)) {
    why = "fix type " + std::to_string(in.fix()) + " is not a GGA quality (0..8)";
    return std::nullopt;
  }
  f.fix = static_cast<FixType>(in.fix());
  if (!finite(f.lat_deg, f.lon_deg, f.height_m) || std::abs(f.lat_deg) > 90 || std::abs(f.lon_deg) > 360) {
    why = "position is not a WGS-84 latitude/longitude/height";
    return std::nullopt;
  }
  const Eigen::Matrix3d& c = f.cov_ned_m2;
  if (!c.allFinite() || !(c.diagonal().array() > 0).all() || !c.isApprox(c.transpose(), 1e-9)) {
    why = "covariance is not symmetric with a positive diagonal";
    return std::nullopt;
  }
  Measurement m = measurement(in.header());
  m.data = f;
  return m;
}

std::optional<Measurement> from_message(const msg::GnssVelocity& in, std::string& why) {
  GnssVelocity v;
  v.v_ned_mps = vector(in.v_ned_mps());
  v.has_vertical = in.has_vertical();
  v.speed_mps = in.speed_mps();
  v.course_deg = in.course_deg();
  v.cov_ned_m2ps2 = matrix(in.cov_ned_m2ps2());
  if (!v.v_ned_mps.allFinite() || !v.cov_ned_m2ps2.allFinite()) {
    why = "velocity or its covariance is not finite";
    return std::nullopt;
  }
  Measurement m = measurement(in.header());
  m.data = v;
  return m;
}

std::optional<Measurement> from_message(const msg::Imu& in, std::string& why) {
  ImuSample imu;
  imu.f_b_mps2 = vector(in.f_b_mps2());
  imu.omega_b_rps = vector(in.omega_b_rps());
  imu.has_specific_force = in.has_specific_force();
  imu.has_angular_rate = in.has_angular_rate();
  if (in.has_mag()) imu.mag_b_gauss = vector(in.mag_b_gauss());
  if (in.has_orientation()) {
    const auto& q = in.q_nb_wxyz();
    imu.q_nb = Eigen::Quaterniond(q[0], q[1], q[2], q[3]);
  }
  if (!imu.f_b_mps2.allFinite() || !imu.omega_b_rps.allFinite()) {
    why = "specific force or angular rate is not finite";
    return std::nullopt;
  }
  Measurement m = measurement(in.header());
  m.data = imu;
  return m;
}

std::optional<Measurement> from_message(const msg::Attitude& in, std::string& why) {
  Attitude a;
  a.heading_true_deg = in.heading_true_deg();
  a.sigma_heading_deg = in.sigma_heading_deg();
  if (in.has_roll_pitch()) {
    a.roll_deg = in.roll_deg();
    a.pitch_deg = in.pitch_deg();
  }
  a.sigma_roll_pitch_deg = in.sigma_roll_pitch_deg();
  if (!finite(a.heading_true_deg, a.sigma_heading_deg) || a.sigma_heading_deg <= 0) {
    why = "heading or its sigma is not a finite, positive value";
    return std::nullopt;
  }
  Measurement m = measurement(in.header());
  m.data = a;
  return m;
}

msg::DepthSounding to_message(const Measurement& m, const DepthSounding& d, const std::string& vessel) {
  msg::DepthSounding out;
  out.header(header(m, vessel));
  out.depth_m(d.depth_m);
  out.sigma_m(d.sigma_m);
  out.has_draft(d.draft_m.has_value());
  out.draft_m(d.draft_m.value_or(0.0));
  return out;
}

msg::WaterSpeed to_message(const Measurement& m, const WaterSpeed& w, const std::string& vessel) {
  msg::WaterSpeed out;
  out.header(header(m, vessel));
  out.forward_mps(w.forward_mps);
  out.has_starboard(w.starboard_mps.has_value());
  out.starboard_mps(w.starboard_mps.value_or(0.0));
  out.sigma_mps(w.sigma_mps);
  out.has_heading(w.heading_true_deg.has_value());
  out.heading_true_deg(w.heading_true_deg.value_or(0.0));
  return out;
}

msg::WaterCurrent to_message(const Measurement& m, const WaterCurrent& c, const std::string& vessel) {
  msg::WaterCurrent out;
  out.header(header(m, vessel));
  out.v_ned_mps(flat(c.v_ned_mps));
  out.cov_ned_m2ps2(flat<9>(c.cov_ned_m2ps2));
  out.has_depth(c.depth_m.has_value());
  out.depth_m(c.depth_m.value_or(0.0));
  return out;
}

msg::Quantity to_message(const Measurement& m, const Quantity& q, const std::string& vessel) {
  msg::Quantity out;
  out.vessel(vessel);
  out.sensor(std::string(m.header.sensor));
  out.name(q.name);
  out.t_valid_ns(m.header.t_valid_ns);
  out.t_receive_ns(m.header.t_receive_ns);
  out.seq(m.header.seq);
  out.unit(q.unit);
  out.values(q.values);
  out.sigmas(q.sigmas);
  return out;
}

// The SDK's contract decides (sf/validate.hpp), as for what a plugin emits.
std::optional<Measurement> checked(Measurement m, std::string& why) {
  if (auto violation = contract_violation(m)) {
    why = *violation;
    return std::nullopt;
  }
  return m;
}

std::optional<Measurement> from_message(const msg::DepthSounding& in, std::string& why) {
  Measurement m = measurement(in.header());
  DepthSounding d{in.depth_m(), in.sigma_m(), std::nullopt};
  if (in.has_draft()) d.draft_m = in.draft_m();
  m.data = d;
  return checked(std::move(m), why);
}

std::optional<Measurement> from_message(const msg::WaterSpeed& in, std::string& why) {
  Measurement m = measurement(in.header());
  WaterSpeed w{in.forward_mps(), std::nullopt, in.sigma_mps(), std::nullopt};
  if (in.has_starboard()) w.starboard_mps = in.starboard_mps();
  if (in.has_heading()) w.heading_true_deg = in.heading_true_deg();
  m.data = w;
  return checked(std::move(m), why);
}

std::optional<Measurement> from_message(const msg::WaterCurrent& in, std::string& why) {
  Measurement m = measurement(in.header());
  WaterCurrent c{vector(in.v_ned_mps()), matrix(in.cov_ned_m2ps2()), std::nullopt};
  if (in.has_depth()) c.depth_m = in.depth_m();
  m.data = c;
  return checked(std::move(m), why);
}

std::optional<Measurement> from_message(const msg::Quantity& in, std::string& why) {
  Measurement m;
  m.header.t_valid_ns = in.t_valid_ns();
  m.header.t_receive_ns = in.t_receive_ns();
  m.data = Quantity{in.name(), in.unit(), in.values(), in.sigmas()};
  return checked(std::move(m), why);
}

}  // namespace sf
