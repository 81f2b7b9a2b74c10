#pragma once
// The time shift between two recordings of one motion: the τ for which an
// observed signal z(t) best matches a reference y(t + τ), up to an offset and a
// drift per segment (a heading's mounting and a gyro's bias, a position's
// datum and a velocity's bias). `seafuse calibrate timing` runs it three times
// (docs/timing-calibration.md).

#include <array>
#include <cstddef>
#include <span>
#include <vector>

namespace sf::calibrate {

/// A signal at increasing times (seconds), read between samples by linear
/// interpolation, or by cubic Hermite interpolation where its rate at each
/// sample is known (an integrated velocity: read linearly, its error would
/// vanish at the samples and bend the cost towards shifts that are multiples
/// of the sample interval).
struct Series {
  std::vector<double> t, value;
  std::vector<double> rate;  ///< empty, or d value / dt at each sample

  void add(double time_s, double v) {
    t.push_back(time_s);
    value.push_back(v);
  }
  void add(double time_s, double v, double dv_dt) {
    add(time_s, v);
    rate.push_back(dv_dt);
  }
  std::size_t size() const { return t.size(); }
};

/// One signal pair: what is observed and the reference it is matched to, and
/// optionally two regressors per observed sample whose coefficients are fitted
/// over the whole survey with the shift (a course's crab in a steady current:
/// timing_calibration.cpp).
struct ShiftChannel {
  const Series* observed;
  const Series* reference;
  const std::vector<std::array<double, 2>>* regressors = nullptr;
};

struct ShiftOptions {
  double max_shift_s = 1.0;  ///< searched over [−max, +max]
  double segment_s = 60.0;   ///< each segment gets its own offset and drift
  /// A gap longer than this (in either signal) ends a segment: no offset is
  /// carried across an outage or a stretch too slow for a course.
  double max_gap_s = 2.0;
  int jackknife_blocks = 10;
};

struct ShiftEstimate {
  bool found = false;  ///< false: too little data, or the best shift at the search's edge
  double shift_s = 0;  ///< z(t) ≈ y(t + shift)
  double sigma_s = 0;  ///< 1σ, delete-a-block jackknife over the survey's blocks
  std::size_t samples = 0;
  std::size_t segments = 0;
  double residual_rms = 0;  ///< of z after the fit, in z's unit
};

/// The least-squares shift over every channel's samples together (the per-segment
/// lines and the survey-wide regressors solved at each trial shift): a grid at
/// 5 ms over the range, then a golden-section search around the best point;
/// its uncertainty from the scatter of the estimates that leave out each block
/// of segments in turn (robust to residuals correlated in time, which a
/// least-squares formula would take for independent).
ShiftEstimate estimate_shift(std::span<const ShiftChannel> channels, const ShiftOptions& options = {});

}  // namespace sf::calibrate
