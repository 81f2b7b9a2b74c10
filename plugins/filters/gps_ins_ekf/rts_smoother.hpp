#pragma once
// The Rauch–Tung–Striebel smoother over the record of a forward pass
// (smoothing_record.hpp; docs/smoothing.md gives the equations). Backwards
// over the aiding epochs, in the error state about the forward filter's own
// trajectory:
//   C_k   = P⁺_k Φ_{k+1}ᵀ (P⁻_{k+1})⁻¹
//   Δ_k   = C_k (Δ_{k+1} + δx_{k+1})             (Δ: smoothed − filtered)
//   P^s_k = P⁺_k + C_k (P^s_{k+1} − P⁻_{k+1}) C_kᵀ
// with Δ = 0 and P^s = P⁺ at a segment's last epoch; then forwards over the IMU
// samples, each corrected by its epochs' Δ interpolated in time.

#include <cstdint>
#include <functional>

#include "sf/fused_state.hpp"
#include "smoothing_record.hpp"

namespace sf::ins {

using Matrix9 = Eigen::Matrix<double, 9, 9>;

struct SmoothedSample {
  TimeNs t_ns = 0;
  NavState x;
  /// The error-state covariance's attitude, position and velocity block
  /// (navigation_covariance() turns it into the published one).
  Matrix9 P9 = Matrix9::Zero();
  ErrorVector correction = ErrorVector::Zero();  ///< what the smoother changed: x = x_forward ⊕ correction
  /// Forward and smoothed horizontal positions differ beyond what their
  /// covariances allow, at the nearest epoch (the forward/backward check).
  bool disagrees = false;
};

struct SmootherOptions {
  /// The forward/backward check's probability: an epoch is flagged where
  /// Δᵀ (P⁺ − P^s)⁻¹ Δ over the horizontal position exceeds the chi-square
  /// quantile of 2 degrees of freedom at this probability.
  double check_probability = 0.999;
};

struct SmootherStats {
  std::int64_t epochs = 0, samples = 0, segments = 0;
  std::int64_t disagreeing_epochs = 0;
  /// Epochs whose prior covariance was not positive definite: the chain is
  /// cut there as at a restart.
  std::int64_t singular_priors = 0;
};

/// Smooths the whole record, handing each smoothed sample, in time order, to
/// `sink`.
SmootherStats smooth_record(SmoothingRecordReader& record, const SmootherOptions& options,
                            const std::function<void(const SmoothedSample&)>& sink);

/// A smoothed sample as a filter's state: its covariance from the smoothed
/// one, kSmoothed set, and kSmootherDisagrees where the forward/backward check
/// failed.
FusedState fused_state_of(const SmoothedSample& s);

}  // namespace sf::ins
