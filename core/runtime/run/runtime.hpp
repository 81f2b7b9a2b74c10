#pragma once
// The runtime: builds every part a vessel file names, runs them, and reports.
// Its sources (transports and replays) feed a Pipeline (runtime/pipeline.hpp)
// whose consumers are the outputs, the survey georeferencer, the truth
// evaluator and the diagnostics.
//
// Threads: one Asio thread for live transports and parsing; one replay thread
// when any sensor replays a file; one fusion thread that drains the queue into
// the filters; one thread per output.

#include <atomic>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "config/vessel_config.hpp"
#include "evaluation/truth_evaluator.hpp"
#include "fusion/filter_channel.hpp"
#include "fusion/sensor_channel.hpp"
#include "output/output_set.hpp"
#include "survey/survey_placement.hpp"

namespace sf {

struct RunSummary {
  double wall_s = 0;
  std::uint64_t measurements_in = 0;  ///< released by the queue into fusion
  std::uint64_t states_out = 0;
  /// Time the fusion thread spent on measurements (filters, evaluation, output
  /// hand-off), excluding waits: what bounds the replay rate at speed 0.
  double fusion_busy_s = 0;
  MeasurementQueue::Stats queue;
  struct Sensor {
    std::string name;
    SensorCounters counters;
  };
  std::vector<Sensor> sensors;
  struct Filter {
    std::string name;
    std::uint64_t states_out = 0;
    std::uint64_t failures = 0;
    FilterHealthReport health;  ///< gate statistics at the end of the run
  };
  std::vector<Filter> filters;
  using Samples = PlacementCounts;
  Samples samples;                        ///< water-quality samples georeferenced (outputs.survey)
  Samples soundings;                      ///< depth soundings georeferenced
  Samples quantities;                     ///< other quantities (sf::Quantity) georeferenced
  std::vector<OutputSet::Tally> outputs;  ///< per output: written, dropped
  std::map<std::string, ErrorStats, std::less<>> filter_errors;  ///< with outputs.truth
  std::map<std::string, ErrorStats, std::less<>> sensor_errors;
  double measurements_per_s() const { return wall_s > 0 ? measurements_in / wall_s : 0; }
  double fusion_capacity_per_s() const { return fusion_busy_s > 0 ? measurements_in / fusion_busy_s : 0; }
};

class Runtime {
 public:
  /// Loads the plugins and creates every sensor and filter instance, which
  /// validates their parameters. Throws ConfigError or PluginLoadError; nothing
  /// is opened yet.
  explicit Runtime(VesselConfig config);
  ~Runtime();

  Runtime(const Runtime&) = delete;
  Runtime& operator=(const Runtime&) = delete;

  /// Opens transports and outputs and runs until every replay has ended (when no
  /// sensor is live) or stop() is called; then drains the queue, flushes every
  /// output and returns the summary. With `handle_signals`, SIGINT and SIGTERM
  /// call stop().
  RunSummary run(bool handle_signals = false);
  /// Thread-safe; may be called before or during run().
  void stop();
  /// Another consumer of what fusion releases (before run(); it must outlive
  /// it): a tool that reads the vessel's recordings through its plugins.
  void add_consumer(FusionConsumer& consumer);

  const VesselConfig& config() const { return config_; }

 private:
  struct Impl;
  VesselConfig config_;
  std::unique_ptr<Impl> impl_;
};

/// Logs the summary the way `seafuse run` prints it at exit.
void log_summary(const RunSummary& summary);

}  // namespace sf
