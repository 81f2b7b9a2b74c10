#include "dds/fused_state_topic.hpp"

#include <cmath>

#include "sf/iho_s44.hpp"

namespace sf {

msg::FusedState to_message(const FusedState& s, const std::string& vessel) {
  msg::FusedState m;
  m.vessel(vessel);
  m.filter(std::string(s.filter));
  m.t_ns(s.t_ns);
  m.lat_deg(s.lat_deg);
  m.lon_deg(s.lon_deg);
  m.height_m(s.height_m);
  m.v_ned_mps({s.v_ned_mps.x(), s.v_ned_mps.y(), s.v_ned_mps.z()});
  m.q_nb_wxyz({s.q_nb.w(), s.q_nb.x(), s.q_nb.y(), s.q_nb.z()});
  m.rpy_deg({s.rpy_deg.x(), s.rpy_deg.y(), s.rpy_deg.z()});
  std::array<double, 81> cov{};
  Eigen::Map<Eigen::Matrix<double, 9, 9, Eigen::RowMajor>>(cov.data()) = s.cov;
  m.cov(cov);
  m.h95_m(horizontal_95_m(s.cov.topLeftCorner<2, 2>()));
  m.v95_m(vertical_95_m(s.cov(2, 2)));
  m.iho_s44_order(std::string(iho_s44_name(iho_s44_order(m.h95_m(), std::nan("")))));
  m.status(s.status);
  m.faulty_inputs(s.faulty_inputs);
  return m;
}

FusedState from_message(const msg::FusedState& m) {
  FusedState s;
  s.filter = m.filter();
  s.t_ns = m.t_ns();
  s.lat_deg = m.lat_deg();
  s.lon_deg = m.lon_deg();
  s.height_m = m.height_m();
  s.v_ned_mps = Eigen::Vector3d(m.v_ned_mps().data());
  const auto& q = m.q_nb_wxyz();
  s.q_nb = Eigen::Quaterniond(q[0], q[1], q[2], q[3]);
  s.rpy_deg = Eigen::Vector3d(m.rpy_deg().data());
  s.cov = Eigen::Map<const Eigen::Matrix<double, 9, 9, Eigen::RowMajor>>(m.cov().data());
  s.status = m.status();
  s.faulty_inputs = m.faulty_inputs();
  return s;
}

}  // namespace sf
