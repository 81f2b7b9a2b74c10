#pragma once
// Shared by the ysi_sonde tests: a plugin fed through a RecordingContext, and
// look-ups into the samples it emitted.

#include <gtest/gtest.h>

#include <string>
#include <string_view>
#include <vector>

#include "recording_context.hpp"
#include "sf/config_error.hpp"
#include "ysi_config.hpp"
#include "ysi_sonde_plugin.hpp"

namespace sf::test {

inline YsiConfig ysi_config_of(const std::string& yaml) {
  return ysi_config_from_yaml(YamlNode{YAML::Load(yaml), "sonde.yaml", "params"});
}

// Runs `f` and returns the ConfigError's what(), or "" if nothing was thrown.
template <class F>
std::string config_error_of(F f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

struct Sonde {
  explicit Sonde(const std::string& yaml = "") : plugin(ysi_config_of(yaml)) { plugin.start(ctx); }

  void feed(std::string_view text, TimeNs t_receive_ns = 0) { plugin.on_bytes(bytes_of(text), t_receive_ns, ctx); }
  void feed_bytewise(std::string_view text, TimeNs t_receive_ns = 0) {
    for (std::size_t i = 0; i < text.size(); ++i) feed(text.substr(i, 1), t_receive_ns);
  }
  std::vector<WaterQualitySample> samples() const { return ctx.all<WaterQualitySample>(); }
  std::vector<std::string> written() const {
    std::vector<std::string> out;
    for (const auto& w : ctx.written) out.emplace_back(w.begin(), w.end());
    return out;
  }
  int log_lines_containing(std::string_view word) const {
    int n = 0;
    for (const auto& line : ctx.log_.lines) n += line.find(word) != std::string::npos;
    return n;
  }

  YsiSondePlugin plugin;
  RecordingContext ctx;
};

// The parameter named `name`; fails the test (and returns a zero entry) when absent.
inline WaterQualityParameter param(const WaterQualitySample& s, std::string_view name) {
  for (const auto& p : s.parameters)
    if (p.name == name) return p;
  ADD_FAILURE() << "no parameter '" << name << "'";
  return {};
}

inline std::vector<std::string> names_of(const WaterQualitySample& s) {
  std::vector<std::string> out;
  for (const auto& p : s.parameters) out.push_back(p.name);
  return out;
}

}  // namespace sf::test
