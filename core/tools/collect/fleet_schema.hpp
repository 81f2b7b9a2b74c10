#pragma once
// The fleet database's tables (PostgreSQL + PostGIS): what the shore collector
// writes and `seafuse report --database` reads. docs/fleet.md describes them.
//
// Every table is keyed by vessel, its source (sensor, filter or output) and a
// time in ns since the UTC epoch; an upsert on that key (ON CONFLICT DO NOTHING)
// is what makes a sample received twice — a history replayed after a restart,
// a GeoPackage loaded afterwards — one row. The time and the geometry are
// generated columns, so they always agree with t_ns and lat/lon/height.

#include <cstdint>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "collect/pg_connection.hpp"

namespace sf {

enum class FleetTable : std::uint8_t { samples, soundings, track, sensor_health, filter_health, output_health };

struct FleetColumn {
  const char* name;
  const char* sql_type;
};

struct FleetTableSpec {
  FleetTable table;
  const char* name;
  std::vector<FleetColumn> columns;  ///< what a row gives, in order (t, geom and collected_at are made)
  std::vector<const char*> key;
  bool has_position = false;    ///< lat_deg, lon_deg, height_m among the columns: a PointZ geometry
  bool has_parameters = false;  ///< a double precision column per parameter, added as they appear
};

const FleetTableSpec& table_spec(FleetTable table);
std::span<const FleetTable> all_fleet_tables();

/// A row to write: a value per column of its table (in table_spec order), and
/// the parameters (column name, value) of a sample or sounding.
struct FleetRow {
  FleetTable table = FleetTable::samples;
  std::vector<PgValue> values;
  std::vector<std::pair<std::string, double>> parameters;
  /// When the vessel published it (DDS source timestamp), ns since the UTC epoch;
  /// 0: unknown (a backfill). The collector's latency is measured from it.
  std::int64_t published_ns = 0;
};

/// The statements that make the schema, its tables, indexes and the track_lines
/// view when missing (all IF NOT EXISTS / OR REPLACE: run at every start).
std::vector<std::string> schema_statements(const std::string& schema);

/// A parameter's column name as PostgreSQL keeps it: the GeoPackage's name, with
/// "param_" before one that would collide with a fixed column, and cut to 63
/// bytes (PostgreSQL's limit) with a hash of the whole name when longer.
std::string parameter_column(FleetTable table, const std::string& geopackage_column);

// Values in PostgreSQL's text input syntax: NaN and infinities are NULL (no value).
PgValue sql_double(double v);
PgValue sql_integer(std::int64_t v);
PgValue sql_text(const std::string& s);
PgValue sql_bool(bool b);

}  // namespace sf
