#pragma once
// The vessel file, read and validated whole before anything is created.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "config/dds_config.hpp"
#include "config/survey_config.hpp"
#include "sf/measurement.hpp"
#include "sf/mounting.hpp"
#include "sf/params.hpp"

namespace sf {

struct TransportConfig {
  /// none: no transport given, which only `seafuse evaluate` accepts.
  enum class Type { serial, udp, tcp, replay, dds, none };
  Type type = Type::replay;
  SourceMark mark;
  // serial
  std::string device;
  int baud = 0;
  // udp (listen) and tcp (connect)
  std::string host;  ///< udp: address to bind; tcp: server to connect to
  int port = 0;
  // replay
  std::filesystem::path file;
  double speed = 0;  ///< 0: as fast as possible; else real time × speed
  /// Replay only: bytes handed to the plugin per read.
  std::size_t chunk_bytes = 4096;
  // dds: measurements another DDS program publishes (types of idl/Measurements.idl)
  std::string dds_link;  ///< the outputs.dds link whose participant subscribes
  std::string dds_topic;
  MeasurementKind dds_kind = MeasurementKind::gnss_fix;
  std::string dds_sensor;  ///< only samples keyed by this sender's sensor; empty: all
};

struct SensorConfig {
  std::string name;
  std::string plugin;
  SourceMark plugin_mark;
  TransportConfig transport;
  Mounting mounting;
  YamlNode params;
};

struct FilterConfig {
  std::string name;
  std::string plugin;
  SourceMark plugin_mark;
  std::vector<std::string> inputs;
  YamlNode params;
};

struct QueueConfig {
  double reorder_window_ms = 100;
  int capacity = 65536;
  /// A measurement dated further than this after its own receive time is
  /// rejected: no sensor reports the future, so it is a bad timestamp (or the
  /// host clock is not synchronised to UTC).
  double max_time_ahead_s = 1.0;
};

struct FileOutputConfig {
  enum class Format { csv, jsonl };
  enum class Content { states, measurements };
  Format format = Format::csv;
  Content content = Content::states;
  std::filesystem::path path;
  /// States only: one filter's (empty: every filter's), at most rate_hz per second of
  /// data time (0: every state). A 10 Hz record of one filter is what `seafuse
  /// import-sonde` needs to place a sonde's own log, at a tenth of the size.
  std::string filter;
  double rate_hz = 0;
};

/// Compares fused states and raw fixes against a simulator's true trajectory.
struct TruthConfig {
  std::filesystem::path file;
};

struct VesselConfig {
  std::filesystem::path file;
  std::string vessel;
  std::string log_level = "info";
  double stats_interval_s = 10;
  std::vector<std::filesystem::path> plugin_path;
  QueueConfig queue;
  std::vector<SensorConfig> sensors;
  std::vector<FilterConfig> filters;
  std::vector<DdsLinkConfig> dds;  ///< outputs.dds: one DDS participant per link
  const DdsLinkConfig* find_link(std::string_view name) const {
    for (const auto& l : dds)
      if (l.name == name) return &l;
    return nullptr;
  }
  std::vector<FileOutputConfig> files;
  std::optional<TruthConfig> truth;
  std::optional<SurveyOutputConfig> survey;
};

/// What the vessel file is read for. `evaluate` feeds the filters from a dataset
/// and opens no transport: a sensor may have none, and a replay file need not
/// exist.
enum class VesselUse { run, evaluate };

/// Reads and validates a vessel file. Throws ConfigError ("file:line:col: …") for
/// a syntax error, an unknown key, a wrong type, a missing field, a duplicate
/// name, a filter input that names no sensor, or a replay file that does not
/// exist. Plugin names are checked later, when the plugins are loaded.
VesselConfig load_vessel_config(const std::filesystem::path& file, VesselUse use = VesselUse::run);

}  // namespace sf
