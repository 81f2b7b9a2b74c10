#include "microstrain_gx2_plugin.hpp"

#include <charconv>
#include <cmath>
#include <string>

namespace sf {

namespace {

std::string within_180(const double& v) { return std::abs(v) <= 180.0 ? "" : "must be between -180 and 180 degrees"; }

// `command` as written: 204, 0xCC or "0xCC". The scalar's text is parsed (decimal, or
// hex after 0x), so quoting makes no difference.
std::uint8_t command_from_yaml(const YamlNode& node, std::uint8_t fallback) {
  if (!node.defined()) return fallback;
  if (!node.node.IsScalar()) node.fail("expected a command byte such as 0xCC");
  const std::string& text = node.node.Scalar();
  std::string_view digits = text;
  int base = 10;
  if (digits.starts_with("0x") || digits.starts_with("0X")) {
    digits.remove_prefix(2);
    base = 16;
  }
  unsigned value = 0;
  const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), value, base);
  if (digits.empty() || error != std::errc{} || end != digits.data() + digits.size() || value > 0xFF)
    node.fail("expected a command byte such as 0xCC, got '" + text + "'");
  const auto command = static_cast<std::uint8_t>(value);
  if (!gx2::is_streamable(command)) {
    node.fail("command '" + text +
              "' is not a reply this plugin can stream; expected one of 0xC2, 0xC8, 0xCB, "
              "0xCC, 0xCE, 0xCF, 0xD2");
  }
  return command;
}

}  // namespace

Gx2PluginConfig gx2_plugin_config_from_yaml(const YamlNode& params, const Mounting& mounting) {
  Gx2PluginConfig c;
  Params p(params);
  c.command = command_from_yaml(p.at("command"), c.command);
  c.send_commands = p.get("send_commands", c.send_commands);
  Gx2Config& g = c.parser;
  g.gravity_mps2 = p.get("gravity_mps2", g.gravity_mps2, positive);
  g.declination_deg = p.get("declination_deg", g.declination_deg, within_180);
  g.latency_ms = p.optional<double>("latency_ms", delay_ms);
  g.sigma_roll_pitch_deg = p.get("sigma_roll_pitch_deg", g.sigma_roll_pitch_deg, positive);
  g.sigma_heading_deg = p.get("sigma_heading_deg", g.sigma_heading_deg, positive);
  g.mounting = mounting;
  p.finish();
  return c;
}

MicrostrainGx2Plugin::MicrostrainGx2Plugin(const SensorSetup& setup)
    : config_(gx2_plugin_config_from_yaml(setup.params, setup.mounting)), parser_(config_.parser) {}

std::array<std::uint8_t, 4> MicrostrainGx2Plugin::start_command() const {
  return {gx2::kContinuousAck, 0xC1, 0x29, config_.command};
}

void MicrostrainGx2Plugin::start(SensorContext& context) {
  if (!config_.send_commands) return;
  const auto command = start_command();
  context.write(command);
}

void MicrostrainGx2Plugin::on_bytes(std::span<const std::uint8_t> bytes, TimeNs t_receive_ns, SensorContext& context) {
  SensorContextSink sink(context);
  parser_.feed(bytes, t_receive_ns, sink);
}

void MicrostrainGx2Plugin::on_reconnect(SensorContext& context) {
  SensorContextSink sink(context);
  parser_.reset(sink);
  start(context);  // the unit may have power-cycled and lost continuous mode
}

void MicrostrainGx2Plugin::stop(SensorContext& context) {
  if (!config_.send_commands) return;
  // The GX2 stops on the single byte 0xFA, with no reply; FA 75 B4 is the GX3 form.
  // Sources: ROS 3dmgx2.cc stopContinuous (is_gx3 ? 3 : 1 bytes), gcangussu/3dmgx2
  // i3dmgx2_protocol.h (SIZE_STOP_CONTINUOUS 1), PeRL LEN_STOP_CONT_MODE_NO_REPLY 0.
  const std::array<std::uint8_t, 1> command{gx2::kStopContinuous};
  context.write(command);
}

}  // namespace sf
