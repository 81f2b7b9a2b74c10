#include "recent_gps.hpp"

#include <cmath>

#include "measurement_models.hpp"
#include "sf/geodesy.hpp"

namespace sf::ins {

void RecentGps::on_fix(int input, TimeNs t, const GnssFix& f, bool aligning) {
  fix_ = Fix{t, f, input};
  if (!aligning) return;
  history_.push_back(*fix_);
  while (t - history_.front().t_ns > 5 * kNsPerSecond || history_.front().input != input) history_.pop_front();
  const Fix& first = history_.front();
  const double dt = ns_to_seconds(t - first.t_ns);
  if (dt < 1.0) return;
  const Vector3 a(deg_to_rad(first.fix.lat_deg), deg_to_rad(first.fix.lon_deg), first.fix.height_m);
  const Vector3 b(deg_to_rad(f.lat_deg), deg_to_rad(f.lon_deg), f.height_m);
  const Vector3 d_llh(b.x() - a.x(), std::remainder(b.y() - a.y(), 2 * kPi), b.z() - a.z());
  const Vector3 d_ned = metres_to_llh(b).inverse() * d_llh;
  // Horizontal only: a height difference of noisy fixes over seconds is no
  // vertical velocity worth starting from.
  GnssVelocity v;
  v.v_ned_mps = Vector3(d_ned.x(), d_ned.y(), 0.0) / dt;
  v.has_vertical = false;
  v.speed_mps = v.v_ned_mps.head<2>().norm();
  v.course_deg = std::fmod(rad_to_deg(course_of(v)) + 360.0, 360.0);
  v.cov_ned_m2ps2 = (f.cov_ned_m2 + first.fix.cov_ned_m2) / (dt * dt);
  derived_ = Velocity{t, v, true};
}

const RecentGps::Velocity* RecentGps::velocity(TimeNs now, TimeNs max_age) const {
  if (velocity_ && now - velocity_->t_ns <= max_age) return &*velocity_;
  if (derived_ && now - derived_->t_ns <= max_age) return &*derived_;
  return nullptr;
}

}  // namespace sf::ins
