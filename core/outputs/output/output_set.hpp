#pragma once
// Every output of a run, as one consumer of the pipeline: each state, measurement
// and georeferenced sample is handed to every output's own thread (AsyncOutput).

#include <memory>
#include <string>
#include <vector>

#include "fusion/pipeline.hpp"
#include "output/async_output.hpp"
#include "output/decimator.hpp"

namespace sf {

class OutputSet : public FusionConsumer {
 public:
  struct Tally {
    std::string output;
    std::uint64_t written = 0;
    std::uint64_t dropped = 0;  ///< live, behind a full queue (never in a replay)
  };

  /// `replay`: nothing is live, so a full output queue makes fusion wait
  /// rather than drop (AsyncOutput's wait_when_full).
  explicit OutputSet(bool replay) : replay_(replay) {}

  void add(std::unique_ptr<Output> output);
  /// Drains and closes every output (after fusion has ended).
  void close();
  /// Destroys the outputs (before the DDS participants their writers belong to).
  void clear() {
    outputs_.clear();
    gates_.clear();
  }
  /// Per output, what it wrote and dropped (after close()).
  std::vector<Tally> tallies() const;
  /// Per output, how it fares now (any thread).
  struct Report {
    std::string output;
    OutputHealth health;
    std::uint64_t written = 0, dropped = 0, errors = 0;
  };
  std::vector<Report> reports() const;
  bool empty() const { return outputs_.empty(); }

  bool wants_state(std::string_view filter, TimeNs t_ns) const override;
  void on_state(const FusedState& state) override;
  void on_measurement(const Measurement& m) override;
  void on_sample(const GeoreferencedSample& sample);
  /// Hands what each output was given since the last batch to its thread.
  void on_batch_end() override;

 private:
  /// An output's StateDemand on the fusion thread: a state goes to the output's
  /// thread only when its own rule would take it (the same rule: Decimator).
  struct StateGate {
    explicit StateGate(const StateDemand& d) : demand(d), decimator(d.rate_hz) {}
    bool would_take(std::string_view filter, TimeNs t) const {
      return demand.states && (demand.filter.empty() || filter == demand.filter) && decimator.would_admit(filter, t);
    }
    StateDemand demand;
    Decimator decimator;
  };

  bool replay_;
  std::vector<std::unique_ptr<AsyncOutput>> outputs_;
  std::vector<StateGate> gates_;  ///< one per output
};

}  // namespace sf
