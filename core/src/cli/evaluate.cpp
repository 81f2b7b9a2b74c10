#include "cli/evaluate.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "dataset/dataset_reader.hpp"
#include "evaluation/accuracy_table.hpp"
#include "evaluation/scoring_windows.hpp"
#include "output/csv_state_output.hpp"
#include "runtime/filter_factory.hpp"

namespace sf {

namespace {

// The first vessel sensor whose plugin is one of `plugins`.
std::string first_sensor(const VesselConfig& v, std::initializer_list<const char*> plugins) {
  for (const auto& s : v.sensors)
    for (const char* p : plugins)
      if (s.plugin == p) return s.name;
  return "";
}

DatasetMapping mapping_for(const VesselConfig& v, const std::vector<std::string>& overrides) {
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

// The GPS stream's measurements inside the outages are taken out.
std::size_t remove_gps(std::vector<Measurement>& data, const std::string& gps, const std::vector<TimeSpan>& outages) {
  const auto before = data.size();
  std::erase_if(data, [&](const Measurement& m) {
    if (m.header.sensor != gps) return false;
    return std::any_of(outages.begin(), outages.end(),
                       [&](const TimeSpan& o) { return o.contains(m.header.t_valid_ns); });
  });
  return before - data.size();
}

// One filter under evaluation: its channel, the sensors it reads, and what it scored.
struct Candidate {
  std::unique_ptr<FilterChannel> channel;
  std::vector<std::string> inputs;
  std::unique_ptr<CsvStateOutput> trajectory;
  bool scored = false;

  bool reads(std::string_view sensor) const { return std::find(inputs.begin(), inputs.end(), sensor) != inputs.end(); }
};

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

// The span scored (--window within the truth's), and the GPS outages of
// --outages taken out of the data and handed to the evaluator.
TimeSpan scoring_span(const EvaluateOptions& options, TimeNs data_start_ns, TruthEvaluator& evaluator) {
  const std::vector<TruthSample>& truth = evaluator.truth().samples();
  TimeSpan scored{truth.front().t_ns, truth.back().t_ns + 1};
  if (options.window.empty()) return scored;
  const TimeSpan w = parse_window(options.window, data_start_ns);
  scored = {std::max(scored.begin_ns, w.begin_ns), std::min(scored.end_ns, w.end_ns)};
  if (scored.end_ns <= scored.begin_ns) throw std::invalid_argument("--window: no truth inside it");
  evaluator.set_window(scored);
  return scored;
}

void make_outages(const EvaluateOptions& options, const std::string& gps, TimeSpan scored, Dataset& data,
                  TruthEvaluator& evaluator) {
  if (options.outages.empty()) return;
  const TimeNs start = data.measurements.front().header.t_valid_ns;
  const auto outages = spread_outages(parse_outages(options.outages), scored);
  const std::size_t removed = remove_gps(data.measurements, gps, outages);
  for (const auto& o : outages)
    spdlog::info("GPS outage {:.1f}–{:.1f} s", ns_to_seconds(o.begin_ns - start), ns_to_seconds(o.end_ns - start));
  spdlog::info("{} GPS measurements removed in {} outages", removed, outages.size());
  evaluator.set_outages(outages);
}

std::vector<Candidate> make_candidates(const EvaluateOptions& options, const VesselConfig& vessel,
                                       PluginLoader& loader) {
  std::vector<Candidate> candidates;
  for (const auto& f : vessel.filters) {
    if (!options.filter.empty() && f.name != options.filter) continue;
    Candidate c;
    // The states a filter publishes are not scored: its prediction at each
    // truth time is, the same instants for every filter.
    c.channel = make_filter_channel(loader, f, vessel.sensors, [](const FusedState&) {});
    c.inputs = f.inputs;
    if (!options.trajectory_dir.empty())
      c.trajectory = std::make_unique<CsvStateOutput>(options.trajectory_dir / (f.name + ".csv"));
    candidates.push_back(std::move(c));
  }
  if (candidates.empty())
    throw std::runtime_error(options.vessel.string() + ": no filter " +
                             (options.filter.empty() ? std::string("at all") : "named '" + options.filter + "'"));
  return candidates;
}

// Feeds the data in time order; each truth time inside `scored` is scored once
// every measurement up to it has been fused, and none after the last
// measurement (that would score an extrapolation).
void run_and_score(const Dataset& data, TimeSpan scored, std::vector<Candidate>& candidates,
                   TruthEvaluator& evaluator) {
  const auto score_at = [&](TimeNs t) {
    if (!scored.contains(t)) return;
    for (Candidate& c : candidates) {
      std::optional<FusedState> s = c.channel->predict(t);
      if (!s) continue;
      s->filter = c.channel->name();
      c.scored = true;
      evaluator.on_state(*s);
      if (c.trajectory) c.trajectory->on_state(*s);
    }
  };
  const std::vector<TruthSample>& truth = evaluator.truth().samples();
  std::size_t next = 0;
  for (const Measurement& m : data.measurements) {
    while (next < truth.size() && truth[next].t_ns < m.header.t_valid_ns) score_at(truth[next++].t_ns);
    evaluator.on_measurement(m);
    for (Candidate& c : candidates)
      if (c.reads(m.header.sensor)) c.channel->process(m);
  }
  while (next < truth.size() && truth[next].t_ns <= data.measurements.back().header.t_valid_ns)
    score_at(truth[next++].t_ns);
  for (Candidate& c : candidates) c.channel->finish();
}

void print_results(const EvaluateOptions& options, const TruthEvaluator& evaluator,
                   const std::vector<Candidate>& candidates, const std::vector<std::string>& never_aligned,
                   std::FILE* out) {
  if (options.json) {
    nlohmann::json rows = accuracy_json(evaluator.filters(), evaluator.sensors(), never_aligned);
    for (auto& row : rows)
      for (const Candidate& c : candidates)
        if (row["filter"] == c.channel->name()) row["health"] = health_json(c.channel->health());
    fmt::print(out, "{}\n", rows.dump(2));
    return;
  }
  for (const auto& line : accuracy_table(evaluator.filters(), evaluator.sensors(), never_aligned))
    fmt::print(out, "{}\n", line);
  for (const Candidate& c : candidates) fmt::print(out, "{}\n", health_line(c.channel->name(), c.channel->health()));
}

}  // namespace

int evaluate_dataset(const EvaluateOptions& options, std::FILE* out) {
  const VesselConfig vessel = load_vessel_config(options.vessel, VesselUse::evaluate);
  const DatasetMapping mapping = mapping_for(vessel, options.maps);
  DatasetOptions reading;
  for (const auto& s : vessel.sensors) reading.mountings.emplace(s.name, s.mounting);
  reading.gps_velocity_sigma_mps = options.gps_velocity_sigma_mps;
  if (options.imu_stamp_at_start) reading.imu_stamp = DatasetOptions::ImuStamp::start;
  Dataset data = load_dataset(options.dataset, mapping, reading);
  if (!data.truth) throw std::runtime_error(options.dataset.string() + ": no truth.csv to evaluate against");
  if (data.measurements.empty()) throw std::runtime_error(options.dataset.string() + ": no measurements");
  spdlog::info("{}: {} IMU, {} GPS, {} magnetometer, {} heading rows (as sensors '{}', '{}', '{}', '{}')",
               options.dataset.string(), data.imu_rows, data.gps_rows, data.mag_rows, data.heading_rows, mapping.imu,
               mapping.gps, mapping.mag, mapping.heading);

  // Every state handed in is scored: evaluate hands in one per truth row.
  TruthEvaluator evaluator(TruthTrajectory::load(*data.truth), reading.mountings, /*max_rate_hz=*/0);
  const TimeSpan scored = scoring_span(options, data.measurements.front().header.t_valid_ns, evaluator);
  make_outages(options, mapping.gps, scored, data, evaluator);
  PluginLoader loader(plugin_search_path(vessel));
  std::vector<Candidate> candidates = make_candidates(options, vessel, loader);
  run_and_score(data, scored, candidates, evaluator);

  std::vector<std::string> never_aligned;
  for (const Candidate& c : candidates)
    if (!c.scored) never_aligned.push_back(c.channel->name());
  print_results(options, evaluator, candidates, never_aligned, out);
  for (const auto& name : never_aligned) spdlog::error("filter {} never aligned: nothing of it was scored", name);
  return never_aligned.empty() ? 0 : kExitNeverAligned;
}

}  // namespace sf
