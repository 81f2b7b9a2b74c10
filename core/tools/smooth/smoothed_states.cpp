#include "smooth/smoothed_states.hpp"

#include <cmath>

#include "config/vessel_config.hpp"
#include "navigation_equations.hpp"
#include "sf/geodesy.hpp"
#include "sf/mounting.hpp"

namespace sf {

bool request_smoothing_record(FilterConfig& filter, const std::filesystem::path& base) {
  if (filter.plugin != "gps_ins_ekf") return false;
  if (!filter.params.defined()) filter.params.node = YAML::Node(YAML::NodeType::Map);
  filter.params.node["smoothing"]["record"] = base.string();
  return true;
}

FusedState fused_state_of(const ins::SmoothedSample& s) {
  FusedState out;
  out.t_ns = s.t_ns;
  out.lat_deg = rad_to_deg(s.x.p_llh.x());
  out.lon_deg = rad_to_deg(std::remainder(s.x.p_llh.y(), 2 * kPi));
  out.height_m = s.x.p_llh.z();
  out.v_ned_mps = s.x.v_ned_mps;
  out.q_nb = s.x.q_nb;
  const Eigen::Vector3d rpy = rpy_from_dcm(s.x.C_nb());
  out.rpy_deg = {rad_to_deg(rpy.x()), rad_to_deg(rpy.y()), std::fmod(rad_to_deg(rpy.z()) + 360.0, 360.0)};
  // navigation_covariance reads only the attitude, position and velocity blocks.
  ins::ErrorMatrix P = ins::ErrorMatrix::Zero();
  P.topLeftCorner<9, 9>() = s.P9;
  out.cov = ins::navigation_covariance(s.x, P);
  out.status = kPositionValid | kVelocityValid | kAttitudeValid | kHeadingValid | kSmoothed;
  if (s.disagrees) out.status |= kSmootherDisagrees;
  return out;
}

ins::SmootherStats smooth_recorded_survey(const std::filesystem::path& base,
                                          const std::function<void(const FusedState&)>& sink,
                                          const ins::SmootherOptions& options) {
  ins::SmoothingRecordReader record(base);
  return ins::smooth_record(record, options, [&](const ins::SmoothedSample& s) { sink(fused_state_of(s)); });
}

}  // namespace sf
