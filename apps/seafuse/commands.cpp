#include "commands.hpp"

#include <cstdio>
#include <memory>

#include <spdlog/spdlog.h>

#include "calibrate/imu_calibration.hpp"
#include "calibrate/timing_calibration.hpp"
#include "cli/decode.hpp"
#include "cli/evaluate.hpp"
#include "cli/import_sonde.hpp"
#include "cli/imu_capture.hpp"
#include "cli/logging.hpp"
#include "cli/timing_recordings.hpp"
#include "config/vessel_config.hpp"
#include "report/survey_report.hpp"
#include "run/runtime.hpp"
#include "sf/time.hpp"
#include "sim/survey_simulator.hpp"
#include "smooth/smooth_survey.hpp"

namespace seafuse_app {

Command add_run(CLI::App& app, std::string& log_level) {
  auto* cmd = app.add_subcommand("run", "Run the runtime on a vessel file");
  auto file = std::make_shared<std::string>();
  cmd->add_option("vessel", *file, "Vessel YAML file")->required()->check(CLI::ExistingFile);
  cmd->add_option("--log-level", log_level, "debug, info, warn or error (default: the file's log.level)")
      ->check(log_levels());
  return {cmd, [file, &log_level] {
            sf::VesselConfig config = sf::load_vessel_config(*file);
            sf::setup_logging(log_level.empty() ? config.log_level : log_level);
            spdlog::info("seafuse {} — vessel '{}' from {}", SEAFUSE_VERSION, config.vessel, *file);
            sf::Runtime runtime(std::move(config));
            sf::log_summary(runtime.run(/*handle_signals=*/true));
            return 0;
          }};
}

namespace {

// What `sim` reads from the command line before it becomes a SurveyConfig.
struct SimArgs {
  std::string dir, start = "2026-06-15T09:00:00Z";
  sf::sim::SurveyConfig config;
  std::vector<double> outage, jump;
  double faulty_imu_ramp = 0, faulty_imu_start = -1;
  double imu_offset_ms = 0, gps_velocity_lag_ms = 0, compass_lag_ms = 0;
  bool at_rest = false;

