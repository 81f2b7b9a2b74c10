#pragma once
// The shore station's file (config/example-shore.yaml): the fleet database, the
// DDS participant on the shore link, and the vessels whose topics it collects.

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "config/participant_config.hpp"

namespace sf {

/// One vessel's topics; an empty name is not subscribed.
struct ShoreVessel {
  std::string id;
  std::string water_quality, soundings, state, diagnostics;  ///< diagnostics: the base of …/sensors, /filters, /outputs
};

struct ShoreConfig {
  std::filesystem::path file;
  std::string station = "shore";
  std::string log_level = "info";
  std::string connection;  ///< libpq connection string or URI
  std::string schema = "seafuse";
  std::size_t batch_rows = 1000;      ///< rows per transaction at most
  std::size_t buffer_rows = 1000000;  ///< rows held while the database is unreachable
  double retry_s = 2;                 ///< between attempts to reconnect
  double status_period_s = 30;        ///< a status line in the log this often
  DdsParticipantOptions dds;
  std::vector<ShoreVessel> vessels;
};

/// Throws ConfigError ("file:line:col: message") on anything wrong in the file.
ShoreConfig load_shore_config(const std::filesystem::path& file);

}  // namespace sf
