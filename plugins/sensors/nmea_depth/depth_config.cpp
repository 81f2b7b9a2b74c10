#include "depth_config.hpp"

namespace sf {

std::string_view to_string(DepthSource source) {
  switch (source) {
    case DepthSource::dpt: return "DPT";
    case DepthSource::dbt: return "DBT";
    case DepthSource::dbs: return "DBS";
  }
  return "?";
}

DepthConfig depth_config_from_yaml(const YamlNode& params) {
  DepthConfig c;
  Params p(params);
  const auto source = p.get<std::string>("source", "auto", one_of({"auto", "DPT", "DBT", "DBS"}));
  if (source == "DPT") c.source = DepthSource::dpt;
  if (source == "DBT") c.source = DepthSource::dbt;
  if (source == "DBS") c.source = DepthSource::dbs;
  c.draft_m = p.optional<double>("draft_m", in_range(0.0, 30.0, "m"));
  c.sigma_m = p.get("sigma_m", c.sigma_m, positive);
  c.sigma_fraction = p.get("sigma_fraction", c.sigma_fraction, in_range(0.0, 0.2));
  c.min_depth_m = p.get("min_depth_m", c.min_depth_m, non_negative);
  c.latency_ns = seconds_to_ns(p.get("latency_ms", 0.0, delay_ms) / 1000.0);
  c.require_checksum = p.get("require_checksum", c.require_checksum);
  p.finish();
  return c;
}

}  // namespace sf
