#pragma once
// What the filter does when its GPS tests go wrong (docs/gps_ins_ekf.md,
// "Gating and recovery"). One monitor per kind of GPS test (position,
// velocity) watches every test's outcome and answers with an action:
//
// - inflate: every test rejected for `inflate_after_s`, but each innovation
//   within the glitch radius (the filter's caller decides that). A jump is
//   larger than the radius; an innovation inside it that the gate still
//   refuses says the filter's own covariance is too small, so its position
//   (velocity) covariance grows by the innovation and the next test passes —
//   the filter drifts back in instead of being locked out while its error grows.
// - restart, lost track: the last `window` accepted tests average more than
//   `lost_nis_ratio` NIS per degree of freedom — innovations the gate lets
//   through but far too large for the covariance (at the default 4, errors
//   twice what the filter states), the signature of a filter that lost track
//   and is dragged along by fixes it barely accepts, with rejections in
//   between that break any streak. A consistent filter averages 1 (over 60
//   dof, above 4 has a probability below 1e-20); one that is merely optimistic,
//   as every filter is on data it was not tuned on, stays well below.
//   Rejected tests never count here, so a jump cannot cause it.
// - restart, streak: every test rejected for `reset_after_s` (beyond the
//   glitch radius all the while, or inflating did not help): after that long,
//   trusting the GPS is the better bet, and a lasting fault of one receiver
//   among several is the fault isolation's business.

#include <cstdint>
#include <deque>
#include <optional>
#include <string>

#include "sf/time.hpp"

namespace sf::ins {

struct TrackPolicy {
  double inflate_after_s = 1.0;
  double reset_after_s = 10.0;
  int window = 20;
  double lost_nis_ratio = 4.0;  ///< 0: no lost-track test
};

class TrackMonitor {
 public:
  enum class Action { none, inflate, restart };
  struct Verdict {
    Action action = Action::none;
    std::string reason;  ///< for a restart: why, with the figures that decided it
  };

  TrackMonitor(std::string kind, TrackPolicy policy);

  /// One test of this kind; `within_glitch_radius`: the innovation is small
  /// enough to be the filter's error rather than a GPS glitch.
  Verdict record(TimeNs t_ns, double nis, int dof, double gate, bool accepted, bool within_glitch_radius);
  /// After a restart (of any kind's making): every criterion starts again.
  void clear();

 private:
  Verdict on_rejected(TimeNs t, double nis, double gate, bool within_glitch_radius);
  Verdict on_accepted(double nis, int dof);

  std::string kind_;
  TrackPolicy policy_;
  std::optional<TimeNs> rejecting_since_;
  std::uint64_t streak_ = 0;
  std::deque<std::pair<double, int>> accepted_;  ///< NIS, dof
  double nis_sum_ = 0;
  int dof_sum_ = 0;
};

}  // namespace sf::ins
