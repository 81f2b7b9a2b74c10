#pragma once
// Hands a file to a sensor plugin as a transport would: a timestamped capture
// (.sfcap) record by record with its receive times, any other file in 64 KiB
// blocks stamped with the host clock. For `seafuse decode` and `import-sonde`.

#include <filesystem>

#include "sf/sensor_plugin.hpp"

namespace sf {

/// Returns the bytes fed. Throws std::runtime_error naming the file if it cannot be read.
std::uint64_t feed_file(const std::filesystem::path& file, SensorPlugin& plugin, SensorContext& context);

}  // namespace sf
