#pragma once
// Ties each survey record (water-quality sample, depth sounding, Quantity) to the fused position at its time of
// validity: interpolated between the filter states around it (not the latest state), plus the probe's lever arm rotated
// by the fused attitude, with the uncertainty of both. A sample waits until a state after it exists; if none comes
// within `max_wait_s` of data time, it is placed with the filter's prediction and flagged extrapolated; without any
// valid state it is kept and flagged no-fix. A sample before the first state is carried back from it at its velocity
// (flagged extrapolated) when within `max_wait_s` of it, else kept and flagged no-fix. Runs on the fusion thread (it
// may ask the filter for a prediction).

#include <deque>
#include <functional>
#include <optional>
#include <string>

#include "output/georeferenced_sample.hpp"
#include "output/state_interpolation.hpp"
#include "sf/filter_plugin.hpp"
#include "sf/mounting.hpp"

namespace sf {

class SampleGeoreferencer {
 public:
  using Sink = std::function<void(const GeoreferencedSample&)>;
  using Predictor = std::function<std::optional<FusedState>(TimeNs)>;

  /// `lever_arm`: returns the probe's lever arm for a sensor name.
  /// States are kept for `history_s` (at least the longest sensor lag: a lagged
  /// sample arrives that much after its time of validity).
  SampleGeoreferencer(std::string filter, double max_wait_s, double history_s,
                      std::function<Eigen::Vector3d(std::string_view)> lever_arm, Predictor predict, Sink sink);

  /// A state from any filter (others than the chosen one are ignored).
  void on_state(const FusedState& state);
  /// A water-quality sample, depth sounding or Quantity (other kinds are ignored).
  void on_sample(const Measurement& m);
  /// Data time moved on (any measurement's time): releases samples waited on too long.
  void on_time(TimeNs t_ns);
  /// End of data: places every pending sample with what is known.
  void flush();
  /// A water-quality measurement no state can place (far outside a recorded track):
  /// kept, flagged no-fix.
  void place_without_fix(const Measurement& m) { emit(m, std::nullopt, 0); }

  std::size_t pending() const { return pending_.size(); }

 private:
  struct Pending {
    Measurement measurement;
  };
  void release_ready();
  void place(const Measurement& m, const FusedState* before, const FusedState* after, bool extrapolate);
  void emit(const Measurement& m, const std::optional<FusedState>& state, std::uint32_t flags);

  std::string filter_;
  TimeNs max_wait_ns_;
  TimeNs history_ns_;
  std::function<Eigen::Vector3d(std::string_view)> lever_arm_;
  Predictor predict_;
  Sink sink_;
  std::deque<FusedState> states_;  ///< recent states of the chosen filter, oldest first
  std::deque<Measurement> pending_;
  TimeNs latest_ns_ = std::numeric_limits<TimeNs>::min();
};

}  // namespace sf
