#include "compass_config.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace sf {

namespace {

constexpr std::string_view kSourceNames[] = {"HDG", "HDT", "HDM", "PTNTHPR", "OS5000"};

std::string one_of_heading_sources(const std::string& value) {
  if (value == "auto" || heading_source_from_string(value)) return "";
  return "must be one of auto, HDG, HDT, HDM, PTNTHPR, OS5000 (got '" + value + "')";
}

std::string within_180(const double& v) {
  return std::abs(v) <= 180.0 ? "" : "must be within [-180, 180] degrees (east positive)";
}

// `deviation_table: [[magnetic_heading_deg, correction_deg], …]`.
DeviationTable deviation_table_from_yaml(const YamlNode& table) {
  if (!table.defined()) return {};
  if (!table.node.IsSequence()) table.fail("expected a list of [magnetic_heading_deg, correction_deg] pairs");
  std::vector<DeviationTable::Entry> entries;
  for (std::size_t i = 0; i < table.node.size(); ++i) {
    const YamlNode entry{table.node[i], table.file, table.path + "[" + std::to_string(i) + "]"};
    if (!entry.node.IsSequence() || entry.node.size() != 2)
      entry.fail("expected a pair [magnetic_heading_deg, correction_deg]");
    const auto pair = Params::convert<std::vector<double>>(entry);
    if (!(pair[0] >= 0.0 && pair[0] < 360.0)) entry.fail("magnetic heading must be in [0, 360) degrees");
    // A correction of half a turn or more is no compass deviation but a mistake.
    if (!(std::abs(pair[1]) < 180.0)) entry.fail("correction must be within (-180, 180) degrees");
    for (const auto& earlier : entries) {
      if (earlier.magnetic_heading_deg == pair[0])
        entry.fail("magnetic heading " + std::to_string(pair[0]) + " appears twice");
    }
    entries.push_back({pair[0], pair[1]});
  }
  return DeviationTable(std::move(entries));
}

}  // namespace

std::string_view to_string(HeadingSource source) { return kSourceNames[static_cast<std::size_t>(source)]; }

std::optional<HeadingSource> heading_source_from_string(std::string_view name) {
  for (std::size_t i = 0; i < std::size(kSourceNames); ++i) {
    if (kSourceNames[i] == name) return static_cast<HeadingSource>(i);
  }
  return std::nullopt;
}

CompassConfig compass_config_from_yaml(const YamlNode& params) {
  CompassConfig c;
  Params p(params);
  const auto from = p.get<std::string>("heading_from", "auto", one_of_heading_sources);
  if (from != "auto") c.heading_from = heading_source_from_string(from);
  c.declination_deg = p.optional<double>("declination_deg", within_180);
  c.deviation_table = deviation_table_from_yaml(p.at("deviation_table"));
  c.sigma_heading_deg = p.get("sigma_heading_deg", c.sigma_heading_deg, positive);
  c.sigma_roll_pitch_deg = p.get("sigma_roll_pitch_deg", c.sigma_roll_pitch_deg, positive);
  c.latency_ns = seconds_to_ns(p.get("latency_ms", 0.0, delay_ms) / 1000.0);
  c.require_checksum = p.get("require_checksum", c.require_checksum);
  p.finish();
  return c;
}

}  // namespace sf
