#pragma once
// Where states and measurements go after fusion. The fusion thread never calls an
// Output directly: it goes through AsyncOutput, so a slow disk or network never
// stalls fusion.

#include <string>

#include "output/georeferenced_sample.hpp"
#include "sf/fused_state.hpp"
#include "sf/measurement.hpp"

namespace sf {

/// Which states an output takes, declared once so that the fusion thread can
/// leave out the others before they are built (OutputSet).
struct StateDemand {
  bool states = true;  ///< false: none at all
  std::string filter;  ///< empty: every filter's
  double rate_hz = 0;  ///< by data time, per filter (Decimator); 0: every state
};

class Output {
 public:
  virtual ~Output() = default;
  virtual StateDemand state_demand() const { return {}; }
  /// Gets at least the states state_demand() asks for (maybe more).
  virtual void on_state(const FusedState& /*state*/) {}
  virtual void on_measurement(const Measurement& /*measurement*/) {}
  /// False: raw measurements are not even queued for this output.
  virtual bool wants_measurements() const { return false; }
  /// A water-quality sample with its position (outputs.survey).
  virtual void on_sample(const GeoreferencedSample& /*sample*/) {}
  virtual bool wants_samples() const { return false; }
  /// Makes everything written so far durable (called at shutdown and periodically).
  virtual void flush() {}
  virtual std::string describe() const = 0;
};

}  // namespace sf
