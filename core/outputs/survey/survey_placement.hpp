#pragma once
// The survey georeferencer as a consumer of the pipeline: every survey record is
// placed on the chosen filter's states and handed on, and the placements are
// counted per kind of record for the run's summary.

#include <functional>
#include <map>
#include <string>

#include "fusion/pipeline.hpp"
#include "survey/sample_georeferencer.hpp"

namespace sf {

struct PlacementCounts {
  std::uint64_t placed = 0, no_fix = 0, extrapolated = 0, dead_reckoning = 0;
};

class SurveyPlacement : public FusionConsumer {
 public:
  /// `filter` places the records (its predictions fill in past the last state);
  /// `lever_arms` by sensor name (a sensor not in it sits at the reference point).
  SurveyPlacement(FilterChannel& filter, double max_wait_s, double history_s,
                  std::map<std::string, Eigen::Vector3d, std::less<>> lever_arms, SampleGeoreferencer::Sink sink);

  void on_state(const FusedState& state) override { georeferencer_.on_state(state); }
  /// Every state of the placing filter: samples are interpolated between them.
  bool wants_state(std::string_view filter, TimeNs) const override { return filter == filter_; }
  void on_measurement(const Measurement& m) override;
  void on_finished() override { georeferencer_.flush(); }

  const PlacementCounts& counts(SurveyRecord record) const { return counts_[static_cast<std::size_t>(record)]; }

 private:
  void placed(const GeoreferencedSample& sample);

  std::string filter_;
  SampleGeoreferencer::Sink sink_;
  PlacementCounts counts_[3];  // by SurveyRecord
  SampleGeoreferencer georeferencer_;
};

}  // namespace sf
