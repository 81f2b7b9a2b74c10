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
  /// Recent NIS per degree of freedom with the noise the sensor states,
  /// accepted or not: an average over about the last 20 tests. About 1 for a
  /// consistent filter; well above 1, the filter or the sensor is wrong. 0
  /// until a test with known dof.
  double mean_nis_per_dof = 0;
  /// The factor the filter applies to the stated noise variance, learnt from
  /// the innovations (1: the sensor is as good as it says).
  double noise_scale = 1;
};

/// One innovation test, as AidingHealthTracker records it.
struct AidingTest {
  std::string_view type;
  double nis = 0;         ///< as tested against the gate
  double nis_stated = 0;  ///< with the noise the sensor states
  double gate = 0;        ///< ≤ 0: no gate
  int dof = 0;
  bool accepted = false;
  TimeNs t_ns = 0;
  double noise_scale = 1;
};

struct FilterHealthReport {
  std::vector<AidingHealth> aiding;
  /// How often the filter restarted part of its state from a measurement because
  /// its gates or its innovations said it had lost track.
  std::uint32_t resets = 0;
  TimeNs last_reset_ns = 0;  ///< time of validity of the last reset; 0: none
  /// Why the last reset happened, with the innovation statistics that said so.
  std::string last_reset_reason;
};

/// Keeps a FilterHealthReport as a filter tests its measurements.
class AidingHealthTracker {
 public:
  /// `gate` ≤ 0: no gate (the ratio is then 0). `dof`: the measurement's
  /// dimension (0: unknown, the NIS average is not kept).
  void record(std::string_view type, double nis, double gate, bool accepted, TimeNs t_ns, int dof = 0) {
    record(AidingTest{type, nis, nis, gate, dof, accepted, t_ns, 1.0});
  }
  void record(const AidingTest& test) {
    AidingHealth& h = entry(test.type);
    const double gate = test.gate;
    const bool accepted = test.accepted;
    const TimeNs t_ns = test.t_ns;
    h.last_test_ratio = gate > 0 ? test.nis / gate : 0;
    h.noise_scale = test.noise_scale;
    if (test.dof > 0) {
      const double per_dof = test.nis_stated / test.dof;
      const bool first = h.accepted + h.rejected == 0;
      h.mean_nis_per_dof = first ? per_dof : h.mean_nis_per_dof + (per_dof - h.mean_nis_per_dof) / 20.0;
    }
    if (accepted) {
      ++h.accepted;
      h.rejection_streak = 0;
      h.last_accepted_ns = t_ns;
    } else {
      ++h.rejected;
      ++h.rejection_streak;
    }
  }
  /// A reset of the filter's state, with the reason the filter gives.
  void record_reset(TimeNs t_ns, std::string reason) {
    ++report_.resets;
    report_.last_reset_ns = t_ns;
    report_.last_reset_reason = std::move(reason);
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
