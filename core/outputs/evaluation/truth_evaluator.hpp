#pragma once
// Scores fused states and raw GNSS fixes against a true trajectory: the accuracy
// table of `seafuse run` (with outputs.truth) and `seafuse evaluate`.
//
// For each filter: horizontal, vertical and velocity RMS; roll, pitch and heading
// RMS (when the filter estimates them); the largest horizontal error while no
// GPS fix arrives (an outage); how often the error lies inside the stated 95 %
// circle; and the fraction of states whose NEES (normalised estimation error
// squared, over the blocks the filter declares valid) lies inside its two-sided
// 95 % chi-square interval (about 95 % for a consistent filter).

#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "evaluation/truth_trajectory.hpp"
#include "sf/fused_state.hpp"
#include "sf/measurement.hpp"
#include "sf/mounting.hpp"

namespace sf {

struct ErrorStats {
  std::uint64_t count = 0;
  double sum_sq_horizontal_m2 = 0;
  double sum_sq_vertical_m2 = 0;
  double max_horizontal_m = 0;
  std::uint64_t inside_95 = 0;
  // Filters only:
  std::uint64_t velocity_count = 0;
  double sum_sq_velocity_m2ps2 = 0;
  std::uint64_t attitude_count = 0, heading_count = 0;
  double sum_sq_roll = 0, sum_sq_pitch = 0, sum_sq_heading = 0;  ///< rad²
  double max_outage_drift_m = 0;
  std::uint64_t outage_states = 0, outage_inside_95 = 0;
  double outage_sum_sq_horizontal_m2 = 0;
  std::uint64_t nees_count = 0, nees_in_band = 0, nees_above_band = 0;  ///< above: overconfident
  /// States within a second of the middle of an outage the caller made
  /// (set_outages): where a smoother is weakest, at the furthest from a fix.
  std::uint64_t mid_outage_states = 0;
  double mid_outage_sum_sq_horizontal_m2 = 0;

  double horizontal_rms_m() const;
  double vertical_rms_m() const;
  double velocity_rms_mps() const;
  double roll_rms_deg() const;
  double pitch_rms_deg() const;
  double heading_rms_deg() const;
  double inside_95_fraction() const;
  double nees_in_band_fraction() const;
  double nees_above_band_fraction() const;
  double outage_rms_m() const;
  double outage_inside_95_fraction() const;
  double mid_outage_rms_m() const;
};

/// A span of data time [begin, end).
struct TimeSpan {
  TimeNs begin_ns = 0, end_ns = 0;
  bool contains(TimeNs t) const { return t >= begin_ns && t < end_ns; }
};

class TruthEvaluator {
 public:
  /// `mountings`: where each sensor sits, so that a raw fix is compared with the
  /// true position of its antenna, not of the reference point. States are scored
  /// at most `max_rate_hz` per filter (0: every state handed in).
  TruthEvaluator(TruthTrajectory truth, std::map<std::string, Mounting, std::less<>> mountings,
                 double max_rate_hz = 10.0);

  /// Only states and fixes inside `window` are scored.
  void set_window(TimeSpan window) { window_ = window; }
  /// GPS outages the caller made (evaluate --outages): states inside them count
  /// as outage states from their first instant, besides those the gaps in the
  /// fixes show.
  void set_outages(std::vector<TimeSpan> outages) { outages_ = std::move(outages); }

  void on_state(const FusedState& state);
  /// Whether on_state() would score a state of `filter` at t (inside the window,
  /// at most max_rate_hz).
  bool wants_state(std::string_view filter, TimeNs t_ns) const;
  void on_measurement(const Measurement& measurement);

  /// Keyed by filter name and by sensor name.
  const std::map<std::string, ErrorStats, std::less<>>& filters() const { return filters_; }
  const std::map<std::string, ErrorStats, std::less<>>& sensors() const { return sensors_; }
  const TruthTrajectory& truth() const { return truth_; }
  TruthTrajectory& truth() { return truth_; }

 private:
  void add_position(ErrorStats& stats, const Eigen::Vector3d& error_ned_m, const Eigen::Matrix2d& cov_ne);
  bool in_outage(TimeNs t) const;
  bool mid_outage(TimeNs t) const;

  TruthTrajectory truth_;
  std::map<std::string, Mounting, std::less<>> mountings_;
  TimeNs min_spacing_ns_;
  TimeSpan window_{std::numeric_limits<TimeNs>::min(), std::numeric_limits<TimeNs>::max()};
  std::vector<TimeSpan> outages_;
  std::map<std::string, ErrorStats, std::less<>> filters_;
  std::map<std::string, ErrorStats, std::less<>> sensors_;
  std::map<std::string, TimeNs, std::less<>> last_scored_ns_;
  std::optional<TimeNs> last_fix_ns_;
  TimeNs fix_interval_ns_ = kNsPerSecond;  ///< learnt from the fixes seen
  bool warned_lever_arm_ = false;
};

}  // namespace sf
