#include "track_monitor.hpp"

#include <cstdio>

namespace sf::ins {

TrackMonitor::TrackMonitor(std::string kind, TrackPolicy policy) : kind_(std::move(kind)), policy_(policy) {}

TrackMonitor::Verdict TrackMonitor::record(TimeNs t, double nis, int dof, double gate, bool accepted,
                                           bool within_glitch_radius) {
  return accepted ? on_accepted(nis, dof) : on_rejected(t, nis, gate, within_glitch_radius);
}

TrackMonitor::Verdict TrackMonitor::on_rejected(TimeNs t, double nis, double gate, bool within_glitch_radius) {
  if (!rejecting_since_) rejecting_since_ = t;
  ++streak_;
  const double rejecting_s = ns_to_seconds(t - *rejecting_since_);
  if (rejecting_s >= policy_.reset_after_s) {
    char text[256];
    std::snprintf(text, sizeof text,
                  "%s: every test rejected for %.1f s (%llu in a row, last NIS %.3g against a gate of %.3g)",
                  kind_.c_str(), rejecting_s, static_cast<unsigned long long>(streak_), nis, gate);
    return {Action::restart, text};
  }
  if (within_glitch_radius && rejecting_s >= policy_.inflate_after_s) return {Action::inflate, {}};
  return {};
}

TrackMonitor::Verdict TrackMonitor::on_accepted(double nis, int dof) {
  rejecting_since_.reset();
  streak_ = 0;
  if (policy_.lost_nis_ratio <= 0) return {};
  accepted_.emplace_back(nis, dof);
  nis_sum_ += nis;
  dof_sum_ += dof;
  if (accepted_.size() > static_cast<std::size_t>(policy_.window)) {
    nis_sum_ -= accepted_.front().first;
    dof_sum_ -= accepted_.front().second;
    accepted_.pop_front();
  }
  if (accepted_.size() < static_cast<std::size_t>(policy_.window)) return {};
  const double mean = nis_sum_ / dof_sum_;
  if (mean <= policy_.lost_nis_ratio) return {};
  char text[256];
  std::snprintf(text, sizeof text,
                "%s: the last %zu accepted innovations average %.2f NIS per degree of freedom (consistent: 1; "
                "lost track above %.2f)",
                kind_.c_str(), accepted_.size(), mean, policy_.lost_nis_ratio);
  return {Action::restart, text};
}

void TrackMonitor::clear() {
  rejecting_since_.reset();
  streak_ = 0;
  accepted_.clear();
  nis_sum_ = 0;
  dof_sum_ = 0;
}

}  // namespace sf::ins
