#include "rts_smoother.hpp"

#include <Eigen/Cholesky>
#include <vector>

#include "navigation_equations.hpp"
#include "sf/chi_square.hpp"
#include "sf/geodesy.hpp"
#include "sf/mounting.hpp"

namespace sf::ins {

namespace {

// What the forward sweep needs of each epoch once the backward pass is done,
// held for every epoch of the survey: ~700 bytes (a 10-hour survey with 15
// epochs a second, 380 MB).
struct SmoothedEpoch {
  TimeNs t_ns = 0;
  bool segment_start = false;
  bool disagrees = false;
  ErrorVector delta = ErrorVector::Zero();        ///< smoothed − filtered, about x⁺
  ErrorVector delta_prior = ErrorVector::Zero();  ///< the same about x⁻: Δ + the updates' correction
  Eigen::Matrix<double, 45, 1> P9_upper;          ///< P^s's navigation block, its upper triangle

  void set_P9(const Matrix9& P) {
    int k = 0;
    for (int j = 0; j < 9; ++j)
      for (int i = 0; i <= j; ++i) P9_upper[k++] = P(i, j);
  }
  Matrix9 P9() const {
    Matrix9 P;
    int k = 0;
    for (int j = 0; j < 9; ++j)
      for (int i = 0; i <= j; ++i) P(i, j) = P(j, i) = P9_upper[k++];
    return P;
  }
};

// The backward recursion's state: epoch k+1's smoothed error and covariance
// and what of it the step to k needs.
struct Next {
  ErrorVector delta;
  ErrorMatrix Ps;
  ErrorMatrix P_prior;
  ErrorMatrix phi;
  ErrorVector dx;
  bool chain_ends = true;  ///< no epoch after, or a segment starts there
};

// Δᵀ (P⁺ − P^s)⁻¹ Δ on the horizontal position exceeds `limit`.
bool disagrees(const ErrorVector& delta, const ErrorMatrix& P_post, const ErrorMatrix& Ps, double limit) {
  const Eigen::Matrix2d D = (P_post - Ps).block<2, 2>(kPos, kPos);
  const Eigen::LLT<Eigen::Matrix2d> llt(D);
  if (llt.info() != Eigen::Success || D.trace() <= 0) return false;  // nothing to test against
  const Eigen::Vector2d d = delta.segment<2>(kPos);
  return d.dot(llt.solve(d)) > limit;
}

std::vector<SmoothedEpoch> backward_pass(SmoothingRecordReader& record, const SmootherOptions& options,
                                         SmootherStats& stats) {
  const double limit = chi_square_quantile(options.check_probability, 2);
  std::vector<SmoothedEpoch> out(static_cast<std::size_t>(record.epochs()));
  Next next;
  for (std::int64_t k = record.epochs() - 1; k >= 0; --k) {
    const SmoothingEpoch& e = record.epoch(k);
    SmoothedEpoch& s = out[static_cast<std::size_t>(k)];
    s.t_ns = e.t_ns;
    s.segment_start = e.segment_start;
    ErrorVector delta = ErrorVector::Zero();
    ErrorMatrix Ps = e.P_post;
    if (!next.chain_ends) {
      const Eigen::LLT<ErrorMatrix> prior(next.P_prior);
      if (prior.info() == Eigen::Success) {
        // Cᵀ = (P⁻)⁻¹ Φ P⁺, P⁻ being symmetric.
        const ErrorMatrix Ct = prior.solve(next.phi * e.P_post);
        delta.noalias() = Ct.transpose() * (next.delta + next.dx);
        const ErrorMatrix CtDelta = (next.Ps - next.P_prior) * Ct;
        Ps.noalias() += Ct.transpose() * CtDelta;
        Ps = (0.5 * (Ps + Ps.transpose())).eval();
      } else {
        ++stats.singular_priors;
      }
    }
    s.delta = delta;
    s.delta_prior = delta + e.dx;
    s.set_P9(Ps.topLeftCorner<9, 9>());
    s.disagrees = disagrees(delta, e.P_post, Ps, limit);
    stats.disagreeing_epochs += s.disagrees ? 1 : 0;
    stats.segments += e.segment_start ? 1 : 0;

    next.delta = delta;
    next.Ps = Ps;
    next.P_prior = e.P_prior;
    next.phi.setIdentity();
    next.phi.topRows<9>() = e.phi;
    next.dx = e.dx;
    next.chain_ends = e.segment_start;
  }
  stats.epochs = record.epochs();
  return out;
}

}  // namespace

SmootherStats smooth_record(SmoothingRecordReader& record, const SmootherOptions& options,
                            const std::function<void(const SmoothedSample&)>& sink) {
  SmootherStats stats;
  const std::vector<SmoothedEpoch> epochs = backward_pass(record, options, stats);
  SmoothingSample sample;
  SmoothedSample out;
  while (record.next_sample(sample)) {
    if (sample.epoch < 0 || sample.epoch >= static_cast<std::int64_t>(epochs.size())) continue;
    const SmoothedEpoch& a = epochs[static_cast<std::size_t>(sample.epoch)];
    const SmoothedEpoch* b = sample.epoch + 1 < static_cast<std::int64_t>(epochs.size())
                                 ? &epochs[static_cast<std::size_t>(sample.epoch + 1)]
                                 : nullptr;
    // Between epochs a and b the forward state is a's posterior propagated:
    // its smoothed correction goes from a's Δ to b's Δ + δx (about b's prior),
    // taken as linear in time over the second or less between them.
    out.correction = a.delta;
    out.P9 = a.P9();
    out.disagrees = a.disagrees;
    if (b != nullptr && !b->segment_start && b->t_ns > a.t_ns) {
      const double w =
          std::clamp(static_cast<double>(sample.t_ns - a.t_ns) / static_cast<double>(b->t_ns - a.t_ns), 0.0, 1.0);
      out.correction = (1 - w) * a.delta + w * b->delta_prior;
      out.P9 = (1 - w) * out.P9 + w * b->P9();
      out.disagrees = w < 0.5 ? a.disagrees : b->disagrees;
    }
    out.t_ns = sample.t_ns;
    out.x = apply_error(sample.x, out.correction);
    sink(out);
    ++stats.samples;
  }
  return stats;
}

FusedState fused_state_of(const SmoothedSample& s) {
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
  ErrorMatrix P = ErrorMatrix::Zero();
  P.topLeftCorner<9, 9>() = s.P9;
  out.cov = navigation_covariance(s.x, P);
  out.status = kPositionValid | kVelocityValid | kAttitudeValid | kHeadingValid | kSmoothed;
  if (s.disagrees) out.status |= kSmootherDisagrees;
  return out;
}

}  // namespace sf::ins
