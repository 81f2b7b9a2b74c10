#include "survey/survey_output.hpp"

#include <algorithm>

#include <spdlog/spdlog.h>

namespace sf {

namespace {
constexpr std::chrono::seconds kLongestRetryInterval{30};
}

SurveyOutput::SurveyOutput(SurveyOutputConfig config) : config_(std::move(config)), track_rate_(config_.track_rate_hz) {
  db_.emplace(config_.geopackage, config_.overwrite);
}

SurveyOutput::~SurveyOutput() {
  if (!db_ && !reopen_and_write_held())
    spdlog::error("{}: {} records could not be written at exit ({})", describe(), uncommitted_.size(), last_error_);
  if (!db_) return;
  try {
    db_->commit();
    if (!config_.geojson.empty() || !config_.csv.empty()) {
      db_->export_to(config_.geojson, config_.csv);
      spdlog::info("survey: {} samples in {}{}{}", db_->samples_written(), config_.geopackage.string(),
                   config_.geojson.empty() ? "" : ", " + config_.geojson.string(),
                   config_.csv.empty() ? "" : ", " + config_.csv.string());
    }
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
  }
}

void SurveyOutput::on_state(const FusedState& s) {
  if (s.filter != config_.filter || !track_rate_.admit(s.filter, s.t_ns) || !s.has(kPositionValid)) return;
  uncommitted_track_.push_back({s.t_ns, s.lat_deg, s.lon_deg});
  if (uncommitted_track_.size() > static_cast<std::size_t>(config_.hold_records))
    uncommitted_track_.erase(uncommitted_track_.begin());
  if (db_) db_->add_track_point(s.t_ns, s.lat_deg, s.lon_deg);
}

void SurveyOutput::on_sample(const GeoreferencedSample& sample) {
  uncommitted_.push_back(sample);
  if (uncommitted_.size() > static_cast<std::size_t>(config_.hold_records)) {
    uncommitted_.pop_front();
    if (lost_++ % 1000 == 0)
      spdlog::error("{}: more than {} records waiting for the file: the oldest given up ({} so far)", describe(),
                    config_.hold_records, lost_);
  }
  if (!db_) return;
  try {
    db_->add_sample(sample);
  } catch (const std::exception& e) {
    failed(e);
  }
}

void SurveyOutput::flush() {
  if (!db_) {
    if (std::chrono::steady_clock::now() < retry_at_ || !reopen_and_write_held()) return;
    spdlog::info("{}: writing again: {} held records written", describe(), uncommitted_.size());
  } else {
    try {
      db_->commit();
    } catch (const std::exception& e) {
      failed(e);
      return;
    }
  }
  uncommitted_.clear();
  if (uncommitted_track_.size() > 1) uncommitted_track_.erase(uncommitted_track_.begin(), uncommitted_track_.end() - 1);
  retry_interval_ = std::chrono::seconds(1);
  failing_ = false;
}

bool SurveyOutput::reopen_and_write_held() {
  try {
    db_.emplace(config_.geopackage, false);
    for (const auto& sample : uncommitted_) db_->add_sample(sample);
    for (const auto& p : uncommitted_track_) db_->add_track_point(p.t_ns, p.lat_deg, p.lon_deg);
    db_->commit();
    return true;
  } catch (const std::exception& e) {
    failed(e);
    return false;
  }
}

void SurveyOutput::failed(const std::exception& error) {
  last_error_ = error.what();
  if (db_) {
    try {
      db_->rollback();
    } catch (...) {
      // The file is closed next; what it held stays held here.
    }
    db_.reset();
  }
  if (!failing_)
    spdlog::error("{}; holding the records in memory (up to {}) and retrying", last_error_, config_.hold_records);
  failing_ = true;
  retry_at_ = std::chrono::steady_clock::now() + retry_interval_;
  retry_interval_ = std::min(retry_interval_ * 2, kLongestRetryInterval);
}

OutputHealth SurveyOutput::health() const {
  return {db_ ? "ok" : "failing", uncommitted_.size(), lost_, db_ ? "" : last_error_};
}

}  // namespace sf
