// seafuse: the command-line front end. Thin: parse arguments, call the library.

#include <cstdio>
#include <filesystem>

#include <fmt/format.h>
#include <spdlog/spdlog.h>
#include <CLI/CLI.hpp>

#include "cli/bus_tools.hpp"
#include "cli/decode.hpp"
#include "cli/echo.hpp"
#include "cli/evaluate.hpp"
#include "cli/import_sonde.hpp"
#include "cli/logging.hpp"
#include "config/vessel_config.hpp"
#include "plugins/plugin_loader.hpp"
#include "report/survey_report.hpp"
#include "runtime/runtime.hpp"
#include "sim/survey_simulator.hpp"

namespace {

constexpr int kExitConfigError = 2;

int run_vessel(const std::string& file, const std::string& log_level) {
  sf::VesselConfig config = sf::load_vessel_config(file);
  sf::setup_logging(log_level.empty() ? config.log_level : log_level);
  spdlog::info("seafuse {} — vessel '{}' from {}", SEAFUSE_VERSION, config.vessel, file);
  sf::Runtime runtime(std::move(config));
  const sf::RunSummary summary = runtime.run(/*handle_signals=*/true);
  sf::log_summary(summary);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"seafuse: sensor fusion for autonomous survey vessels", "seafuse"};
  app.set_version_flag("--version", std::string("seafuse ") + SEAFUSE_VERSION);
  app.require_subcommand(1);

  std::string log_level;

  auto* run = app.add_subcommand("run", "Run the runtime on a vessel file");
  std::string vessel_file;
  run->add_option("vessel", vessel_file, "Vessel YAML file")->required()->check(CLI::ExistingFile);
  run->add_option("--log-level", log_level, "debug, info, warn or error (default: the file's log.level)")
      ->check(CLI::IsMember({"debug", "info", "warn", "error"}));

  auto* sim = app.add_subcommand("sim", "Write a deterministic synthetic survey (recordings + truth)");
  std::string sim_dir;
  std::string sim_start = "2026-06-15T09:00:00Z";
  sf::sim::SurveyConfig sim_config;
  sf::sim::ScenarioConfig& sc = sim_config.scenario;
  std::vector<double> outage, jump;
  double faulty_imu_ramp = 0, faulty_imu_start = -1;
  sim->add_option("-o,--output", sim_dir, "Folder for the recordings")->required();
  sim->add_option("--seed", sc.seed, "Random seed")->capture_default_str();
  sim->add_option("--duration", sc.path.duration_s, "Survey length, s")->capture_default_str();
  sim->add_option("--gps-rate", sc.gps.rate_hz, "GPS fixes per second")->capture_default_str();
  sim->add_option("--noise-scale", sc.noise_scale, "Multiply every sensor noise")->capture_default_str();
  sim->add_option("--corrupt-fraction", sim_config.corrupt_fraction, "Fraction of NMEA sentences with a flipped bit")
      ->capture_default_str();
  sim->add_option("--gps-outage", outage, "GPS outage: START_S DURATION_S")->expected(2);
  sim->add_option("--gps-jump", jump, "GPS position jump: START_S DURATION_S EAST_M")->expected(3);
  sim->add_option("--faulty-imu", faulty_imu_start, "Add a second IMU whose gyro z bias ramps from this time (s)");
  sim->add_option("--faulty-imu-ramp", faulty_imu_ramp, "Its ramp, °/s per s")->default_val(0.05);
  sim->add_flag("--second-imu", sc.second_imu, "Add a second, healthy IMU (imu_b.sfcap)");
  sim->add_option("--start", sim_start, "UTC start, YYYY-MM-DDThh:mm:ssZ")->capture_default_str();

