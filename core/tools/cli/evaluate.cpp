#include "cli/evaluate.hpp"

#include <chrono>
#include <limits>
#include <thread>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "dataset/dataset_reader.hpp"
#include "evaluation/accuracy_table.hpp"
#include "evaluation/scoring_windows.hpp"
#include "fusion/filter_factory.hpp"
#include "fusion/pipeline.hpp"
#include "output/csv_state_output.hpp"
#include "smooth/smoothed_scoring.hpp"
#include "smooth/smoothed_states.hpp"

namespace sf {

namespace {

// The first vessel sensor whose plugin is one of `plugins`.
std::string first_sensor(const VesselConfig& v, std::initializer_list<const char*> plugins) {
  for (const auto& s : v.sensors)
    for (const char* p : plugins)
      if (s.plugin == p) return s.name;
  return "";
}

std::string health_line(const std::string& name, const FilterHealthReport& h) {
  std::string text = name + ":";
  for (const auto& a : h.aiding)
    text += fmt::format(" {} {} accepted/{} rejected (NIS/dof {:.2f}, noise ×{:.2f});", a.type, a.accepted, a.rejected,
                        a.mean_nis_per_dof, a.noise_scale);
  text += fmt::format(" {} resets", h.resets);
  if (h.resets > 0) text += " (last: " + h.last_reset_reason + ")";
  return text;
}

nlohmann::json health_json(const FilterHealthReport& h) {
  nlohmann::json aiding = nlohmann::json::array();
  for (const auto& a : h.aiding)
    aiding.push_back({{"type", a.type},
                      {"accepted", a.accepted},
                      {"rejected", a.rejected},
                      {"mean_nis_per_dof", a.mean_nis_per_dof},
                      {"noise_scale", a.noise_scale}});
  return {{"aiding", aiding}, {"resets", h.resets}, {"last_reset_reason", h.last_reset_reason}};
}

// The span scored (--window within the truth's).
TimeSpan scoring_span(const EvaluateOptions& options, TimeNs data_start_ns, TruthEvaluator& evaluator) {
  const TruthTrajectory& truth = evaluator.truth();
  TimeSpan scored{truth.first_ns(), truth.last_ns() + 1};
  if (options.window.empty()) return scored;
  const TimeSpan w = parse_window(options.window, data_start_ns);
  scored = {std::max(scored.begin_ns, w.begin_ns), std::min(scored.end_ns, w.end_ns)};
  if (scored.end_ns <= scored.begin_ns) throw std::invalid_argument("--window: no truth inside it");
  evaluator.set_window(scored);
  return scored;
}

// The GPS outages of --outages, handed to the evaluator; the feeder leaves the
// GPS stream's measurements inside them out.
std::vector<TimeSpan> make_outages(const EvaluateOptions& options, TimeNs data_start_ns, TimeSpan scored,
                                   TruthEvaluator& evaluator) {
  if (options.outages.empty()) return {};
  const auto outages = spread_outages(parse_outages(options.outages), scored);
  for (const auto& o : outages)
    spdlog::info("GPS outage {:.1f}–{:.1f} s", ns_to_seconds(o.begin_ns - data_start_ns),
                 ns_to_seconds(o.end_ns - data_start_ns));
  evaluator.set_outages(outages);
  return outages;
}

// Adds the filters under evaluation (all, or --filter's) to the pipeline.
void add_filters(const EvaluateOptions& options, const VesselConfig& vessel, PluginLoader& loader, Pipeline& pipeline) {
  for (const auto& f : vessel.filters) {
    if (!options.filter.empty() && f.name != options.filter) continue;
    pipeline.add_filter(make_filter_channel(loader, f, vessel.sensors, pipeline.state_handler()), f.inputs);
  }
  if (pipeline.filters().empty())
    throw std::runtime_error(options.vessel.string() + ": no filter " +
                             (options.filter.empty() ? std::string("at all") : "named '" + options.filter + "'"));
}

// Scores every filter at each truth time inside `scored`, once every measurement
// up to it has been fused, and none after the last measurement (that would score
// an extrapolation). The states a filter publishes are not scored: its
// prediction at each truth time is, the same instants for every filter.
class Scoring : public FusionConsumer {
 public:
  Scoring(TruthEvaluator& evaluator, TimeSpan scored, const Pipeline& pipeline,
          const std::filesystem::path& trajectory_dir)
      : evaluator_(evaluator), scored_(scored), pipeline_(pipeline) {
    for (const auto& f : pipeline.filters()) {
      scored_filters_.push_back(false);
      trajectories_.push_back(
          trajectory_dir.empty() ? nullptr : std::make_unique<CsvStateOutput>(trajectory_dir / (f->name() + ".csv")));
    }
  }

