#pragma once
// outputs.survey as an Output: georeferenced samples and the track into the
// GeoPackage (a transaction per flush, about once a second), exported to GeoJSON
// and CSV when the run ends.

#include <filesystem>
#include <string>

#include "config/survey_config.hpp"
#include "output/decimator.hpp"
#include "output/output.hpp"
#include "survey/survey_database.hpp"

namespace sf {

class SurveyOutput : public Output {
 public:
  explicit SurveyOutput(SurveyOutputConfig config);
  ~SurveyOutput() override;
  StateDemand state_demand() const override { return {true, config_.filter, config_.track_rate_hz}; }
  void on_state(const FusedState& state) override;
  void on_sample(const GeoreferencedSample& sample) override { db_.add_sample(sample); }
  bool wants_samples() const override { return true; }
  void flush() override { db_.commit(); }
  std::string describe() const override { return "survey " + config_.geopackage.string(); }

 private:
  SurveyOutputConfig config_;
  SurveyDatabase db_;
  Decimator track_rate_;  ///< the same rule as OutputSet's gate for state_demand()
};

}  // namespace sf
