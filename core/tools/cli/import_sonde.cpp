#include "cli/import_sonde.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <unordered_map>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "config/vessel_config.hpp"
#include "fusion/capture_replay.hpp"
#include "json/json_conversion.hpp"
#include "plugins/plugin_loader.hpp"
#include "report/survey_data.hpp"
#include "sf/config_error.hpp"
#include "survey/sample_georeferencer.hpp"
#include "survey/survey_database.hpp"

namespace sf {

namespace {

// A logged reading and a survey sample with the same values this close in time
// (after the clock offset) are the same reading.
constexpr TimeNs kSameReadingNs = kNsPerSecond;
constexpr double kTrackRateHz = 1.0;
constexpr std::size_t kSamplesPerCommit = 1000;
// States kept behind the newest: samples are handed over as soon as a state after
// them is read, so the two around any sample are always among the last few.
constexpr double kStateHistoryS = 60.0;

// The water-quality samples the pipeline releases, in time order.
class SampleCollector : public FusionConsumer {
 public:
  /// `sensor` names them once the replay's channel is gone: it must outlive them
  /// (the vessel configuration's name does).
  explicit SampleCollector(std::string_view sensor) : sensor_(sensor) {}
  void on_measurement(const Measurement& m) override {
    if (!m.get_if<WaterQualitySample>()) return;
    measurements.push_back(m);
    measurements.back().header.sensor = sensor_;
  }
  std::vector<Measurement> measurements;

