#include "smooth/smooth_survey.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "cli/recordings.hpp"
#include "config/vessel_config.hpp"
#include "output/csv_state_output.hpp"
#include "run/runtime.hpp"
#include "sf/geodesy.hpp"
#include "smooth/smoothed_states.hpp"
#include "survey/sample_georeferencer.hpp"
#include "survey/survey_database.hpp"

namespace sf {

namespace {

// The filter to smooth: the one asked for, else the one that places the
// survey's samples, else the first GPS/INS filter.
const FilterConfig& chosen_filter(const VesselConfig& v, const std::string& asked) {
  std::string name = asked;
  if (name.empty() && v.survey) name = v.survey->filter;
  for (const auto& f : v.filters) {
    if (!name.empty() && f.name != name) continue;
    if (f.plugin == "gps_ins_ekf") return f;
    if (!name.empty())
      throw std::runtime_error(v.file.string() + ": filter " + name + " is a " + f.plugin +
                               " filter; only gps_ins_ekf filters are smoothed");
  }
  throw std::runtime_error(v.file.string() + ": " +
                           (name.empty() ? std::string("no gps_ins_ekf filter to smooth") : "no filter named " + name));
}

// The vessel as the forward pass runs it: its recordings as fast as they can
// be read, the one filter keeping its record, nothing published or written.
VesselConfig forward_pass_config(const VesselConfig& v, const FilterConfig& filter,
                                 const std::filesystem::path& record) {
  VesselConfig pass =
      recordings_pass(v, "give the record its filter kept during the survey (--record; docs/smoothing.md)");
  pass.filters = {filter};
  request_smoothing_record(pass.filters.front(), record);
  return pass;
}

// What the survey database is given: the smoothed track, and each
// water-quality sample and sounding placed again, in one pass over the
// smoothed states.
class SurveyReplacement {
 public:
  SurveyReplacement(const VesselConfig& v, const std::string& name)
      : db_(v.survey->geopackage, false, {"track_smoothed", name, true}),
        track_interval_ns_(seconds_to_ns(1.0 / v.survey->track_rate_hz)),
        georeferencer_(
            name, v.survey->max_wait_s, v.survey->history_s,
            [&v](std::string_view sensor) {
              for (const auto& s : v.sensors)
                if (s.name == sensor) return s.mounting.lever_arm_b_m;
              return Eigen::Vector3d::Zero().eval();
            },
            nullptr, [this](const GeoreferencedSample& g) { placed(g); }) {
    for (const SurveyRecord record : {SurveyRecord::water_quality, SurveyRecord::sounding})
      for (SurveyRow& row : db_.rows(record)) rows_.push_back({record, std::move(row)});
    std::stable_sort(rows_.begin(), rows_.end(), [](const Row& a, const Row& b) { return a.row.t_ns < b.row.t_ns; });
  }

  void on_state(const FusedState& s) {
    while (next_row_ < rows_.size() && rows_[next_row_].row.t_ns <= s.t_ns)
      georeferencer_.on_sample(row_measurement(rows_[next_row_++]));
    georeferencer_.on_state(s);
    georeferencer_.on_time(s.t_ns);
    if (!last_track_ns_ || s.t_ns - *last_track_ns_ >= track_interval_ns_) {
      db_.add_track_point(s.t_ns, s.lat_deg, s.lon_deg);
      last_track_ns_ = s.t_ns;
      if (++track_points_ % 600 == 0) db_.commit();
    }
  }
  void finish() {
    while (next_row_ < rows_.size()) georeferencer_.on_sample(row_measurement(rows_[next_row_++]));
    georeferencer_.flush();
    db_.commit();
  }

  struct Counts {
    std::size_t rows = 0, placed = 0, no_fix = 0;
  };
  const Counts& counts(SurveyRecord record) const { return counts_[record == SurveyRecord::sounding ? 1 : 0]; }

