#include "ysi_config.hpp"

#include <algorithm>
#include <cmath>

namespace sf {

namespace {

// docs/ysi-sonde.md §3: an aM! response announces at most 9 values.
constexpr std::size_t kMaxSdi12Values = 9;
// The widest offset of any time zone (UTC+14, Line Islands; UTC−12).
constexpr double kMaxUtcOffsetH = 14.0;

std::string one_of_date_orders(const std::string& v) {
  return v == "auto" || date_order_from_text(v) ? ""
                                                : "must be auto, y/m/d, m/d/y or d/m/y (or spelt as a header does: "
                                                  "MM/DD/YYYY, yyyy-mm-dd; got '" +
                                                      v + "')";
}

// SDI-12 addresses are one printable character: 0–9, then A–Z and a–z.
std::string sdi12_address(const std::string& v) {
  const char a = v.empty() ? '\0' : v[0];
  const bool ok = v.size() == 1 && ((a >= '0' && a <= '9') || (a >= 'A' && a <= 'Z') || (a >= 'a' && a <= 'z'));
  return ok ? "" : "must be one character 0-9, A-Z or a-z (got '" + v + "')";
}

YamlNode element(const YamlNode& list, std::size_t i) {
  return {list.node[i], list.file, list.path + "[" + std::to_string(i) + "]"};
}

// `columns: [{name: Temp, unit: C}, …]`; the unit may be left out (pH has none).
std::vector<ColumnSpec> columns_from_yaml(const YamlNode& list) {
  if (!list.defined()) return {};
  if (!list.node.IsSequence() || list.node.size() == 0) list.fail("expected a non-empty list of {name, unit}");
  std::vector<ColumnSpec> columns;
  for (std::size_t i = 0; i < list.node.size(); ++i) {
    const YamlNode entry = element(list, i);
    if (!entry.node.IsMap()) entry.fail("expected a mapping {name: …, unit: …}");
    Params p(entry);
    ColumnSpec c;
    c.name = p.require<std::string>("name", [](const std::string& n) {
      return n.find_first_not_of(" \t") == std::string::npos ? "must not be empty" : "";
    });
    c.unit = p.get<std::string>("unit", "");
    p.finish();
    columns.push_back(std::move(c));
  }
  return columns;
}

// `lag_s: {do_concentration: 8, …}`: keys are normalised names (or the names of the
// configured unknown columns), so that a typo is an error rather than a silent no-op.
std::map<std::string, TimeNs, std::less<>> lags_from_yaml(const YamlNode& node,
                                                          const std::vector<ColumnSpec>& columns) {
  std::map<std::string, TimeNs, std::less<>> lags;
  if (!node.defined()) return lags;
  if (!node.node.IsMap()) node.fail("expected a mapping {parameter_name: seconds}");
  std::vector<std::string> names = normalised_parameter_names();
  for (const auto& c : columns) names.push_back(map_column(c).name);
  Params p(node);
  for (auto it = node.node.begin(); it != node.node.end(); ++it) {
    const std::string key = it->first.Scalar();
    if (std::find(names.begin(), names.end(), key) == names.end()) {
      const std::string hint = closest_match(key, names);
      YamlNode{it->first, node.file, node.path}.fail(
          "unknown parameter '" + key + "'" +
          (hint.empty() ? " (use the normalised names, e.g. do_concentration)" : " (did you mean '" + hint + "'?)"));
    }
    lags[key] = seconds_to_ns(p.require<double>(key, delay_s));
  }
  p.finish();
  return lags;
}

}  // namespace

YsiConfig ysi_config_from_yaml(const YamlNode& params) {
  YsiConfig c;
  Params p(params);
  const bool sdi12 = p.get<std::string>("format", "six_series", one_of({"six_series", "sdi12"})) == "sdi12";
  c.format = sdi12 ? YsiFormat::sdi12 : YsiFormat::six_series;

  const YamlNode address = p.at("address");
  if (address.defined()) {
    if (!sdi12) address.fail("applies to format: sdi12 only");
    c.address = p.get<std::string>("address", "0", sdi12_address)[0];
  }

  const YamlNode columns = p.at("columns");
  c.columns = columns_from_yaml(columns);
  if (sdi12 && c.columns.empty()) p.missing("columns");  // D responses carry values only
  if (sdi12 && c.columns.size() > kMaxSdi12Values) columns.fail("an aM! measurement returns at most 9 values");
  std::vector<std::string> seen;
  bool has_date = false, has_time = false;
  for (std::size_t i = 0; i < c.columns.size(); ++i) {
    const ColumnMapping m = map_column(c.columns[i]);
    has_date = has_date || m.role == ColumnRole::date || m.role == ColumnRole::datetime;
    has_time = has_time || m.role == ColumnRole::time || m.role == ColumnRole::datetime;
    if (sdi12 && m.role != ColumnRole::parameter)
      element(columns, i).fail("SDI-12 values are numbers: no Date or Time column");
    if (m.role == ColumnRole::parameter && std::find(seen.begin(), seen.end(), m.name) != seen.end())
      element(columns, i).fail("a second column for parameter '" + m.name + "'");
    seen.push_back(m.name);
  }

  const YamlNode date_order = p.at("date_order");
  if (date_order.defined() && sdi12) date_order.fail("applies to format: six_series only");
  const auto order = p.get<std::string>("date_order", "auto", one_of_date_orders);
  if (order != "auto") c.date_order = date_order_from_text(order);

  const YamlNode time_source = p.at("time_source");
  const bool sonde_time = p.get<std::string>("time_source", "receive", one_of({"receive", "sonde"})) == "sonde";
  if (sonde_time && sdi12) time_source.fail("sonde time needs Date/Time columns: six_series only");
  c.time_source = sonde_time ? TimeSource::sonde : TimeSource::receive;
  if (sonde_time && !c.columns.empty() && !(has_date && has_time))
    columns.fail("time_source: sonde needs a Date and a Time column");

  const YamlNode offset = p.at("utc_offset_h");
  if (offset.defined() && !sonde_time) offset.fail("applies to time_source: sonde only");
  c.utc_offset_ns =
      seconds_to_ns(p.get("utc_offset_h", 0.0, in_range(-kMaxUtcOffsetH, kMaxUtcOffsetH, "hours")) * 3600.0);

  // The sonde's own time stamps the sample itself: no output delay to take off.
  const YamlNode latency = p.at("latency_ms");
  if (latency.defined() && sonde_time) latency.fail("applies to time_source: receive only");
  c.latency_ns = seconds_to_ns(p.get("latency_ms", 0.0, delay_ms) / 1000.0);
  c.lag_ns = lags_from_yaml(p.at("lag_s"), c.columns);
  p.finish();
  return c;
}

}  // namespace sf
