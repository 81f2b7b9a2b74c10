#pragma once
/// @file
/// How a filter's aiding measurements fare against its innovation gates: the
/// health a filter reports (FilterPlugin::health()) and the runtime publishes
/// on the diagnostics topic.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "sf/time.hpp"

namespace sf {

/// One kind of aiding measurement (e.g. "gps_position", "heading").
struct AidingHealth {
  std::string type;
  std::uint64_t accepted = 0;
  std::uint64_t rejected = 0;
  /// Consecutive rejections up to now (0 after an accepted one).
  std::uint32_t rejection_streak = 0;
  /// The last innovation test: NIS over the gate (> 1: rejected). 0 without a gate.
  double last_test_ratio = 0;
  /// Time of validity of the last accepted one; 0: none yet.
  TimeNs last_accepted_ns = 0;
};

struct FilterHealthReport {
  std::vector<AidingHealth> aiding;
};

/// Keeps a FilterHealthReport as a filter tests its measurements.
class AidingHealthTracker {
 public:
  /// `gate` ≤ 0: no gate (the ratio is then 0).
  void record(std::string_view type, double nis, double gate, bool accepted, TimeNs t_ns) {
    AidingHealth& h = entry(type);
    h.last_test_ratio = gate > 0 ? nis / gate : 0;
    if (accepted) {
      ++h.accepted;
      h.rejection_streak = 0;
      h.last_accepted_ns = t_ns;
    } else {
      ++h.rejected;
      ++h.rejection_streak;
    }
  }
  const FilterHealthReport& report() const { return report_; }

 private:
  AidingHealth& entry(std::string_view type) {
    for (auto& h : report_.aiding)
      if (h.type == type) return h;
    report_.aiding.push_back(AidingHealth{std::string(type)});
    return report_.aiding.back();
  }
  FilterHealthReport report_;
};

}  // namespace sf