 private:
  struct Row {
    SurveyRecord record;
    SurveyRow row;
  };
  // The row as the georeferencer takes it: what matters to where it was
  // taken (its time and sensor; a sounding's depth along the beam and draft,
  // which place the bottom it sounded; a sample's depth, which its IHO order
  // grows with). Its seq carries the row's fid.
  Measurement row_measurement(const Row& r) {
    Measurement m;
    m.header.sensor = r.row.sensor;
    m.header.t_valid_ns = m.header.t_receive_ns = r.row.t_ns;
    m.header.seq = static_cast<std::uint64_t>(r.row.fid);
    if (r.record == SurveyRecord::sounding) {
      DepthSounding d{r.row.depth_below_transducer_m, r.row.sounder_sigma_m, std::nullopt};
      if (!std::isnan(r.row.draft_m)) d.draft_m = r.row.draft_m;
      m.data = d;
    } else {
      WaterQualitySample w;
      if (!std::isnan(r.row.depth_m)) w.parameters.push_back({"depth", "m", r.row.depth_m});
      m.data = std::move(w);
    }
    ++counts_[r.record == SurveyRecord::sounding ? 1 : 0].rows;
    return m;
  }
  void placed(const GeoreferencedSample& g) {
    db_.set_second_placement(g.record, static_cast<std::int64_t>(g.seq), g, "smoothed_");
    Counts& c = counts_[g.record == SurveyRecord::sounding ? 1 : 0];
    ++c.placed;
    c.no_fix += g.has(kSampleNoFix) ? 1 : 0;
  }

  SurveyDatabase db_;
  std::vector<Row> rows_;
  std::size_t next_row_ = 0;
  TimeNs track_interval_ns_;
  std::optional<TimeNs> last_track_ns_;
  std::size_t track_points_ = 0;
  SampleGeoreferencer georeferencer_;
  Counts counts_[2];
};

}  // namespace

int smooth_survey(const SmoothOptions& options, std::FILE* out) {
  const VesselConfig vessel = load_vessel_config(options.vessel, VesselUse::run);
  const FilterConfig filter = chosen_filter(vessel, options.filter);
  const std::string name = filter.name + "_smoothed";
  const auto start = std::chrono::steady_clock::now();
  const auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };

  std::optional<ScratchFolder> scratch;
  std::filesystem::path record = options.record;
  if (record.empty()) {
    scratch.emplace(options.scratch);
    record = scratch->path() / "record";
    Runtime forward(forward_pass_config(vessel, filter, record));
    const RunSummary summary = forward.run(/*handle_signals=*/true);
    spdlog::info("forward pass: {} measurements in {:.1f} s", summary.measurements_in, summary.wall_s);
  }
  const double forward_s = elapsed();

  const std::filesystem::path csv = options.out_dir / (name + ".csv");
  CsvStateOutput trajectory(csv);
  std::optional<SurveyReplacement> survey;
  if (vessel.survey && std::filesystem::exists(vessel.survey->geopackage)) survey.emplace(vessel, name);
  const TimeNs min_spacing_ns = options.rate_hz > 0 ? seconds_to_ns(1.0 / options.rate_hz) : 0;
  std::optional<TimeNs> last_written_ns;
  std::uint64_t written = 0;
  const ins::SmootherStats stats = smooth_recorded_survey(record, [&](FusedState s) {
    s.filter = name;
    if (survey) survey->on_state(s);
    if (last_written_ns && s.t_ns - *last_written_ns < min_spacing_ns) return;
    trajectory.on_state(s);
    last_written_ns = s.t_ns;
    ++written;
  });
  if (survey) survey->finish();
  trajectory.flush();

  const auto record_bytes =
      std::filesystem::file_size(ins::epochs_path(record)) + std::filesystem::file_size(ins::samples_path(record));
  fmt::print(out, "{}: {} epochs in {} segment(s), {} of them failing the forward/backward check; record {:.1f} MB\n",
             name, stats.epochs, stats.segments, stats.disagreeing_epochs, static_cast<double>(record_bytes) / 1e6);
  fmt::print(out, "{}: {} smoothed states of {} written to {}\n", name, written, stats.samples, csv.string());
  if (survey) {
    const auto& samples = survey->counts(SurveyRecord::water_quality);
    const auto& soundings = survey->counts(SurveyRecord::sounding);
    fmt::print(out,
               "{}: {} of {} water-quality samples placed again (columns smoothed_*, {} without a fix), track in "
               "layer track_smoothed\n",
               vessel.survey->geopackage.string(), samples.placed, samples.rows, samples.no_fix);
    if (soundings.rows > 0)
      fmt::print(out, "{}: {} of {} soundings placed again ({} without a fix)\n", vessel.survey->geopackage.string(),
                 soundings.placed, soundings.rows, soundings.no_fix);
  } else
    fmt::print(out, "no survey database to place samples in (outputs.survey.geopackage{})\n",
               vessel.survey ? " does not exist yet: run the survey first" : " is not set");
  fmt::print(out, "forward pass {:.2f} s, smoothing {:.2f} s\n", forward_s, elapsed() - forward_s);
  if (stats.singular_priors > 0)
    spdlog::warn("{} epochs had a prior covariance that was not positive definite: the chain was cut there",
                 stats.singular_priors);
  return stats.samples > 0 ? 0 : 3;
}

}  // namespace sf