  // Where the bus tools listen: a vessel file's link, or domain + interfaces + peers.
  struct BusArgs {
    std::string vessel, link;
    int domain = 0;
    std::vector<std::string> interfaces{"127.0.0.1"}, peers{"127.0.0.1"};
    bool all_interfaces = false;
    void add(CLI::App* cmd) {
      cmd->add_option("--vessel", vessel, "Take domain and network from this vessel file's link")
          ->check(CLI::ExistingFile);
      cmd->add_option("--link", link, "Which of the vessel's DDS links (default: the first)");
      cmd->add_option("--domain", domain, "DDS domain id")->capture_default_str();
      cmd->add_option("--interface", interfaces, "Interface address to use (repeatable)")->capture_default_str();
      cmd->add_option("--peer", peers, "Unicast discovery peer (repeatable)")->capture_default_str();
      cmd->add_flag("--all-interfaces", all_interfaces, "Use every interface and multicast discovery");
    }
    sf::DdsParticipantOptions options(const std::string& name) const {
      sf::DdsParticipantOptions o;
      if (!vessel.empty()) {
        const sf::VesselConfig v = sf::load_vessel_config(vessel);
        const sf::DdsLinkConfig* l = link.empty() ? (v.dds.empty() ? nullptr : &v.dds.front()) : v.find_link(link);
        if (!l) throw std::runtime_error(vessel + ": no DDS link" + (link.empty() ? "" : " '" + link + "'"));
        o = l->participant;
        o.max_bytes_per_s = 0;  // a listener sends nothing worth capping
      } else {
        o.domain = domain;
        o.interfaces = all_interfaces ? std::vector<std::string>{} : interfaces;
        o.peers = all_interfaces ? std::vector<std::string>{} : peers;
      }
      o.name = name;
      return o;
    }
  };

  auto* topics = app.add_subcommand("topics", "List the topics on the DDS bus (name, type, writers, QoS)");
  BusArgs topics_bus;
  double topics_listen_s = 2;
  topics_bus.add(topics);
  topics->add_option("--listen", topics_listen_s, "Seconds to listen for announcements")->capture_default_str();

  auto* record = app.add_subcommand("record", "Record DDS topics to JSON lines or CSV");
  BusArgs record_bus;
  sf::BusReadOptions record_options;
  std::string record_file, record_format = "jsonl";
  record_bus.add(record);
  record->add_option("topics", record_options.topics, "Topics to record")->required();
  record->add_option("-o,--output", record_file, "Output file")->required();
  record->add_option("--format", record_format, "jsonl or csv (one topic)")
      ->check(CLI::IsMember({"jsonl", "csv"}))
      ->capture_default_str();
  record->add_option("--count", record_options.count, "Exit after N samples");
  record->add_option("--timeout", record_options.timeout_s, "Exit after this many seconds");
  record->add_option("--idle-exit", record_options.idle_exit_s, "Exit once no data came for this many seconds");
  record->add_option("--discover", record_options.discover_s, "Seconds to wait for each topic's writer")
      ->capture_default_str();

  auto* echo =
      app.add_subcommand("echo", "Print DDS samples: fused states as a table, or any seafuse topic as JSON lines");
  std::vector<std::string> echo_topics;
  echo->add_option("topics", echo_topics, "Topics to print as JSON lines (any seafuse type; see `seafuse topics`)");
  sf::EchoOptions echo_options;
  echo_options.topic = "";
  std::string echo_vessel;
  int echo_domain = 0;
  std::vector<std::string> interfaces{"127.0.0.1"}, peers{"127.0.0.1"};
  bool all_interfaces = false;
  echo->add_option("--vessel", echo_vessel, "Take domain, topic and network from this vessel file")
      ->check(CLI::ExistingFile);
  echo->add_option("--topic", echo_options.topic, "Fused-state topic (table)");
  echo->add_option("--domain", echo_domain, "DDS domain id")->capture_default_str();
  echo->add_option("--interface", interfaces, "Interface address to use (repeatable)")->capture_default_str();
  echo->add_option("--peer", peers, "Unicast discovery peer (repeatable)")->capture_default_str();
  echo->add_flag("--all-interfaces", all_interfaces, "Use every interface and multicast discovery");
  echo->add_flag("--json", echo_options.json, "JSON lines instead of a table");
  echo->add_flag("--reliable", echo_options.reliable, "Reliable reader (the writer must be reliable)");
  echo->add_option("--every", echo_options.every, "Print one sample in N")->check(CLI::PositiveNumber);
  echo->add_option("--count", echo_options.count, "Exit after N samples");
  echo->add_option("--timeout", echo_options.timeout_s, "Exit after this many seconds");
  echo->add_option("--idle-exit", echo_options.idle_exit_s, "Exit once no data came for this many seconds");

  auto* decode = app.add_subcommand("decode", "Run one sensor plugin over a capture; print JSON lines");
  sf::DecodeOptions decode_options;
  std::vector<std::string> plugin_dirs;
  decode->add_option("plugin", decode_options.plugin, "Sensor plugin name, e.g. topcon_gps")->required();
  decode->add_option("capture", decode_options.capture, "Capture file")->required()->check(CLI::ExistingFile);
  decode->add_option("--params", decode_options.params_yaml, "Plugin params as YAML, e.g. '{require_checksum: false}'");
  decode->add_option("--plugin-path", plugin_dirs, "Extra folder to search for plugins (repeatable)");

