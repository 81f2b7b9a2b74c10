#pragma once
// outputs.survey as an Output: georeferenced samples and the track into the
// GeoPackage (a transaction per flush, about once a second), exported to GeoJSON
// and CSV when the run ends.
//
// A sample is durable only once its transaction commits, so every record since
// the last commit that held is also kept here. When the file cannot be written
// (a full disk, a removed USB stick) the transaction is given up, the file
// closed, and the records wait in memory (at most hold_records, the oldest given
// up and counted beyond) while the output retries, 1 s then up to every 30 s;
// once the file takes them they are written in one transaction, none twice.

#include <chrono>
#include <deque>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "config/survey_config.hpp"
#include "output/decimator.hpp"
#include "output/output.hpp"
#include "survey/survey_database.hpp"

namespace sf {

class SurveyOutput : public Output {
 public:
  /// Opens or creates the file: throws, naming it, when it cannot (at start-up).
  explicit SurveyOutput(SurveyOutputConfig config);
  ~SurveyOutput() override;
  StateDemand state_demand() const override { return {true, config_.filter, config_.track_rate_hz}; }
  void on_state(const FusedState& state) override;
  void on_sample(const GeoreferencedSample& sample) override;
  bool wants_samples() const override { return true; }
  void flush() override;
  OutputHealth health() const override;
  std::string describe() const override { return "survey " + config_.geopackage.string(); }

 private:
  struct TrackPoint {
    TimeNs t_ns;
    double lat_deg, lon_deg;
  };
  /// Reopens the file and writes every held record into it; false if it failed.
  bool reopen_and_write_held();
  /// Gives up the transaction and the file after `error`; retries later.
  void failed(const std::exception& error);

  SurveyOutputConfig config_;
  std::optional<SurveyDatabase> db_;             ///< empty while the file cannot be written
  std::deque<GeoreferencedSample> uncommitted_;  ///< since the last commit that held
  std::vector<TrackPoint> uncommitted_track_;    ///< the same, after the last committed point
  Decimator track_rate_;                         ///< the same rule as OutputSet's gate for state_demand()
  std::uint64_t lost_ = 0;
  bool failing_ = false;
  std::string last_error_;
  std::chrono::steady_clock::time_point retry_at_{};
  std::chrono::seconds retry_interval_{1};
};

}  // namespace sf
