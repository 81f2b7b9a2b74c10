#include "survey/survey_placement.hpp"

namespace sf {

SurveyPlacement::SurveyPlacement(FilterChannel& filter, double max_wait_s, double history_s,
                                 std::map<std::string, Eigen::Vector3d, std::less<>> lever_arms,
                                 SampleGeoreferencer::Sink sink)
    : filter_(filter.name()),
      sink_(std::move(sink)),
      georeferencer_(
          filter.name(), max_wait_s, history_s,
          [arms = std::move(lever_arms)](std::string_view sensor) {
            auto it = arms.find(sensor);
            return it == arms.end() ? Eigen::Vector3d::Zero() : it->second;
          },
          [&filter](TimeNs t) { return filter.predict(t); }, [this](const GeoreferencedSample& g) { placed(g); }) {}

void SurveyPlacement::on_measurement(const Measurement& m) {
  georeferencer_.on_sample(m);
  georeferencer_.on_time(m.header.t_valid_ns);
}

void SurveyPlacement::placed(const GeoreferencedSample& g) {
  PlacementCounts& count = counts_[static_cast<std::size_t>(g.record)];
  ++count.placed;
  if (g.has(kSampleNoFix)) ++count.no_fix;
  if (g.has(kSampleExtrapolated)) ++count.extrapolated;
  if (g.has(kSampleDeadReckoning)) ++count.dead_reckoning;
  sink_(g);
}

}  // namespace sf
