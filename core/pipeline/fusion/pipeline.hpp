#pragma once
// The one path every measurement takes once a source has made it: the
// time-ordered queue, then the filters that read its sensor, then the consumers
// (outputs, the survey georeferencer, the truth evaluator, a printer).
// `seafuse run`, `evaluate` and `decode` all drive a Pipeline; they differ only
// in their sources and consumers (docs/architecture.md, "One pipeline").
//
// Threads: push into queue() from any thread; fuse() runs on one thread (the
// fusion thread), and every consumer and filter is called from it alone.

#include <chrono>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "fusion/filter_channel.hpp"
#include "queue/measurement_queue.hpp"

namespace sf {

/// What sees the measurements and states of a fusion run. Called on the fusion
/// thread only, in the order the consumers were added.
class FusionConsumer {
 public:
  virtual ~FusionConsumer() = default;
  /// Before any filter fuses `m`: the filters are as of just before its time.
  virtual void before_fusing(const Measurement& /*m*/) {}
  /// After the filters that read its sensor have fused `m`.
  virtual void on_measurement(const Measurement& /*m*/) {}
  /// A state a filter published while fusing (one some consumer wanted: a
  /// consumer may get states it did not ask for).
  virtual void on_state(const FusedState& /*state*/) {}
  /// Whether it takes a state of `filter` at t (asked before the filter builds
  /// one; states nobody wants are not built). Default: every state.
  virtual bool wants_state(std::string_view /*filter*/, TimeNs /*t_ns*/) const { return true; }
  /// Fusion has taken a batch from the queue and fused it all: a consumer that
  /// holds what it was given to pass it on in bulk passes it on now, so nothing
  /// waits longer than the batch it came in.
  virtual void on_batch_end() {}
  /// The queue is empty and every source has finished; the filters can still predict.
  virtual void on_end_of_data() {}
  /// The filters have finished (their last states are out).
  virtual void on_finished() {}
};

class Pipeline {
 public:
  struct Stats {
    std::uint64_t measurements_in = 0;  ///< released by the queue into fusion
    std::uint64_t states_out = 0;
    /// Time spent on measurements (filters and consumers), waits excluded.
    double busy_s = 0;
  };

  explicit Pipeline(MeasurementQueue::Options options);
  ~Pipeline();
  Pipeline(const Pipeline&) = delete;
  Pipeline& operator=(const Pipeline&) = delete;

  MeasurementQueue& queue() { return queue_; }
  const MeasurementQueue& queue() const { return queue_; }

  /// What a filter channel hands its states to: make_filter_channel(…, pipeline.state_handler()).
  FilterChannel::StateHandler state_handler();
  /// Adds a filter fed with the measurements of the sensors named in `inputs`
  /// (a name listed twice is fused once).
  void add_filter(std::unique_ptr<FilterChannel> filter, const std::vector<std::string>& inputs);
  /// Not owned: it must outlive fuse().
  void add_consumer(FusionConsumer& consumer);

  /// Drains the queue through the filters and consumers until every source has
  /// finished (or the queue is closed), then finishes the filters.
  void fuse();

  const std::vector<std::unique_ptr<FilterChannel>>& filters() const { return filters_; }
  /// After fuse() has returned (or from the fusion thread).
  Stats stats() const { return stats_; }

 private:
  struct Route {
    std::string sensor;
    std::vector<FilterChannel*> filters;
  };
  const Route* route_for(std::string_view sensor);
  void fuse_one(const Measurement& m);
  void on_state(const FusedState& state);
  bool state_wanted(std::string_view filter, TimeNs t_ns) const;

  MeasurementQueue queue_;
  std::vector<std::unique_ptr<FilterChannel>> filters_;
  std::vector<Route> routes_;
  const Route* last_route_ = nullptr;  // measurements come in runs of one sensor
  std::vector<FusionConsumer*> consumers_;
  Stats stats_;
};

}  // namespace sf