  void before_fusing(const Measurement& m) override {
    score_until([&](TimeNs t) { return t < m.header.t_valid_ns; });
    evaluator_.on_measurement(m);
    if (keep_fixes_ && m.get_if<GnssFix>() != nullptr) fixes_.push_back(m);
    last_t_ns_ = m.header.t_valid_ns;
  }
  void on_end_of_data() override {
    score_until([&](TimeNs t) { return t <= last_t_ns_; });
  }
  // Predictions are scored, not the states the filters publish: none is built.
  bool wants_state(std::string_view, TimeNs) const override { return false; }

  /// Keeps the GPS fixes fused, for scoring a smoothed pass afterwards.
  void keep_fixes() { keep_fixes_ = true; }
  const std::vector<Measurement>& fixes() const { return fixes_; }

  /// The filters that never gave a prediction inside the scored span.
  std::vector<std::string> never_aligned() const {
    std::vector<std::string> names;
    for (std::size_t f = 0; f < scored_filters_.size(); ++f)
      if (!scored_filters_[f]) names.push_back(pipeline_.filters()[f]->name());
    return names;
  }

 private:
  // Scores at each truth instant after the last one scored while `due` says so.
  template <typename Due>
  void score_until(Due due) {
    while (true) {
      if (!next_instant_) {
        if (truth_ended_) return;
        TruthTrajectory& truth = evaluator_.truth();
        next_instant_ = last_instant_ ? truth.sample_after(*last_instant_) : truth.first_ns();
        if (!next_instant_) {
          truth_ended_ = true;
          return;
        }
      }
      if (!due(*next_instant_)) return;
      last_instant_ = next_instant_;
      next_instant_.reset();
      score_at(*last_instant_);
    }
  }

  void score_at(TimeNs t) {
    if (!scored_.contains(t)) return;
    const auto& filters = pipeline_.filters();
    for (std::size_t f = 0; f < filters.size(); ++f) {
      std::optional<FusedState> s = filters[f]->predict(t);
      if (!s) continue;
      s->filter = filters[f]->name();
      scored_filters_[f] = true;
      evaluator_.on_state(*s);
      if (trajectories_[f]) trajectories_[f]->on_state(*s);
    }
  }

  TruthEvaluator& evaluator_;
  TimeSpan scored_;
  const Pipeline& pipeline_;
  std::vector<bool> scored_filters_;
  std::vector<std::unique_ptr<CsvStateOutput>> trajectories_;
  std::optional<TimeNs> next_instant_;  ///< the earliest truth instant not yet scored, once looked up
  std::optional<TimeNs> last_instant_;  ///< the latest scored
  bool truth_ended_ = false;
  TimeNs last_t_ns_ = std::numeric_limits<TimeNs>::min();
  bool keep_fixes_ = false;
  std::vector<Measurement> fixes_;
};

// The filters evaluate smooths: every GPS/INS filter under evaluation, each
// recording its forward pass into the scratch folder.
struct SmoothedFilter {
  std::string name;
  std::filesystem::path record;
  ins::SmootherStats stats;
  double seconds = 0;
};

std::vector<SmoothedFilter> request_smoothing(const EvaluateOptions& options, VesselConfig& vessel,
                                              const std::filesystem::path& folder) {
  std::vector<SmoothedFilter> smoothed;
  for (auto& f : vessel.filters) {
    if (!options.filter.empty() && f.name != options.filter) continue;
    if (request_smoothing_record(f, folder / f.name))
      smoothed.push_back({f.name, folder / f.name, {}, 0.0});
    else
      spdlog::warn("--smooth: filter {} ({}) has no smoother; only gps_ins_ekf filters are smoothed", f.name, f.plugin);
  }
  return smoothed;
}

// Smooths each recorded pass and scores it as "<filter>_smoothed" with an
// evaluator of its own, set up as the forward one was.
ErrorTable score_smoothed(const EvaluateOptions& options, const std::filesystem::path& truth,
                          const DatasetOptions& reading, TimeSpan scored, const std::vector<TimeSpan>& outages,
                          const std::vector<Measurement>& fixes, std::vector<SmoothedFilter>& smoothed) {
  ErrorTable rows;
  for (auto& f : smoothed) {
    TruthEvaluator evaluator(TruthTrajectory::open(truth), reading.mountings, /*max_rate_hz=*/0);
    if (!options.window.empty()) evaluator.set_window(scored);
    evaluator.set_outages(outages);
    const std::string name = f.name + "_smoothed";
    SmoothedScoring scoring(evaluator, scored, fixes, name,
                            options.trajectory_dir.empty() ? "" : options.trajectory_dir / (name + ".csv"));
    const auto start = std::chrono::steady_clock::now();
    f.stats = smooth_recorded_survey(f.record, [&](const FusedState& s) { scoring.on_state(s); });
    scoring.finish();
    f.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    spdlog::info(
        "{}: {} epochs in {} segments, {} samples smoothed in {:.2f} s; {} epochs fail the forward/backward "
        "check",
        name, f.stats.epochs, f.stats.segments, f.stats.samples, f.seconds, f.stats.disagreeing_epochs);
    if (f.stats.singular_priors > 0)
      spdlog::warn(
          "{}: {} epochs had a prior covariance that was not positive definite: the smoother's chain was cut "
          "there",
          name, f.stats.singular_priors);
    for (auto& [row, stats] : evaluator.filters()) rows.emplace(row, stats);
  }
  return rows;
}

// The dataset's measurements: the first, already taken, then the rest as the
// reader gives them, less the GPS stream's inside the outages.
struct DatasetFeed {
  DatasetReader& reader;
  Measurement first;
  std::string_view gps;
  std::vector<TimeSpan> outages;
  std::size_t removed = 0;