  void apply() {
    sf::sim::ScenarioConfig& sc = config.scenario;
    if (at_rest) {
      // Moored in still water for the whole recording: an IMU calibration's input.
      sc.path.still_s = sc.path.duration_s + 1;
      sc.waves.roll_amplitude_deg = sc.waves.pitch_amplitude_deg = sc.waves.heave_amplitude_m = 0;
    }
    auto t = sf::parse_iso8601(start);
    if (!t) throw CLI::ValidationError("--start", "expected YYYY-MM-DDThh:mm:ssZ");
    sc.start_ns = *t;
    sc.timing.imu_stamp_offset_s = imu_offset_ms * 1e-3;
    sc.timing.gps_velocity_lag_s = gps_velocity_lag_ms * 1e-3;
    sc.timing.compass_lag_s = compass_lag_ms * 1e-3;
    if (outage.size() == 2) {
      sc.gps_outage_start_s = outage[0];
      sc.gps_outage_s = outage[1];
    }
    if (jump.size() == 3) {
      sc.gps_jump_start_s = jump[0];
      sc.gps_jump_s = jump[1];
      sc.gps_jump_east_m = jump[2];
    }
    if (faulty_imu_start >= 0) {
      sc.second_imu = true;
      sc.faulty_imu_start_s = faulty_imu_start;
      sc.faulty_imu_gyro_ramp_dps_per_s = faulty_imu_ramp;
    }
  }
};

}  // namespace

Command add_sim(CLI::App& app) {
  auto* cmd = app.add_subcommand("sim", "Write a deterministic synthetic survey (recordings + truth)");
  auto a = std::make_shared<SimArgs>();
  sf::sim::ScenarioConfig& sc = a->config.scenario;
  cmd->add_option("-o,--output", a->dir, "Folder for the recordings")->required();
  cmd->add_option("--seed", sc.seed, "Random seed")->capture_default_str();
  cmd->add_option("--duration", sc.path.duration_s, "Survey length, s")->capture_default_str();
  cmd->add_option("--gps-rate", sc.gps.rate_hz, "GPS fixes per second")->capture_default_str();
  cmd->add_option("--noise-scale", sc.noise_scale, "Multiply every sensor noise")->capture_default_str();
  cmd->add_option("--corrupt-fraction", a->config.corrupt_fraction, "Fraction of NMEA sentences with a flipped bit")
      ->capture_default_str();
  cmd->add_option("--gps-outage", a->outage, "GPS outage: START_S DURATION_S")->expected(2);
  cmd->add_option("--gps-jump", a->jump, "GPS position jump: START_S DURATION_S EAST_M")->expected(3);
  cmd->add_option("--faulty-imu", a->faulty_imu_start, "Add a second IMU whose gyro z bias ramps from this time (s)");
  cmd->add_option("--faulty-imu-ramp", a->faulty_imu_ramp, "Its ramp, °/s per s")->default_val(0.05);
  cmd->add_flag("--second-imu", sc.second_imu, "Add a second, healthy IMU (imu_b.sfcap)");
  cmd->add_option("--gps-uere", sc.gps.uere_m, "GPS range error, m (0.03: RTK grade)")->capture_default_str();
  cmd->add_option("--gps-velocity-sigma", sc.gps.velocity_sigma_mps, "GPS velocity noise per axis, m/s")
      ->capture_default_str();
  cmd->add_option("--imu-time-offset-ms", a->imu_offset_ms,
                  "The IMU's stamps minus true time (for `calibrate timing`)");
  cmd->add_option("--gps-velocity-lag-ms", a->gps_velocity_lag_ms, "How late the GPS velocity is on its positions")
      ->check(CLI::Range(0.0, 2000.0));
  cmd->add_option("--compass-lag-ms", a->compass_lag_ms, "How late the compass heading is beyond its latency")
      ->check(CLI::Range(0.0, 2000.0));
  cmd->add_flag("--static", a->at_rest, "At rest in still water throughout (for `seafuse calibrate imu`)");
  cmd->add_option("--gyro-bias-instability", sc.imu.gyro_bias_instability_rps,
                  "The gyros' bias instability B (flicker), rad/s; 0: none")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_option("--accel-bias-instability", sc.imu.accel_bias_instability_mps2,
                  "The accelerometers' bias instability B (flicker), m/s²; 0: none")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_option("--start", a->start, "UTC start, YYYY-MM-DDThh:mm:ssZ")->capture_default_str();
  return {cmd, [a] {
            a->apply();
            const auto files = sf::sim::write_survey(a->config, a->dir);
            spdlog::info(
                "wrote {}: {} GPS epochs ({} without a fix, {} corrupted sentences), {} IMU frames, "
                "{} compass lines, {} sonde lines, {} sounder pings, {} speed-log readings, truth and dataset/",
                a->dir, files.gps_epochs, files.gps_no_fix_epochs, files.corrupted_sentences, files.imu_frames,
                files.compass_lines, files.sonde_lines, files.sounder_pings, files.speed_log_readings);
            return 0;
          }};
}

Command add_decode(CLI::App& app) {
  auto* cmd = app.add_subcommand("decode", "Run one sensor plugin over a capture; print JSON lines");
  auto options = std::make_shared<sf::DecodeOptions>();
  cmd->add_option("plugin", options->plugin, "Sensor plugin name, e.g. topcon_gps")->required();
  cmd->add_option("capture", options->capture, "Capture file")->required()->check(CLI::ExistingFile);
  cmd->add_option("--params", options->params_yaml, "Plugin params as YAML, e.g. '{require_checksum: false}'");
  auto dirs = std::make_shared<std::vector<std::string>>();
  cmd->add_option("--plugin-path", *dirs, "Extra folder to search for plugins (repeatable)");
  return {cmd, [options, dirs] {
            options->plugin_path.assign(dirs->begin(), dirs->end());
            sf::decode_capture(*options, stdout);
            return 0;
          }};
}

Command add_import_sonde(CLI::App& app) {
  auto* cmd =
      app.add_subcommand("import-sonde", "Place a sonde's own log (EcoWatch or KorEXO export) on a recorded track");
  auto o = std::make_shared<sf::ImportSondeOptions>();
  cmd->add_option("file", o->file, "The sonde's log file")->required()->check(CLI::ExistingFile);
  cmd->add_option("--vessel", o->vessel, "Vessel YAML file (the sonde's params and mounting)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--states", o->states, "Fused states as JSON lines (outputs.files: {type: jsonl, content: states})")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--survey", o->survey, "Survey GeoPackage to add the samples to (created if missing)")->required();
  cmd->add_option("--sensor", o->sensor, "The vessel's sonde (default: its only ysi_sonde sensor)");
  cmd->add_option("--filter", o->filter, "Whose states (default: outputs.survey's filter)");
  cmd->add_option("--utc-offset", o->utc_offset_h,
                  "Hours the sonde's clock is ahead of UTC (default: the vessel's utc_offset_h, else 0)");
  cmd->add_option("--date-order", o->date_order, "y/m/d, m/d/y or d/m/y, when the file does not say");
  cmd->add_option("--clock-offset", o->clock_offset,
                  "Seconds the sonde's clock runs ahead after the UTC offset, or auto: estimated from the "
                  "survey's live samples")
      ->default_val("0");
  cmd->add_option("--max-wait", o->max_wait_s, "Seconds outside the recorded track a sample is still placed")
      ->default_val(5.0)
      ->check(CLI::PositiveNumber);
  auto dirs = std::make_shared<std::vector<std::string>>();
  cmd->add_option("--plugin-path", *dirs, "Extra folder to search for plugins (repeatable)");
  return {cmd, [o, dirs] {
            o->plugin_path.assign(dirs->begin(), dirs->end());
            return sf::print_import_sonde(sf::import_sonde(*o), stdout);
          }};
}

namespace {

// `report --database`: the vessel and the time range, checked.
struct FleetArgs {
  sf::FleetSelection selection;
  std::string from, to;

