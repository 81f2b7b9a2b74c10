#pragma once
// Scores a smoothed trajectory against the truth at the truth's own instants,
// as `seafuse evaluate` scores each forward filter's predictions: the same
// instants, the same window, and the same GPS fixes handed to the evaluator
// in time order, so that its outage bookkeeping matches the forward pass's.

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "evaluation/truth_evaluator.hpp"
#include "output/csv_state_output.hpp"

namespace sf {

class SmoothedScoring {
 public:
  /// `fixes`: the GPS measurements the forward pass fused, in time order;
  /// `name`: the row the smoothed states are scored under; `trajectory`: a CSV
  /// of the scored states (empty: none).
  SmoothedScoring(TruthEvaluator& evaluator, TimeSpan scored, const std::vector<Measurement>& fixes, std::string name,
                  const std::filesystem::path& trajectory);

  /// The smoothed states, in time order.
  void on_state(const FusedState& s);
  void finish();
  std::uint64_t scored() const { return scored_; }

 private:
  void hand_fixes_until(TimeNs t);

  TruthEvaluator& evaluator_;
  TimeSpan scored_span_;
  const std::vector<Measurement>& fixes_;
  std::size_t next_fix_ = 0;
  std::string name_;
  std::unique_ptr<CsvStateOutput> trajectory_;
  std::optional<FusedState> previous_;
  std::optional<TimeNs> next_instant_;
  bool truth_ended_ = false;
  std::uint64_t scored_ = 0;
};

}  // namespace sf