  auto* import =
      app.add_subcommand("import-sonde", "Place a sonde's own log (EcoWatch or KorEXO export) on a recorded track");
  sf::ImportSondeOptions import_options;
  import->add_option("file", import_options.file, "The sonde's log file")->required()->check(CLI::ExistingFile);
  import->add_option("--vessel", import_options.vessel, "Vessel YAML file (the sonde's params and mounting)")
      ->required()
      ->check(CLI::ExistingFile);
  import
      ->add_option("--states", import_options.states,
                   "Fused states as JSON lines (outputs.files: {type: jsonl, content: states})")
      ->required()
      ->check(CLI::ExistingFile);
  import->add_option("--survey", import_options.survey, "Survey GeoPackage to add the samples to (created if missing)")
      ->required();
  import->add_option("--sensor", import_options.sensor, "The vessel's sonde (default: its only ysi_sonde sensor)");
  import->add_option("--filter", import_options.filter, "Whose states (default: outputs.survey's filter)");
  import->add_option("--utc-offset", import_options.utc_offset_h,
                     "Hours the sonde's clock is ahead of UTC (default: the vessel's utc_offset_h, else 0)");
  import->add_option("--date-order", import_options.date_order, "y/m/d, m/d/y or d/m/y, when the file does not say");
  import
      ->add_option("--clock-offset", import_options.clock_offset,
                   "Seconds the sonde's clock runs ahead after the UTC offset, or auto: estimated from the "
                   "survey's live samples")
      ->default_val("0");
  import
      ->add_option("--max-wait", import_options.max_wait_s,
                   "Seconds outside the recorded track a sample is still placed")
      ->default_val(5.0)
      ->check(CLI::PositiveNumber);
  import->add_option("--plugin-path", plugin_dirs, "Extra folder to search for plugins (repeatable)");

  auto* evaluate = app.add_subcommand("evaluate", "Run a vessel's filters over a dataset folder (CSV) and score them");
  sf::EvaluateOptions evaluate_options;
  std::string imu_stamp = "end";
  evaluate->add_option("vessel", evaluate_options.vessel, "Vessel YAML file (filters and their params)")
      ->required()
      ->check(CLI::ExistingFile);
  evaluate->add_option("--dataset", evaluate_options.dataset, "Folder in the dataset layout (docs/dataset-format.md)")
      ->required()
      ->check(CLI::ExistingDirectory);
  evaluate->add_option("--filter", evaluate_options.filter, "Only this filter");
  evaluate->add_option("--log-level", log_level, "debug (every rejected measurement), info, warn or error")
      ->check(CLI::IsMember({"debug", "info", "warn", "error"}));
  evaluate->add_flag("--json", evaluate_options.json, "One JSON object per filter");
  evaluate->add_option("--map", evaluate_options.maps, "Attribute a stream to a sensor: imu|gps|mag|heading=<sensor>");
  evaluate
      ->add_option("--gps-velocity-sigma", evaluate_options.gps_velocity_sigma_mps,
                   "1σ per axis (m/s) of gps.csv velocities where it has no sigma_vel_mps column")
      ->default_val(0.1)
      ->check(CLI::PositiveNumber);
  evaluate
      ->add_option("--imu-stamp", imu_stamp,
                   "What an imu.csv row's time marks in the interval its values cover: end (seafuse's "
                   "convention) or start (a simulator integrating forward)")
      ->check(CLI::IsMember({"end", "start"}))
      ->default_val("end");
  evaluate->add_option("--trajectory", evaluate_options.trajectory_dir,
                       "Write each filter's scored states to DIR/<filter>.csv");
  evaluate->add_option("--window", evaluate_options.window, "Score only t0:t1, seconds from the dataset's start");
  evaluate->add_option("--outages", evaluate_options.outages,
                       "N:S — remove the GPS in N windows of S seconds spread over the scored span, score inside them");

  auto* report = app.add_subcommand("report", "Draw a survey: track coloured by a parameter, time series, summary");
  sf::ReportOptions report_options;
  report->add_option("survey", report_options.survey, "Survey GeoPackage")->required()->check(CLI::ExistingFile);
  report->add_option("-o,--output", report_options.output_dir, "Folder for the picture and the summary")
      ->default_val(".");
  report->add_option("--parameter", report_options.parameter, "Column to colour by (default: the first)");
  report->add_option("--title", report_options.title, "Title (default: the file's name)");