  bool removed_by_outage(const Measurement& m) {
    if (m.header.sensor != gps) return false;
    const bool in =
        std::any_of(outages.begin(), outages.end(), [&](const TimeSpan& o) { return o.contains(m.header.t_valid_ns); });
    removed += in ? 1 : 0;
    return in;
  }
};

// The dataset through the queue as one replay source, read by a feeder thread
// (held back by the queue's replay back-pressure) while this thread fuses.
void feed_and_fuse(DatasetFeed& feed, Pipeline& pipeline) {
  MeasurementQueue& queue = pipeline.queue();
  const SourceId source = queue.add_source("dataset", /*live=*/false);
  std::exception_ptr reading_failed;
  std::thread feeder([&] {
    try {
      // Handed over kChunk measurements at a time (within the queue's headroom
      // for a chunk): one back-pressure check and one lock per chunk rather
      // than per measurement, so fusion is rarely kept waiting on the lock.
      constexpr std::size_t kChunk = 256;
      std::vector<Measurement> chunk;
      chunk.reserve(kChunk);
      const auto hand_over = [&] {
        const bool open = queue.wait_for_space();
        if (open) queue.push_batch(source, chunk);
        chunk.clear();
        return open;
      };
      bool open = true;
      for (std::optional<Measurement> m = std::move(feed.first); m && open; m = feed.reader.next()) {
        if (feed.removed_by_outage(*m)) continue;
        chunk.push_back(std::move(*m));
        if (chunk.size() == kChunk) open = hand_over();
      }
      if (open && !chunk.empty()) hand_over();
    } catch (...) {
      reading_failed = std::current_exception();
    }
    queue.finish_source(source);
  });
  try {
    pipeline.fuse();
  } catch (...) {
    queue.close();
    feeder.join();
    throw;
  }
  feeder.join();
  if (reading_failed) std::rethrow_exception(reading_failed);
  if (const auto late = queue.stats().late; late > 0)
    throw std::logic_error(fmt::format("{} dataset measurements were out of time order", late));
}

std::string smoother_line(const SmoothedFilter& f) {
  return fmt::format("{}_smoothed: {} epochs, {} segments, {} of them failing the forward/backward check; {:.2f} s",
                     f.name, f.stats.epochs, f.stats.segments, f.stats.disagreeing_epochs, f.seconds);
}

void print_results(const EvaluateOptions& options, const TruthEvaluator& evaluator, const ErrorTable& smoothed_rows,
                   const std::vector<SmoothedFilter>& smoothed, const Pipeline& pipeline,
                   const std::vector<std::string>& never_aligned, std::FILE* out) {
  ErrorTable filters = evaluator.filters();
  filters.insert(smoothed_rows.begin(), smoothed_rows.end());
  if (options.json) {
    nlohmann::json rows = accuracy_json(filters, evaluator.sensors(), never_aligned);
    for (auto& row : rows) {
      for (const auto& f : pipeline.filters())
        if (row["filter"] == f->name()) row["health"] = health_json(f->health());
      for (const auto& f : smoothed)
        if (row["filter"] == f.name + "_smoothed")
          row["smoother"] = {{"epochs", f.stats.epochs},
                             {"segments", f.stats.segments},
                             {"disagreeing_epochs", f.stats.disagreeing_epochs},
                             {"seconds", f.seconds}};
    }
    fmt::print(out, "{}\n", rows.dump(2));
    return;
  }
  for (const auto& line : accuracy_table(filters, evaluator.sensors(), never_aligned)) fmt::print(out, "{}\n", line);
  for (const auto& f : pipeline.filters()) fmt::print(out, "{}\n", health_line(f->name(), f->health()));
  for (const auto& f : smoothed) fmt::print(out, "{}\n", smoother_line(f));
}

}  // namespace

DatasetMapping dataset_mapping_for(const VesselConfig& v, const std::vector<std::string>& overrides) {
  // Defaults by plugin: the GX2 gives the IMU and magnetometer streams, a GPS
  // plugin the fixes, the compass the headings.
  DatasetMapping m{first_sensor(v, {"microstrain_gx2"}), first_sensor(v, {"topcon_gps", "csv_gnss"}),
                   first_sensor(v, {"microstrain_gx2"}), first_sensor(v, {"nmea_compass"})};
  for (const auto& o : overrides) {
    const auto eq = o.find('=');
    const std::string stream = o.substr(0, eq), sensor = eq == std::string::npos ? "" : o.substr(eq + 1);
    std::string* slot = stream == "imu"       ? &m.imu
                        : stream == "gps"     ? &m.gps
                        : stream == "mag"     ? &m.mag
                        : stream == "heading" ? &m.heading
                                              : nullptr;
    const bool known = std::any_of(v.sensors.begin(), v.sensors.end(), [&](const auto& s) { return s.name == sensor; });
    if (slot == nullptr || !known)
      throw std::runtime_error("--map " + o + ": expected imu|gps|mag|heading=<a sensor of the vessel>");
    *slot = sensor;
  }
  return m;
}

int evaluate_dataset(const EvaluateOptions& options, std::FILE* out) {
  VesselConfig vessel = load_vessel_config(options.vessel, VesselUse::evaluate);
  std::optional<ScratchFolder> scratch;
  std::vector<SmoothedFilter> smoothed;
  if (options.smooth) {
    scratch.emplace();
    smoothed = request_smoothing(options, vessel, scratch->path());
  }
  const DatasetMapping mapping = dataset_mapping_for(vessel, options.maps);
  DatasetOptions reading;
  for (const auto& s : vessel.sensors) reading.mountings.emplace(s.name, s.mounting);
  reading.gps_velocity_sigma_mps = options.gps_velocity_sigma_mps;
  if (options.imu_stamp_at_start) reading.imu_stamp = DatasetOptions::ImuStamp::start;
  DatasetReader reader(options.dataset, mapping, reading);
  if (!reader.truth()) throw std::runtime_error(options.dataset.string() + ": no truth.csv to evaluate against");
  std::optional<Measurement> first = reader.next();
  if (!first) throw std::runtime_error(options.dataset.string() + ": no measurements");
  const TimeNs data_start_ns = first->header.t_valid_ns;

  // Every state handed in is scored: evaluate hands in one per truth row.
  TruthEvaluator evaluator(TruthTrajectory::open(*reader.truth()), reading.mountings, /*max_rate_hz=*/0);
  const TimeSpan scored = scoring_span(options, data_start_ns, evaluator);
  DatasetFeed feed{reader, std::move(*first), mapping.gps, make_outages(options, data_start_ns, scored, evaluator)};
  PluginLoader loader(plugin_search_path(vessel));
  Pipeline pipeline(MeasurementQueue::Options{});
  add_filters(options, vessel, loader, pipeline);
  Scoring scoring(evaluator, scored, pipeline, options.trajectory_dir);
  pipeline.add_consumer(scoring);
  if (!smoothed.empty()) scoring.keep_fixes();
  feed_and_fuse(feed, pipeline);
  spdlog::info("{}: {} IMU, {} GPS, {} magnetometer, {} heading rows (as sensors '{}', '{}', '{}', '{}')",
               options.dataset.string(), reader.imu_rows(), reader.gps_rows(), reader.mag_rows(), reader.heading_rows(),
               mapping.imu, mapping.gps, mapping.mag, mapping.heading);
  if (!feed.outages.empty())
    spdlog::info("{} GPS measurements removed in {} outages", feed.removed, feed.outages.size());

  const ErrorTable smoothed_rows =
      score_smoothed(options, *reader.truth(), reading, scored, feed.outages, scoring.fixes(), smoothed);
  const std::vector<std::string> never_aligned = scoring.never_aligned();
  print_results(options, evaluator, smoothed_rows, smoothed, pipeline, never_aligned, out);
  for (const auto& name : never_aligned) spdlog::error("filter {} never aligned: nothing of it was scored", name);
  return never_aligned.empty() ? 0 : kExitNeverAligned;
}

}  // namespace sf
