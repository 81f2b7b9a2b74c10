#include "collect/fleet_schema.hpp"

#include <array>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace sf {

namespace {

// A georeferenced record's columns: the GeoPackage's, plus the vessel and where
// the row came from ("dds" or "backfill <file>").
std::vector<FleetColumn> placed_record_columns() {
  return {{"vessel", "text NOT NULL"},
          {"sensor", "text NOT NULL"},
          {"t_ns", "bigint NOT NULL"},
          {"seq", "bigint"},
          {"filter", "text"},
          {"lat_deg", "double precision"},
          {"lon_deg", "double precision"},
          {"height_m", "double precision"},
          {"sigma_north_m", "double precision"},
          {"sigma_east_m", "double precision"},
          {"sigma_down_m", "double precision"},
          {"h95_m", "double precision"},
          {"v95_m", "double precision"},
          {"iho_s44_order", "text"},
          {"flags", "integer"},
          {"flags_text", "text"},
          {"source", "text"}};
}

const std::array<FleetTableSpec, 6>& specs() {
  static const std::array<FleetTableSpec, 6> kSpecs = {{
      {FleetTable::samples, "samples", placed_record_columns(), {"vessel", "sensor", "t_ns"}, true, true},
      {FleetTable::soundings, "soundings", placed_record_columns(), {"vessel", "sensor", "t_ns"}, true, true},
      {FleetTable::track,
       "track",
       {{"vessel", "text NOT NULL"},
        {"filter", "text NOT NULL"},
        {"t_ns", "bigint NOT NULL"},
        {"lat_deg", "double precision"},
        {"lon_deg", "double precision"},
        {"height_m", "double precision"},
        {"v_north_mps", "double precision"},
        {"v_east_mps", "double precision"},
        {"v_down_mps", "double precision"},
        {"yaw_deg", "double precision"},
        {"h95_m", "double precision"},
        {"v95_m", "double precision"},
        {"status", "bigint"},
        {"source", "text"}},
       {"vessel", "filter", "t_ns"},
       true,
       false},
      {FleetTable::sensor_health,
       "sensor_health",
       {{"vessel", "text NOT NULL"},
        {"sensor", "text NOT NULL"},
        {"t_ns", "bigint NOT NULL"},
        {"state", "text"},
        {"rate_hz", "double precision"},
        {"age_s", "double precision"},
        {"messages", "bigint"},
        {"bytes", "bigint"},
        {"parse_errors", "bigint"},
        {"dropped", "bigint"},
        {"reconnects", "bigint"}},
       {"vessel", "sensor", "t_ns"}},
      {FleetTable::filter_health,
       "filter_health",
       {{"vessel", "text NOT NULL"},
        {"filter", "text NOT NULL"},
        {"t_ns", "bigint NOT NULL"},
        {"last_state_t_ns", "bigint"},
        {"states_out", "bigint"},
        {"failures", "bigint"},
        {"status", "bigint"},
        {"dead_reckoning", "boolean"},
        {"faulty_inputs", "bigint"},
        {"position_cov_trace_m2", "double precision"},
        {"h95_m", "double precision"},
        {"resets", "bigint"},
        {"last_reset_reason", "text"}},
       {"vessel", "filter", "t_ns"}},
      {FleetTable::output_health,
       "output_health",
       {{"vessel", "text NOT NULL"},
        {"output", "text NOT NULL"},
        {"t_ns", "bigint NOT NULL"},
        {"state", "text"},
        {"written", "bigint"},
        {"held", "bigint"},
        {"lost", "bigint"},
        {"dropped", "bigint"},
        {"errors", "bigint"},
        {"last_error", "text"}},
       {"vessel", "output", "t_ns"}},
  }};
  return kSpecs;
}

constexpr std::array kTables{FleetTable::samples,       FleetTable::soundings,     FleetTable::track,
                             FleetTable::sensor_health, FleetTable::filter_health, FleetTable::output_health};

std::string join(const std::vector<const char*>& names) {
  std::string out;
  for (const char* n : names) out += (out.empty() ? "" : ", ") + std::string(n);
  return out;
}

}  // namespace

const FleetTableSpec& table_spec(FleetTable table) { return specs().at(static_cast<std::size_t>(table)); }

