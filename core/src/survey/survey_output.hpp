#pragma once
// outputs.survey as an Output: georeferenced samples and the track into the
// GeoPackage (a transaction per flush, about once a second), exported to GeoJSON
// and CSV when the run ends.

#include <filesystem>
#include <string>

#include "output/output.hpp"
#include "survey/survey_database.hpp"

namespace sf {

struct SurveyOutputConfig {
  std::string filter;  ///< whose states make the track and place the samples
  double max_wait_s = 5.0;
  double history_s = 30.0;  ///< states kept for lagged samples (≥ the longest lag)
  std::filesystem::path geopackage;
  bool overwrite = false;              ///< replace an existing file (else append to it)
  std::filesystem::path geojson, csv;  ///< exports written at the end; may be empty
  double track_rate_hz = 1.0;
};

class SurveyOutput : public Output {
 public:
  explicit SurveyOutput(SurveyOutputConfig config);
  ~SurveyOutput() override;
  void on_state(const FusedState& state) override;
  void on_sample(const GeoreferencedSample& sample) override { db_.add_sample(sample); }
  bool wants_samples() const override { return true; }
  void flush() override { db_.commit(); }
  std::string describe() const override { return "survey " + config_.geopackage.string(); }

 private:
  SurveyOutputConfig config_;
  SurveyDatabase db_;
  TimeNs next_track_ns_ = 0;
};

}  // namespace sf