  sf::FleetSelection resolve() const {
    sf::FleetSelection s = selection;
    if (s.vessel.empty()) throw std::runtime_error("report --database: give --vessel");
    const auto time = [](const std::string& option, const std::string& text, std::int64_t fallback) {
      if (text.empty()) return fallback;
      const auto t = sf::parse_iso8601(text);
      if (!t) throw std::runtime_error("report " + option + " '" + text + "': expected YYYY-MM-DDThh:mm:ssZ");
      return static_cast<std::int64_t>(*t);
    };
    s.from_ns = time("--from", from, s.from_ns);
    s.to_ns = time("--to", to, s.to_ns);
    return s;
  }
};

}  // namespace

Command add_report(CLI::App& app) {
  auto* cmd = app.add_subcommand("report", "Draw a survey: track coloured by a parameter, time series, summary");
  auto o = std::make_shared<sf::ReportOptions>();
  auto fleet = std::make_shared<FleetArgs>();
  auto* survey = cmd->add_option("survey", o->survey, "Survey GeoPackage")->check(CLI::ExistingFile);
  auto* database = cmd->add_option("--database", fleet->selection.connection,
                                   "Instead: the fleet database (a libpq connection string, e.g. 'dbname=fleet')");
  survey->excludes(database);
  cmd->add_option("--schema", fleet->selection.schema, "The fleet database's schema")->default_val("seafuse");
  cmd->add_option("--vessel", fleet->selection.vessel, "With --database: the vessel to draw");
  cmd->add_option("--from", fleet->from, "With --database: from this UTC time (YYYY-MM-DDThh:mm:ssZ)");
  cmd->add_option("--to", fleet->to, "With --database: up to this UTC time");
  cmd->add_option("-o,--output", o->output_dir, "Folder for the picture and the summary")->default_val(".");
  cmd->add_option("--parameter", o->parameter, "Column to colour by (default: the first)");
  cmd->add_option("--title", o->title, "Title (default: the file's name)");
  return {cmd, [o, fleet] {
            if (!fleet->selection.connection.empty()) o->fleet = fleet->resolve();
            if (o->survey.empty() && !o->fleet)
              throw std::runtime_error("report: give a survey GeoPackage or --database");
            const auto files = sf::write_report(*o);
            spdlog::info("wrote {} and {}", files.svg.string(), files.summary.string());
            return 0;
          }};
}

Command add_smooth(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "smooth", "Smooth a recorded survey (Rauch–Tung–Striebel) and place its samples again on the smoothed track");
  auto o = std::make_shared<sf::SmoothOptions>();
  cmd->add_option("vessel", o->vessel, "Vessel YAML file whose sensors replay the survey's recordings")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--filter", o->filter, "The gps_ins_ekf filter to smooth (default: the survey's)");
  cmd->add_option("--record", o->record,
                  "The record the filter kept during the survey (its smoothing.record), instead of replaying");
  cmd->add_option("-o,--output", o->out_dir, "Folder for <filter>_smoothed.csv")->default_val(".");
  cmd->add_option("--rate", o->rate_hz, "Write states at most this often (Hz; 0: every IMU sample)")
      ->default_val(0)
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--scratch", o->scratch, "Folder for the forward pass's record (default: the temporary folder)");
  return {cmd, [o] { return sf::smooth_survey(*o, stdout); }};
}

namespace {

struct TimingArgs {
  std::string vessel, dataset, imu_stamp = "end";
  std::vector<std::string> maps;
  sf::calibrate::TimingOptions options;
};

Command add_calibrate_timing(CLI::App& calibrate) {
  auto* cmd = calibrate.add_subcommand(
      "timing", "Time offsets of the IMU, the GPS velocity and the compass against the GPS positions");
  auto a = std::make_shared<TimingArgs>();
  cmd->add_option("vessel", a->vessel, "Vessel YAML file (its sensors and mountings)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--dataset", a->dataset,
                  "Folder in the dataset layout (docs/dataset-format.md); without it, the vessel's own recordings "
                  "(its replays) through its plugins")
      ->check(CLI::ExistingDirectory);
  cmd->add_option("--map", a->maps, "Attribute a stream to a sensor: imu|gps|mag|heading=<sensor>");
  cmd->add_option("--imu-stamp", a->imu_stamp, "What an imu.csv row's time marks: end or start (as evaluate)")
      ->check(CLI::IsMember({"end", "start"}))
      ->capture_default_str();
  cmd->add_option("--max-offset-ms", a->options.shift.max_shift_s, "Search offsets within ± this, ms")
      ->transform([](std::string v) { return std::to_string(std::stod(v) * 1e-3); })
      ->default_str("1000");
  cmd->add_option("--min-speed", a->options.min_speed_mps, "Use courses above this speed, m/s")->capture_default_str();
  return {cmd, [a] {
            if (a->dataset.empty()) {
              const sf::VesselConfig vessel = sf::load_vessel_config(a->vessel, sf::VesselUse::run);
              const sf::DatasetMapping mapping = sf::dataset_mapping_for(vessel, a->maps);
              for (const auto& s : vessel.sensors)
                if (s.name == mapping.gps) a->options.gps_lever_arm_b_m = s.mounting.lever_arm_b_m;
              sf::calibrate::print_timing(sf::calibrate_timing_from_recordings(vessel, mapping, a->options), mapping,
                                          stdout);
              return 0;
            }
            const sf::VesselConfig vessel = sf::load_vessel_config(a->vessel, sf::VesselUse::evaluate);
            const sf::DatasetMapping mapping = sf::dataset_mapping_for(vessel, a->maps);
            sf::DatasetOptions reading;
            for (const auto& s : vessel.sensors) reading.mountings.emplace(s.name, s.mounting);
            if (a->imu_stamp == "start") reading.imu_stamp = sf::DatasetOptions::ImuStamp::start;
            if (const auto gps = reading.mountings.find(mapping.gps); gps != reading.mountings.end())
              a->options.gps_lever_arm_b_m = gps->second.lever_arm_b_m;
            sf::DatasetReader reader(a->dataset, mapping, reading);
            sf::calibrate::print_timing(sf::calibrate::calibrate_timing(reader, a->options), mapping, stdout);
            return 0;
          }};
}

}  // namespace

Command add_calibrate(CLI::App& app) {
  auto* cmd = app.add_subcommand("calibrate", "Measure a sensor's errors from a recording");
  cmd->require_subcommand(1);
  auto* imu = cmd->add_subcommand("imu", "IMU noise from a static recording: Allan deviation, fit, imu_noise block");
  auto input = std::make_shared<std::string>();
  auto svg = std::make_shared<std::string>();
  auto capture = std::make_shared<sf::DecodeOptions>();
  capture->plugin = "microstrain_gx2";
  imu->add_option("recording", *input,
                  "A dataset folder (its imu.csv), an imu.csv, or a capture (.sfcap, any other file: --plugin), "
                  "recorded at rest")
      ->required()
      ->check(CLI::ExistingPath);
  imu->add_option("--plugin", capture->plugin, "The sensor plugin that reads a capture")->capture_default_str();
  imu->add_option("--params", capture->params_yaml, "Its params as YAML, e.g. '{command: 0xCB}'");
  imu->add_option("--svg", *svg, "Write the log-log plot here");
  const Command calibrate_imu{imu, [input, svg, capture, imu] {
                                std::filesystem::path path(*input);
                                if (std::filesystem::is_directory(path)) path /= "imu.csv";
                                // A capture is read by its plugin; a CSV in the dataset layout directly.
                                const bool is_capture = path.extension() != ".csv" || imu->count("--plugin") > 0;
                                sf::calibrate::ImuCalibration c;
                                if (is_capture) {
                                  capture->capture = path;
                                  c = sf::calibrate::calibrate_imu(sf::read_imu_capture(*capture));
                                } else {
                                  c = sf::calibrate::calibrate_imu_csv(path);
                                }
                                std::fputs(sf::calibrate::imu_noise_yaml(c).c_str(), stdout);
                                if (!svg->empty()) {
                                  sf::calibrate::write_allan_svg(c, *svg);
                                  spdlog::info("wrote {}", *svg);
                                }
                                return 0;
                              }};
  const Command timing = add_calibrate_timing(*cmd);
  return {cmd,
          [calibrate_imu, timing] { return calibrate_imu.app->parsed() ? calibrate_imu.action() : timing.action(); }};
}

}  // namespace seafuse_app
