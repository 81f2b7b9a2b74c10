#pragma once
// The MicroStrain 3DM-GX2 sensor plugin: YAML parameters → parser, plus the
// commands that start and stop the unit's continuous mode (docs/microstrain-gx2.md §3).
//
// Lifecycle (sensor_plugin.hpp): constructed while the vessel file is validated
// (parameters are checked here, no I/O); start() writes "set continuous mode";
// on_bytes() parses; on_reconnect() drops partial input, forgets the device clock
// and writes the start command again; stop() writes "stop continuous mode".
// All calls come on the transport thread.

#include <array>
#include <cstdint>

#include "gx2_parser.hpp"
#include "sf/sensor_plugin.hpp"

namespace sf {

struct Gx2PluginConfig {
  Gx2Config parser;
  std::uint8_t command = gx2::kAccelRateMagOrientation;  ///< the reply to stream
  bool send_commands = true;                             ///< false: the unit is configured elsewhere (or a replay)
};

/// Reads a plugin's `params` strictly; throws sf::ConfigError naming file:line:col.
Gx2PluginConfig gx2_plugin_config_from_yaml(const YamlNode& params, const Mounting& mounting);

class MicrostrainGx2Plugin : public SensorPlugin {
 public:
  explicit MicrostrainGx2Plugin(const SensorSetup& setup);

  void start(SensorContext& context) override;
  void on_bytes(std::span<const std::uint8_t> bytes, TimeNs t_receive_ns, SensorContext& context) override;
  void on_reconnect(SensorContext& context) override;
  void stop(SensorContext& context) override;

  /// C4 C1 29 <command>: C1 29 confirm intent (docs/microstrain-gx2.md §3.1; ROS setContinuous).
  std::array<std::uint8_t, 4> start_command() const;

 private:
  Gx2PluginConfig config_;
  Gx2Parser parser_;
};

}  // namespace sf
