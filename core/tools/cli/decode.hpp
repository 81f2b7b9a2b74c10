#pragma once
// `seafuse decode`: runs one sensor plugin over a capture file and prints what it
// makes of the bytes, one JSON object per line, for debugging a device.

#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "plugins/plugin_loader.hpp"
#include "sf/sensor_plugin.hpp"

namespace sf {

struct DecodeOptions {
  std::string plugin;
  std::filesystem::path capture;
  std::string params_yaml;  ///< the plugin's params as YAML/JSON text, may be empty
  std::vector<std::filesystem::path> plugin_path;
};

struct DecodeResult {
  std::uint64_t bytes = 0;
  std::uint64_t measurements = 0;
  std::uint64_t parse_errors = 0;
};

/// The plugin `options` names, made with its --params, for a capture.
struct CapturePlugin {
  std::shared_ptr<PluginLibrary> library;
  std::unique_ptr<SensorPlugin> plugin;
};
CapturePlugin make_capture_plugin(const DecodeOptions& options, const std::string& sensor_name);

/// Writes JSON lines to `out` and the error summary to the log. Throws
/// ConfigError or PluginLoadError on bad options.
DecodeResult decode_capture(const DecodeOptions& options, std::FILE* out);

}  // namespace sf