 private:
  std::string_view sensor_;
};

const SensorConfig& find_sonde(const VesselConfig& vessel, const std::string& name) {
  const SensorConfig* found = nullptr;
  for (const auto& s : vessel.sensors) {
    if (!name.empty() ? s.name == name : s.plugin == "ysi_sonde") {
      if (found) throw std::runtime_error(vessel.file.string() + ": several ysi_sonde sensors: give --sensor");
      found = &s;
    }
  }
  if (!found)
    throw std::runtime_error(vessel.file.string() + ": " +
                             (name.empty() ? "no sensor uses plugin ysi_sonde" : "no sensor '" + name + "'"));
  if (found->plugin != "ysi_sonde")
    throw std::runtime_error("sensor '" + found->name + "' uses plugin " + found->plugin +
                             ": import-sonde reads YSI files through ysi_sonde");
  return *found;
}

// The sonde's params, read as a file: its own clock gives the time.
YAML::Node file_params(const SensorConfig& sonde, const ImportSondeOptions& options) {
  YAML::Node params =
      sonde.params.node && sonde.params.node.IsMap() ? YAML::Clone(sonde.params.node) : YAML::Node(YAML::NodeType::Map);
  params.remove("latency_ms");  // a live path's delay; the log is stamped by the sonde
  params.remove("address");     // SDI-12 only: the log is text either way
  params["format"] = "six_series";
  params["time_source"] = "sonde";
  if (options.utc_offset_h) params["utc_offset_h"] = *options.utc_offset_h;
  if (options.date_order) params["date_order"] = *options.date_order;
  return params;
}

std::vector<Measurement> read_sonde_log(const SensorConfig& sonde, const ImportSondeOptions& options,
                                        ImportSondeResult& result) {
  std::vector<std::filesystem::path> path = options.plugin_path;
  for (auto& dir : PluginLoader::default_search_path()) path.push_back(dir);
  PluginLoader loader(path);
  auto library = loader.load(sonde.plugin, PluginKind::sensor);
  SensorSetup setup{sonde.name, sonde.mounting,
                    YamlNode{file_params(sonde, options), sonde.params.file, sonde.params.path}};
  auto plugin = library->descriptor().make_sensor(setup);

  // Through run's path (SDK contract, time checks, queue): what the live sonde's
  // samples would have been.
  SampleCollector collector(sonde.name);
  const CaptureReplayResult replay = replay_capture(sonde.name, library, std::move(plugin), options.file, collector);
  result.parse_errors = replay.counters.parse_errors;
  result.measurements = collector.measurements.size();
  return std::move(collector.measurements);
}

std::vector<FusedState> read_states(const std::filesystem::path& file, std::string& filter) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error(file.string() + ": cannot open");
  std::vector<FusedState> states;
  std::string line;
  for (std::size_t number = 1; std::getline(in, line); ++number) {
    if (line.empty()) continue;
    try {
      const auto j = nlohmann::json::parse(line);
      const auto name = j.at("filter").get<std::string>();
      if (filter.empty()) filter = name;
      if (name == filter) states.push_back(fused_state_from_json(j));
    } catch (const std::exception& e) {
      throw std::runtime_error(file.string() + ":" + std::to_string(number) +
                               ": not a fused state as outputs.files writes them: " + e.what());
    }
  }
  if (states.empty()) throw std::runtime_error(file.string() + ": no state of filter '" + filter + "'");
  std::stable_sort(states.begin(), states.end(),
                   [](const FusedState& a, const FusedState& b) { return a.t_ns < b.t_ns; });
  return states;
}

TimedValues timed_values(const Measurement& m) {
  TimedValues v{m.header.t_valid_ns, {}};
  for (const auto& p : std::get<WaterQualitySample>(m.data).parameters)
    v.values[SurveyDatabase::column_name(p)] = p.value;
  return v;
}

std::vector<TimedValues> survey_samples(const std::filesystem::path& gpkg) {
  std::vector<TimedValues> out;
  if (!std::filesystem::exists(gpkg)) return out;
  for (const auto& s : read_survey(gpkg).samples)
    out.push_back({static_cast<TimeNs>(std::llround(s.t_s * 1e9)), s.values});
  return out;
}

double clock_offset_s(const ImportSondeOptions& options, const std::vector<Measurement>& logged,
                      const std::vector<TimedValues>& in_survey, ImportSondeResult& result) {
  if (options.clock_offset != "auto") {
    try {
      std::size_t used = 0;
      const double s = std::stod(options.clock_offset, &used);
      if (used == options.clock_offset.size() && std::isfinite(s)) return s;
    } catch (const std::exception&) {
    }
    throw std::runtime_error("--clock-offset: expected seconds or auto (got '" + options.clock_offset + "')");
  }
  std::vector<TimedValues> values;
  for (const auto& m : logged) values.push_back(timed_values(m));
  result.estimate = estimate_clock_offset(values, in_survey);
  if (!result.estimate)
    throw std::runtime_error("--clock-offset auto: no logged reading matches a sample in " + options.survey.string() +
                             " (it needs the survey's live samples of the same sonde)");
  return result.estimate->offset_s;
}

// Drops the logged readings the survey already holds (streamed live, or imported
// before): the same values within kSameReadingNs.
std::vector<Measurement> not_in_survey(std::vector<Measurement> logged, const std::vector<TimedValues>& in_survey,
                                       ImportSondeResult& result) {
  std::unordered_multimap<std::string, TimeNs> by_values;
  for (const auto& s : in_survey) by_values.emplace(values_key(s.values), s.t_ns);
  std::vector<Measurement> out;
  for (auto& m : logged) {
    const auto [begin, end] = by_values.equal_range(values_key(timed_values(m).values));
    const bool there = std::any_of(
        begin, end, [&](const auto& kv) { return std::abs(kv.second - m.header.t_valid_ns) <= kSameReadingNs; });
    if (there) {
      ++result.already_in_survey;
    } else {
      out.push_back(std::move(m));
    }
  }
  return out;
}

void tally(const GeoreferencedSample& g, ImportSondeResult& r, std::vector<double>& h95) {
  ++r.written;
  if (g.has(kSampleNoFix)) {
    ++r.no_fix;
    return;
  }
  h95.push_back(g.h95_m);
  if (g.has(kSampleExtrapolated)) {
    ++r.extrapolated;
  } else {
    ++r.placed;
  }
  if (g.has(kSampleStateGap)) ++r.state_gap;
}

// States and samples to the georeferencer in time order, as the runtime hands them
// over (each sample right after the first state at or past it); samples more than
// max_wait outside the recorded states have no position. `track(state)` gets one
// valid state per second, for the track.
void feed_in_time_order(const std::vector<FusedState>& states, const std::vector<Measurement>& logged,
                        const std::string& filter, TimeNs max_wait_ns, SampleGeoreferencer& georeferencer,
                        const std::function<void(const FusedState&)>& track) {
  const TimeNs first_ns = states.front().t_ns - max_wait_ns;
  const TimeNs last_ns = states.back().t_ns + max_wait_ns;
  const auto hand_over = [&](const Measurement& m) {
    const TimeNs t = m.header.t_valid_ns;
    if (t < first_ns || t > last_ns) {
      georeferencer.place_without_fix(m);
    } else {
      georeferencer.on_sample(m);
    }
  };
  std::size_t next = 0;
  TimeNs next_track_ns = std::numeric_limits<TimeNs>::min();
  for (const FusedState& s : states) {
    FusedState named = s;
    named.filter = filter;
    georeferencer.on_state(named);
    if (s.has(kPositionValid) && s.t_ns >= next_track_ns) {
      track(s);
      next_track_ns = s.t_ns + seconds_to_ns(1.0 / kTrackRateHz);
    }
    for (; next < logged.size() && logged[next].header.t_valid_ns <= s.t_ns; ++next) hand_over(logged[next]);
  }
  for (; next < logged.size(); ++next) hand_over(logged[next]);
}

}  // namespace

