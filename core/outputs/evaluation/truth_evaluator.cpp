#include "evaluation/truth_evaluator.hpp"

#include <algorithm>

#include <Eigen/Cholesky>
#include <cmath>

#include <spdlog/spdlog.h>

#include "sf/chi_square.hpp"
#include "sf/geodesy.hpp"

namespace sf {

namespace {

double rms(double sum_sq, std::uint64_t n) { return n ? std::sqrt(sum_sq / static_cast<double>(n)) : 0.0; }
double fraction(std::uint64_t k, std::uint64_t n) { return n ? static_cast<double>(k) / static_cast<double>(n) : 0.0; }

// Where a NEES lies against the two-sided 95 % interval for 3, 6 or 9
// dimensions: −1 below, 0 inside, 1 above.
int nees_band(double nees, int dof) {
  static const double lo[4] = {0, chi_square_quantile(0.025, 3), chi_square_quantile(0.025, 6),
                               chi_square_quantile(0.025, 9)};
  static const double hi[4] = {0, chi_square_quantile(0.975, 3), chi_square_quantile(0.975, 6),
                               chi_square_quantile(0.975, 9)};
  return nees < lo[dof / 3] ? -1 : nees > hi[dof / 3] ? 1 : 0;
}

}  // namespace

double ErrorStats::horizontal_rms_m() const { return rms(sum_sq_horizontal_m2, count); }
double ErrorStats::vertical_rms_m() const { return rms(sum_sq_vertical_m2, count); }
double ErrorStats::velocity_rms_mps() const { return rms(sum_sq_velocity_m2ps2, velocity_count); }
double ErrorStats::roll_rms_deg() const { return rad_to_deg(rms(sum_sq_roll, attitude_count)); }
double ErrorStats::pitch_rms_deg() const { return rad_to_deg(rms(sum_sq_pitch, attitude_count)); }
double ErrorStats::heading_rms_deg() const { return rad_to_deg(rms(sum_sq_heading, heading_count)); }
double ErrorStats::inside_95_fraction() const { return fraction(inside_95, count); }
double ErrorStats::nees_in_band_fraction() const { return fraction(nees_in_band, nees_count); }
double ErrorStats::nees_above_band_fraction() const { return fraction(nees_above_band, nees_count); }
double ErrorStats::outage_rms_m() const { return rms(outage_sum_sq_horizontal_m2, outage_states); }
double ErrorStats::outage_inside_95_fraction() const { return fraction(outage_inside_95, outage_states); }
double ErrorStats::mid_outage_rms_m() const { return rms(mid_outage_sum_sq_horizontal_m2, mid_outage_states); }

TruthEvaluator::TruthEvaluator(TruthTrajectory truth, std::map<std::string, Mounting, std::less<>> mountings,
                               double max_rate_hz)
    : truth_(std::move(truth)),
      mountings_(std::move(mountings)),
      min_spacing_ns_(max_rate_hz > 0 ? static_cast<TimeNs>(1e9 / max_rate_hz) : 0) {}

void TruthEvaluator::add_position(ErrorStats& stats, const Eigen::Vector3d& e, const Eigen::Matrix2d& cov) {
  const double h = e.head<2>().norm();
  ++stats.count;
  stats.sum_sq_horizontal_m2 += h * h;
  stats.sum_sq_vertical_m2 += e.z() * e.z();
  stats.max_horizontal_m = std::max(stats.max_horizontal_m, h);
  if (h <= horizontal_95_m(cov)) ++stats.inside_95;
}

bool TruthEvaluator::mid_outage(TimeNs t) const {
  return std::any_of(outages_.begin(), outages_.end(), [t](const TimeSpan& o) {
    const TimeNs middle = o.begin_ns + (o.end_ns - o.begin_ns) / 2;
    return t >= middle - kNsPerSecond && t <= middle + kNsPerSecond;
  });
}

bool TruthEvaluator::in_outage(TimeNs t) const {
  for (const TimeSpan& o : outages_)
    if (o.contains(t)) return true;
  // No fix for over a second (and three fix intervals), so that a single
  // corrupted sentence does not count as an outage.
  return last_fix_ns_ && t - *last_fix_ns_ > std::max(kNsPerSecond, 3 * fix_interval_ns_);
}

bool TruthEvaluator::wants_state(std::string_view filter, TimeNs t_ns) const {
  if (!window_.contains(t_ns)) return false;
  const auto it = last_scored_ns_.find(filter);
  return it == last_scored_ns_.end() || t_ns - it->second >= min_spacing_ns_;
}

void TruthEvaluator::on_state(const FusedState& state) {
  if (!state.has(kPositionValid) || !window_.contains(state.t_ns)) return;
  auto [it, fresh] = last_scored_ns_.try_emplace(std::string(state.filter), state.t_ns);
  if (!fresh && state.t_ns - it->second < min_spacing_ns_) return;
  it->second = state.t_ns;
  const auto pose = truth_.at(state.t_ns);
  if (!pose) return;
  ErrorStats& stats = filters_[std::string(state.filter)];
  const Eigen::Vector3d p = truth_.plane().ned_from_lla_deg(state.lat_deg, state.lon_deg, state.height_m);
  const Eigen::Vector3d e_p = p - pose->p_ned_m;
  add_position(stats, e_p, state.cov.topLeftCorner<2, 2>());

  // Velocity and attitude errors where both the filter and the reference have
  // them; NEES over those blocks of [position, velocity, attitude].
  Eigen::Matrix<double, 9, 1> e = Eigen::Matrix<double, 9, 1>::Zero();
  e.head<3>() = e_p;
  std::vector<int> blocks{0};
  if (state.has(kVelocityValid) && pose->v_ned_mps) {
    e.segment<3>(3) = state.v_ned_mps - *pose->v_ned_mps;
    ++stats.velocity_count;
    stats.sum_sq_velocity_m2ps2 += e.segment<3>(3).squaredNorm();
    blocks.push_back(3);
  }
  if (pose->rpy_rad) {
    const Eigen::Vector3d& truth_rpy = *pose->rpy_rad;
    const Eigen::Vector3d rpy = rpy_from_dcm(state.q_nb.toRotationMatrix());
    if (state.has(kHeadingValid)) {
      const double d_yaw = std::remainder(rpy.z() - truth_rpy.z(), 2 * kPi);
      ++stats.heading_count;
      stats.sum_sq_heading += d_yaw * d_yaw;
    }
    if (state.has(kAttitudeValid)) {
      const double d_roll = std::remainder(rpy.x() - truth_rpy.x(), 2 * kPi);
      const double d_pitch = rpy.y() - truth_rpy.y();
      ++stats.attitude_count;
      stats.sum_sq_roll += d_roll * d_roll;
      stats.sum_sq_pitch += d_pitch * d_pitch;
    }
    if (state.has(kAttitudeValid) && state.has(kHeadingValid)) {
      const Eigen::Matrix3d C_true = dcm_from_rpy(truth_rpy.x(), truth_rpy.y(), truth_rpy.z());
      // C_nb,true = (I + [ψ×]) C_nb,est: the estimate's error is −ψ.
      const Eigen::AngleAxisd aa(Eigen::Matrix3d(C_true * state.q_nb.toRotationMatrix().transpose()));
      e.segment<3>(6) = -aa.angle() * aa.axis();
      blocks.push_back(6);
    }
  }
  {
    const int dof = 3 * static_cast<int>(blocks.size());
    // At most 9 × 9: sized at run time, held on the stack (one per scored state).
    using Covariance = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 9, 9>;
    Covariance P(dof, dof);
    Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 9, 1> ed(dof);
    for (int i = 0; i < static_cast<int>(blocks.size()); ++i) {
      ed.segment<3>(3 * i) = e.segment<3>(blocks[i]);
      for (int j = 0; j < static_cast<int>(blocks.size()); ++j)
        P.block<3, 3>(3 * i, 3 * j) = state.cov.block<3, 3>(blocks[i], blocks[j]);
    }
    const Eigen::LDLT<Covariance> ldlt(P);
    if (ldlt.info() == Eigen::Success && ldlt.isPositive()) {
      ++stats.nees_count;
      const int band = nees_band(ed.dot(ldlt.solve(ed)), dof);
      if (band == 0) ++stats.nees_in_band;
      if (band > 0) ++stats.nees_above_band;
    }
  }
  if (in_outage(state.t_ns)) {
    const double h = e_p.head<2>().norm();
    ++stats.outage_states;
    stats.outage_sum_sq_horizontal_m2 += h * h;
    stats.max_outage_drift_m = std::max(stats.max_outage_drift_m, h);
    if (h <= horizontal_95_m(state.cov.topLeftCorner<2, 2>())) ++stats.outage_inside_95;
  }
  if (mid_outage(state.t_ns)) {
    ++stats.mid_outage_states;
    stats.mid_outage_sum_sq_horizontal_m2 += e_p.head<2>().squaredNorm();
  }
}

void TruthEvaluator::on_measurement(const Measurement& m) {
  const auto* fix = m.get_if<GnssFix>();
  if (fix == nullptr || fix->fix == FixType::none) return;
  if (last_fix_ns_ && m.header.t_valid_ns > *last_fix_ns_) {
    // The receiver's rate, from the shortest interval seen (outages only lengthen it).
    fix_interval_ns_ = std::min(fix_interval_ns_, m.header.t_valid_ns - *last_fix_ns_);
  }
  last_fix_ns_ = m.header.t_valid_ns;
  if (!window_.contains(m.header.t_valid_ns)) return;
  const auto pose = truth_.at(m.header.t_valid_ns);
  if (!pose) return;
  Eigen::Vector3d antenna = pose->p_ned_m;
  if (auto it = mountings_.find(m.header.sensor); it != mountings_.end() && !it->second.lever_arm_b_m.isZero()) {
    if (pose->rpy_rad) {
      const Eigen::Vector3d& a = *pose->rpy_rad;
      antenna += dcm_from_rpy(a.x(), a.y(), a.z()) * it->second.lever_arm_b_m;
    } else if (!warned_lever_arm_) {
      warned_lever_arm_ = true;
      spdlog::warn(
          "truth has no attitude: raw fixes of '{}' are compared with the reference point, "
          "not with its antenna {} m away",
          m.header.sensor, it->second.lever_arm_b_m.norm());
    }
  }
  const Eigen::Vector3d p = truth_.plane().ned_from_lla_deg(fix->lat_deg, fix->lon_deg, fix->height_m);
  Eigen::Vector3d error = p - antenna;
  if (!fix->has_height) error.z() = 0;  // a 2-D fix says nothing of its height
  add_position(sensors_[std::string(m.header.sensor)], error, fix->cov_ned_m2.topLeftCorner<2, 2>());
}

}  // namespace sf