  CLI11_PARSE(app, argc, argv);

  try {
    if (*run) return run_vessel(vessel_file, log_level);
    sf::setup_logging(log_level.empty() ? "info" : log_level);
    if (*sim) {
      auto start = sf::parse_iso8601(sim_start);
      if (!start) throw CLI::ValidationError("--start", "expected YYYY-MM-DDThh:mm:ssZ");
      sc.start_ns = *start;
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
      const auto files = sf::sim::write_survey(sim_config, sim_dir);
      spdlog::info(
          "wrote {}: {} GPS epochs ({} without a fix, {} corrupted sentences), {} IMU frames, "
          "{} compass lines, {} sonde lines, {} sounder pings, {} speed-log readings, truth and dataset/",
          sim_dir, files.gps_epochs, files.gps_no_fix_epochs, files.corrupted_sentences, files.imu_frames,
          files.compass_lines, files.sonde_lines, files.sounder_pings, files.speed_log_readings);
      return 0;
    }
    if (*topics) {
      const auto n = sf::list_topics(topics_bus.options("seafuse-topics"), topics_listen_s, stdout);
      spdlog::info("{} topics", n);
      return 0;
    }
    if (*record) {
      record_options.dds = record_bus.options("seafuse-record");
      const auto n = sf::record_topics(record_options, record_file,
                                       record_format == "csv" ? sf::RecordFormat::csv : sf::RecordFormat::jsonl);
      spdlog::info("recorded {} samples in {}", n, record_file);
      return 0;
    }
    if (*echo && !echo_topics.empty()) {
      sf::BusReadOptions o;
      BusArgs bus{echo_vessel, "", echo_domain, interfaces, peers, all_interfaces};
      o.dds = bus.options("seafuse-echo");
      o.topics = echo_topics;
      o.count = echo_options.count;
      o.timeout_s = echo_options.timeout_s;
      o.idle_exit_s = echo_options.idle_exit_s;
      const auto n = sf::echo_topics(o, stdout);
      spdlog::info("received {} samples", n);
      return 0;
    }
    if (*echo) {
      if (!echo_vessel.empty()) {
        const sf::VesselConfig v = sf::load_vessel_config(echo_vessel);
        // The first link that publishes states: its participant settings and topic.
        const sf::DdsLinkConfig* link = nullptr;
        for (const auto& l : v.dds)
          if (!link && l.find(sf::DdsTopicType::state)) link = &l;
        if (!link) throw std::runtime_error(echo_vessel + ": the vessel publishes no fused states on DDS");
        const sf::DdsTopicConfig& topic = *link->find(sf::DdsTopicType::state);
        echo_options.dds = link->participant;
        echo_options.reliable = echo_options.reliable || topic.qos.reliable;
        if (echo_options.topic.empty()) echo_options.topic = topic.name;
      } else {
        echo_options.dds.domain = echo_domain;
        echo_options.dds.interfaces = all_interfaces ? std::vector<std::string>{} : interfaces;
        echo_options.dds.peers = all_interfaces ? std::vector<std::string>{} : peers;
      }
      if (echo_options.topic.empty()) throw std::runtime_error("echo: give --topic or --vessel");
      echo_options.dds.name = "seafuse-echo";
      const auto n = sf::echo_states(echo_options, stdout);
      spdlog::info("received {} fused states", n);
      return 0;
    }
    if (*evaluate) {
      evaluate_options.imu_stamp_at_start = imu_stamp == "start";
      return sf::evaluate_dataset(evaluate_options, stdout);
    }
    if (*report) {
      const auto files = sf::write_report(report_options);
      spdlog::info("wrote {} and {}", files.svg.string(), files.summary.string());
      return 0;
    }
    if (*import) {
      for (const auto& d : plugin_dirs) import_options.plugin_path.emplace_back(d);
      return sf::print_import_sonde(sf::import_sonde(import_options), stdout);
    }
    if (*decode) {
      for (const auto& d : plugin_dirs) decode_options.plugin_path.emplace_back(d);
      sf::decode_capture(decode_options, stdout);
      return 0;
    }
  } catch (const sf::ConfigError& e) {
    fmt::print(stderr, "{}\n", e.what());
    return kExitConfigError;
  } catch (const sf::PluginLoadError& e) {
    fmt::print(stderr, "{}\n", e.what());
    return kExitConfigError;
  } catch (const std::exception& e) {
    fmt::print(stderr, "seafuse: {}\n", e.what());
    return 1;
  }
  return 0;
}