ImportSondeResult import_sonde(const ImportSondeOptions& options) {
  const VesselConfig vessel = load_vessel_config(options.vessel, VesselUse::evaluate);
  const SensorConfig& sonde = find_sonde(vessel, options.sensor);
  ImportSondeResult result;
  std::vector<Measurement> logged = read_sonde_log(sonde, options, result);

  std::string filter = options.filter;
  if (filter.empty() && vessel.survey) filter = vessel.survey->filter;
  const std::vector<FusedState> states = read_states(options.states, filter);
  result.states = states.size();

  const std::vector<TimedValues> in_survey = survey_samples(options.survey);
  result.clock_offset_s = clock_offset_s(options, logged, in_survey, result);
  for (auto& m : logged) m.header.t_valid_ns -= seconds_to_ns(result.clock_offset_s);
  std::stable_sort(logged.begin(), logged.end(), [](const Measurement& a, const Measurement& b) {
    return a.header.t_valid_ns < b.header.t_valid_ns;
  });
  logged = not_in_survey(std::move(logged), in_survey, result);

  const bool new_survey = !std::filesystem::exists(options.survey);
  SurveyDatabase db(options.survey, false);
  std::vector<double> h95;
  const std::string log_name = sonde.name + "_log";
  const Eigen::Vector3d arm = sonde.mounting.lever_arm_b_m;
  SampleGeoreferencer georeferencer(
      filter, options.max_wait_s, kStateHistoryS, [arm](std::string_view) { return arm; },
      {},  // no filter to predict with: the last state
      [&](const GeoreferencedSample& g) {
        GeoreferencedSample named = g;
        named.sensor = log_name;
        db.add_sample(named);
        tally(named, result, h95);
        if (result.written % kSamplesPerCommit == 0) db.commit();
      });

  feed_in_time_order(states, logged, filter, seconds_to_ns(options.max_wait_s), georeferencer,
                     [&](const FusedState& s) {
                       if (new_survey) db.add_track_point(s.t_ns, s.lat_deg, s.lon_deg);
                     });
  georeferencer.flush();
  db.commit();

  if (!h95.empty()) {
    std::sort(h95.begin(), h95.end());
    result.median_h95_m = h95[h95.size() / 2];
    result.max_h95_m = h95.back();
  }
  return result;
}

int print_import_sonde(const ImportSondeResult& r, std::FILE* out) {
  fmt::print(out, "read: {} samples ({} lines rejected), {} states\n", r.measurements, r.parse_errors, r.states);
  if (r.estimate) {
    fmt::print(out, "clock offset: {:+.3f} s, estimated from {} readings also in the survey (spread {:.3f} s)\n",
               r.clock_offset_s, r.estimate->votes, r.estimate->spread_s);
  } else {
    fmt::print(out, "clock offset: {:+.3f} s, as given\n", r.clock_offset_s);
  }
  fmt::print(out,
             "written: {} samples ({} between states, {} extrapolated, {} across a state gap, {} without a "
             "fix); {} already in the survey\n",
             r.written, r.placed, r.extrapolated, r.state_gap, r.no_fix, r.already_in_survey);
  if (r.written > r.no_fix) fmt::print(out, "h95: median {:.3f} m, max {:.3f} m\n", r.median_h95_m, r.max_h95_m);
  return r.written > 0 || r.already_in_survey > 0 ? 0 : 1;
}

}  // namespace sf
