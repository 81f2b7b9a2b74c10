// `seafuse collect`: the shore station's collector (core/tools/collect).

#include <atomic>
#include <chrono>
#include <csignal>
#include <fstream>
#include <thread>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "collect/fleet_collector.hpp"
#include "commands.hpp"
#include "config/config_reading.hpp"

namespace seafuse_app {

namespace {

std::atomic<bool> g_collect_stop{false};
extern "C" void on_collect_signal(int) { g_collect_stop = true; }

struct CollectArgs {
  std::string shore;
  std::string backfill, vessel, stats, log_level;
  double duration_s = 0;
};

void write_stats(const std::string& path, const sf::CollectorStats& stats) {
  if (path.empty()) return;
  std::ofstream out(path);
  out << sf::stats_json(stats) << "\n";
  if (!out) throw std::runtime_error(path + ": cannot write the statistics");
}

int collect(const CollectArgs& a) {
  sf::ShoreConfig config = sf::load_shore_config(a.shore);
  // Logging is set up before the command runs (commands_main.cpp); the file's level applies now.
  spdlog::set_level(spdlog::level::from_str(a.log_level.empty() ? config.log_level : a.log_level));
  if (!a.backfill.empty()) {
    if (a.vessel.empty())
      throw std::runtime_error("--backfill needs --vessel: the id the survey's rows are filed under");
    if (const std::string problem = sf::config::check_name(a.vessel); !problem.empty())
      throw std::runtime_error("--vessel '" + a.vessel + "' " + problem);
    const sf::CollectorStats stats = sf::backfill_survey(config, a.backfill, a.vessel);
    fmt::print("{}: {} rows read, {} new, {} already in the database, {} refused\n", a.backfill, stats.received,
               stats.inserted, stats.duplicates, stats.rejected);
    write_stats(a.stats, stats);
    return stats.rejected == 0 ? 0 : 1;
  }
  std::signal(SIGINT, on_collect_signal);
  std::signal(SIGTERM, on_collect_signal);
  std::thread timer;
  if (a.duration_s > 0)
    timer = std::thread([d = a.duration_s] {
      const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(d);
      while (!g_collect_stop && std::chrono::steady_clock::now() < end)
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
      g_collect_stop = true;
    });
  sf::FleetCollector collector(std::move(config));
  sf::CollectorStats stats;
  try {
    stats = collector.run(g_collect_stop);
  } catch (...) {
    g_collect_stop = true;
    if (timer.joinable()) timer.join();
    throw;
  }
  if (timer.joinable()) timer.join();
  spdlog::info(
      "collector stopped: {} rows received, {} written, {} already there, {} refused, {} given up, {} unwritten",
      stats.received, stats.inserted, stats.duplicates, stats.rejected, stats.given_up, stats.unwritten);
  write_stats(a.stats, stats);
  return 0;
}

}  // namespace

Command add_collect(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "collect", "Shore station: collect every vessel's samples, soundings, track and health into PostgreSQL/PostGIS");
  auto a = std::make_shared<CollectArgs>();
  cmd->add_option("shore", a->shore, "Shore station YAML file (config/example-shore.yaml)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--backfill", a->backfill, "Load a vessel's survey GeoPackage instead, then exit (no duplicates)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--vessel", a->vessel, "The vessel id the backfilled survey belongs to");
  cmd->add_option("--stats", a->stats, "Write the counts and latencies as JSON to this file at exit");
  cmd->add_option("--duration", a->duration_s, "Stop after this many seconds (0: at SIGINT/SIGTERM)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--log-level", a->log_level, "debug, info, warn or error (default: the file's log.level)")
      ->check(log_levels());
  return {cmd, [a] { return collect(*a); }};
}

}  // namespace seafuse_app
