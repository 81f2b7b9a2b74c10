#pragma once
/// @file
/// The sensor plugin interface: bytes from a transport in, typed measurements out.
///
/// Lifecycle, all driven by the runtime:
///  1. The factory (see plugin_export.hpp) is called with a SensorSetup while the
///     vessel file is being validated, before any device is opened. It parses and
///     validates `params` (throw sf::ConfigError) and must not do any I/O.
///  2. start(context) is called once, on the transport thread, after the
///     transport is open. A plugin that commands its device (an IMU's "start
///     continuous mode") writes the command here through context.write().
///  3. on_bytes() is called on the transport thread for every chunk that arrives,
///     in order. Chunks split sentences and frames anywhere: keep partial input.
///  4. on_reconnect() is called after the transport lost and regained the device
///     (serial reopened, TCP reconnected): drop partial input, resend commands.
///  5. stop(context) is called once, on the transport thread, before the transport
///     closes: send any stop command.
///  After stop() the plugin is destroyed; context is invalid from then on.
///
/// The plugin never opens devices, sockets or files, and never reads a clock: the
/// receive time comes with each chunk.

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>

#include "sf/measurement.hpp"
#include "sf/mounting.hpp"
#include "sf/params.hpp"
#include "sf/plugin_log.hpp"

namespace sf {

/// Everything the vessel file says about one sensor instance that the plugin needs.
struct SensorSetup {
  std::string name;  ///< instance name, e.g. "gps_main"
  Mounting mounting;
  YamlNode params;  ///< the `params` mapping (may be undefined: take defaults)
};

/// The runtime's side, handed to the plugin for the calls above.
class SensorContext {
 public:
  virtual ~SensorContext() = default;

  /// Hands a measurement to the time-ordered queue. The runtime fills
  /// header.sensor and header.seq; the plugin sets t_valid_ns and t_receive_ns.
  virtual void emit(Measurement measurement) = 0;
  /// Writes bytes to the device (serial, TCP; ignored for replay and UDP).
  virtual void write(std::span<const std::uint8_t> bytes) = 0;
  /// Counts input the plugin could not use: a bad checksum, a malformed field.
  /// `what` is a short reason ("bad checksum"); it is counted per reason and the
  /// first few of each are logged with `detail` (e.g. the offending sentence).
  virtual void parse_error(std::string_view what, std::string_view detail = {}) = 0;
  /// Where log lines go.
  virtual PluginLog& log() = 0;
};

class SensorPlugin {
 public:
  virtual ~SensorPlugin() = default;

  virtual void start(SensorContext& /*context*/) {}
  virtual void on_bytes(std::span<const std::uint8_t> bytes, TimeNs t_receive_ns, SensorContext& context) = 0;
  virtual void on_reconnect(SensorContext& /*context*/) {}
  virtual void stop(SensorContext& /*context*/) {}
};

using SensorFactory = std::unique_ptr<SensorPlugin> (*)(const SensorSetup& setup);

}  // namespace sf
