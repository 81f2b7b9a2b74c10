#include "survey/survey_output.hpp"

#include <spdlog/spdlog.h>

namespace sf {

SurveyOutput::SurveyOutput(SurveyOutputConfig config)
    : config_(std::move(config)), db_(config_.geopackage, config_.overwrite), track_rate_(config_.track_rate_hz) {}

SurveyOutput::~SurveyOutput() {
  try {
    if (!config_.geojson.empty() || !config_.csv.empty()) {
      db_.export_to(config_.geojson, config_.csv);
      spdlog::info("survey: {} samples in {}{}{}", db_.samples_written(), config_.geopackage.string(),
                   config_.geojson.empty() ? "" : ", " + config_.geojson.string(),
                   config_.csv.empty() ? "" : ", " + config_.csv.string());
    }
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
  }
}

void SurveyOutput::on_state(const FusedState& s) {
  if (s.filter != config_.filter || !track_rate_.admit(s.filter, s.t_ns) || !s.has(kPositionValid)) return;
  db_.add_track_point(s.t_ns, s.lat_deg, s.lon_deg);
}

}  // namespace sf
