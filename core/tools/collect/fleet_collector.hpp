#pragma once
// `seafuse collect`: the shore process that subscribes to every vessel's samples,
// soundings, track and diagnostics on DDS and writes them into the fleet
// database (PostgreSQL + PostGIS). DDS threads fill a bounded buffer; one writer
// thread commits it in batches, reconnecting while the database is down.

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <vector>

#include "collect/fleet_database.hpp"
#include "collect/shore_config.hpp"

namespace sf {

struct CollectorStats {
  std::uint64_t received = 0;         ///< rows taken from DDS (or a backfill)
  std::uint64_t inserted = 0;         ///< committed as new rows
  std::uint64_t duplicates = 0;       ///< already in the database (a history received again)
  std::uint64_t rejected = 0;         ///< refused by the server (logged)
  std::uint64_t given_up = 0;         ///< dropped from a full buffer while the database was down
  std::uint64_t unwritten = 0;        ///< still buffered when the collector stopped
  std::uint64_t reconnects = 0;       ///< connections made again after one was lost
  std::uint64_t refused_samples = 0;  ///< DDS samples that could not be decoded
  std::size_t peak_buffered = 0;
  double seconds = 0;  ///< from start to stop
  /// Publication (the DDS source timestamp) to commit, ms, of the rows committed.
  double latency_p50_ms = 0, latency_p95_ms = 0, latency_p99_ms = 0, latency_max_ms = 0;
  std::uint64_t latency_rows = 0;
};

class FleetCollector {
 public:
  explicit FleetCollector(ShoreConfig config);
  ~FleetCollector();
  FleetCollector(const FleetCollector&) = delete;
  FleetCollector& operator=(const FleetCollector&) = delete;

  /// Subscribes and writes until `stop` is set, then writes what is buffered
  /// (for at most `flush_s` if the database is unreachable) and returns.
  CollectorStats run(const std::atomic<bool>& stop, double flush_s = 10);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Loads a vessel's survey GeoPackage (layers samples and soundings) into the
/// fleet database as vessel `vessel`: rows already there are skipped, so a file
/// loaded twice, or after the collector received it live, adds nothing twice.
/// Throws std::runtime_error naming the file, PgError naming the database.
CollectorStats backfill_survey(const ShoreConfig& config, const std::filesystem::path& gpkg, const std::string& vessel);

/// The statistics as JSON (`seafuse collect --stats`).
std::string stats_json(const CollectorStats& stats);

}  // namespace sf
