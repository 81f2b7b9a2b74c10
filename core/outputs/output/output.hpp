#pragma once
// Where states and measurements go after fusion. The fusion thread never calls an
// Output directly: it goes through AsyncOutput, so a slow disk or network never
// stalls fusion.

#include <cstdint>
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

/// How an output fares, as its own thread sees it (Output::health()).
struct OutputHealth {
  std::string state = "ok";  ///< ok | failing (cannot write: holding what it has)
  std::uint64_t held = 0;    ///< records kept in memory, not yet durable
  std::uint64_t lost = 0;    ///< records given up: more to hold than the bound
  std::string last_error;    ///< the latest failure, naming the file ("" when none)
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
  /// Called on the output's thread after each flush (AsyncOutput keeps a copy).
  virtual OutputHealth health() const { return {}; }
  virtual std::string describe() const = 0;
};

}  // namespace sf