std::span<const FleetTable> all_fleet_tables() { return kTables; }

std::vector<std::string> schema_statements(const std::string& schema) {
  const std::string s = PgConnection::quote_identifier(schema);
  std::vector<std::string> out = {"CREATE EXTENSION IF NOT EXISTS postgis", "CREATE SCHEMA IF NOT EXISTS " + s};
  for (const FleetTable table : kTables) {
    const FleetTableSpec& spec = table_spec(table);
    std::string columns;
    for (const FleetColumn& c : spec.columns) columns += fmt::format("  {} {},\n", c.name, c.sql_type);
    // to_timestamp(double precision) and the PostGIS constructors are immutable,
    // as a generated column requires; a NULL coordinate gives a NULL geometry.
    columns +=
        "  t timestamptz GENERATED ALWAYS AS (to_timestamp(t_ns::double precision / 1e9::double precision)) STORED,\n";
    if (spec.has_position)
      columns +=
          "  geom geometry(PointZ, 4326) GENERATED ALWAYS AS "
          "(ST_SetSRID(ST_MakePoint(lon_deg, lat_deg, height_m), 4326)) STORED,\n";
    columns += "  collected_at timestamptz NOT NULL DEFAULT now(),\n";
    out.push_back(fmt::format("CREATE TABLE IF NOT EXISTS {}.{} (\n{}  PRIMARY KEY ({}))", s, spec.name, columns,
                              join(spec.key)));
    out.push_back(fmt::format("CREATE INDEX IF NOT EXISTS {0}_t_idx ON {1}.{0} (t)", spec.name, s));
    if (spec.has_position)
      out.push_back(fmt::format("CREATE INDEX IF NOT EXISTS {0}_geom_idx ON {1}.{0} USING gist (geom)", spec.name, s));
  }
  // The track as lines for QGIS: one per run of states without a gap over 30 s.
  out.push_back(fmt::format(
      "CREATE OR REPLACE VIEW {0}.track_lines AS\n"
      "WITH marked AS (\n"
      "  SELECT vessel, filter, t_ns, geom,\n"
      "         CASE WHEN t_ns - lag(t_ns) OVER w <= 30000000000 THEN 0 ELSE 1 END AS starts\n"
      "  FROM {0}.track WHERE geom IS NOT NULL WINDOW w AS (PARTITION BY vessel, filter ORDER BY t_ns)),\n"
      "runs AS (\n"
      "  SELECT *, sum(starts) OVER (PARTITION BY vessel, filter ORDER BY t_ns) AS run FROM marked)\n"
      "SELECT vessel, filter, run, to_timestamp(min(t_ns) / 1e9) AS t_start, to_timestamp(max(t_ns) / 1e9) AS t_end,\n"
      "       ST_MakeLine(geom ORDER BY t_ns)::geometry(LineStringZ, 4326) AS geom\n"
      "FROM runs GROUP BY vessel, filter, run HAVING count(*) > 1",
      s));
  return out;
}

std::string parameter_column(FleetTable table, const std::string& geopackage_column) {
  std::string name = geopackage_column;
  for (const FleetColumn& c : table_spec(table).columns)
    if (name == c.name) name = "param_" + name;
  for (const char* made : {"t", "geom", "collected_at"})
    if (name == made) name = "param_" + name;
  constexpr std::size_t kMaxIdentifier = 63;
  if (name.size() > kMaxIdentifier) {
    // FNV-1a: the same name gives the same column on every machine and version.
    std::uint32_t h = 2166136261u;
    for (const char c : name) h = (h ^ static_cast<unsigned char>(c)) * 16777619u;
    const std::string hash = fmt::format("_{:08x}", h);
    name = name.substr(0, kMaxIdentifier - hash.size()) + hash;
  }
  return name;
}

PgValue sql_double(double v) {
  if (!std::isfinite(v)) return std::nullopt;
  return fmt::format("{:.17g}", v);
}
PgValue sql_integer(std::int64_t v) { return std::to_string(v); }
PgValue sql_text(const std::string& s) { return s; }
PgValue sql_bool(bool b) { return b ? "true" : "false"; }

}  // namespace sf
