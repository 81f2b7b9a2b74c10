#pragma once
// The truth evaluator as a consumer of the pipeline (outputs.truth in a vessel
// file): every state and raw fix is scored against the truth trajectory.

#include "evaluation/truth_evaluator.hpp"
#include "fusion/pipeline.hpp"

namespace sf {

class TruthTap : public FusionConsumer {
 public:
  explicit TruthTap(TruthEvaluator& evaluator) : evaluator_(evaluator) {}
  void on_state(const FusedState& state) override { evaluator_.on_state(state); }
  bool wants_state(std::string_view filter, TimeNs t_ns) const override { return evaluator_.wants_state(filter, t_ns); }
  void on_measurement(const Measurement& m) override { evaluator_.on_measurement(m); }

 private:
  TruthEvaluator& evaluator_;
};

}  // namespace sf
