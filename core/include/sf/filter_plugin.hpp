#pragma once
/// @file
/// The filter plugin interface: measurements in time order in, fused states out.
///
/// Lifecycle, all driven by the runtime:
///  1. The factory (see plugin_export.hpp) is called with a FilterSetup while the
///     vessel file is validated. It parses `params` (throw sf::ConfigError).
///  2. process() is called on the fusion thread, once per measurement from the
///     filter's declared inputs, in non-decreasing header.t_valid_ns (survey records,
///     sf::is_survey_record, excepted: they may come late). The filter
///     predicts to that time, updates, and may publish states through the context.
///  3. After the last measurement (shutdown or end of a replay) finish() is called.
///  A filter is only ever called from one thread.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "sf/filter_health.hpp"
#include "sf/fused_state.hpp"
#include "sf/measurement.hpp"
#include "sf/mounting.hpp"
#include "sf/params.hpp"
#include "sf/plugin_log.hpp"

namespace sf {

/// A sensor that feeds a filter, with where it sits on the vessel (a GPS
/// antenna's lever arm, an IMU's rotation).
struct FilterInput {
  std::string sensor;
  Mounting mounting;
};

struct FilterSetup {
  std::string name;                 ///< instance name, e.g. "kf"
  std::vector<FilterInput> inputs;  ///< the sensors that feed it, in vessel-file order
  YamlNode params;
};

class FilterContext {
 public:
  virtual ~FilterContext() = default;
  /// Hands a state to every output. The runtime fills state.filter.
  virtual void publish(const FusedState& state) = 0;
  virtual PluginLog& log() = 0;
  /// Whether a state at t_ns would go anywhere: the outputs take states at their
  /// own rates by data time (a 10 Hz topic, a 1 Hz track), and evaluate scores
  /// predictions, so a filter can skip building a state nobody takes (a
  /// covariance read, a copy). A filter that never asks publishes every state,
  /// as it may; the runtime keeps only those wanted.
  virtual bool wants_state(TimeNs /*t_ns*/) const { return true; }
};

class FilterPlugin {
 public:
  virtual ~FilterPlugin() = default;

  virtual void process(const Measurement& measurement, FilterContext& context) = 0;
  /// The estimate predicted forward (without updating) to t_ns ≥ the last
  /// processed time; nullopt before the filter has initialised.
  virtual std::optional<FusedState> predict(TimeNs t_ns) const = 0;
  virtual void finish(FilterContext& /*context*/) {}
  /// How its aiding measurements fare against its gates (for diagnostics).
  /// Called on the fusion thread, between process() calls.
  virtual FilterHealthReport health() const { return {}; }
};

using FilterFactory = std::unique_ptr<FilterPlugin> (*)(const FilterSetup& setup);

}  // namespace sf
