#pragma once
// The latest GPS data, for the alignment (position, velocity, course) and for
// a restart after the filter lost track. A receiver that gives no velocity
// (GGA only; a dataset without one) gets one from the displacement of its
// fixes over the last seconds before the alignment.

#include <cmath>
#include <deque>
#include <optional>

#include "ins_types.hpp"
#include "sf/measurement.hpp"

namespace sf::ins {

class RecentGps {
 public:
  struct Fix {
    TimeNs t_ns = 0;
    GnssFix fix;
    int input = -1;  ///< the filter input it came from
  };
  struct Velocity {
    TimeNs t_ns = 0;
    GnssVelocity velocity;
    bool from_fixes = false;  ///< derived from successive fixes, not the receiver's
  };

  /// `aligning`: the filter has not aligned yet (only then are fixes kept to
  /// derive a velocity from).
  void on_fix(int input, TimeNs t_ns, const GnssFix& fix, bool aligning);
  void on_velocity(TimeNs t_ns, const GnssVelocity& velocity) { velocity_ = Velocity{t_ns, velocity, false}; }
  /// After the alignment: no more velocities from fixes.
  void aligned() {
    history_.clear();
    derived_.reset();
  }

  const std::optional<Fix>& fix() const { return fix_; }
  /// The receiver's velocity if it is at most `max_age_ns` old, else one derived
  /// from fixes as recent; nullptr without either.
  const Velocity* velocity(TimeNs now_ns, TimeNs max_age_ns) const;

 private:
  std::optional<Fix> fix_;
  std::optional<Velocity> velocity_, derived_;
  std::deque<Fix> history_;  ///< the last few seconds of one receiver's fixes
};

/// Course over ground (rad) from a velocity: a receiver's course field is not
/// always filled in (a dataset, a DDS input), its velocity always is.
inline double course_of(const GnssVelocity& v) { return std::atan2(v.v_ned_mps.y(), v.v_ned_mps.x()); }

}  // namespace sf::ins
