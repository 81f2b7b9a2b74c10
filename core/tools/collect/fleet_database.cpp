#include "collect/fleet_database.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

namespace sf {

namespace {

std::string qualified(const std::string& schema, FleetTable table) {
  return PgConnection::quote_identifier(schema) + "." + table_spec(table).name;
}

std::string insert_sql(const std::string& schema, const FleetRow& row) {
  const FleetTableSpec& spec = table_spec(row.table);
  std::string names, placeholders, key;
  int n = 0;
  auto add = [&](const std::string& quoted) {
    names += (n == 0 ? "" : ", ") + quoted;
    placeholders += fmt::format("{}${}", n == 0 ? "" : ", ", n + 1);
    ++n;
  };
  for (const FleetColumn& c : spec.columns) add(c.name);
  for (const auto& [name, value] : row.parameters) add(PgConnection::quote_identifier(name));
  for (const char* k : spec.key) key += (key.empty() ? "" : ", ") + std::string(k);
  return fmt::format("INSERT INTO {} ({}) VALUES ({}) ON CONFLICT ({}) DO NOTHING", qualified(schema, row.table), names,
                     placeholders, key);
}

std::vector<PgValue> parameters_of(const FleetRow& row) {
  std::vector<PgValue> values = row.values;
  for (const auto& [name, value] : row.parameters) values.push_back(sql_double(value));
  return values;
}

}  // namespace

FleetDatabase::FleetDatabase(const std::string& conninfo, std::string schema)
    : connection_(conninfo), schema_(std::move(schema)) {
  for (const std::string& sql : schema_statements(schema_)) connection_.execute(sql);
  const PgRows known = connection_.query(
      "SELECT table_name, column_name FROM information_schema.columns WHERE table_schema = $1", {schema_});
  for (const FleetTable table : all_fleet_tables())
    for (const auto& r : known.rows)
      if (r[0] == table_spec(table).name) columns_[table].insert(*r[1]);
}

void FleetDatabase::add_missing_columns(const std::vector<FleetRow>& rows) {
  // Outside the batch's transaction: a batch rolled back must not take a column
  // away that the cache says is there.
  for (const FleetRow& row : rows)
    for (const auto& [name, value] : row.parameters) {
      auto& columns = columns_[row.table];
      if (columns.count(name)) continue;
      connection_.execute(fmt::format("ALTER TABLE {} ADD COLUMN IF NOT EXISTS {} double precision",
                                      qualified(schema_, row.table), PgConnection::quote_identifier(name)));
      spdlog::info("{}: new column {}.{}", connection_.describe(), table_spec(row.table).name, name);
      columns.insert(name);
    }
}

const std::string& FleetDatabase::statement_for(const FleetRow& row) {
  std::string signature = table_spec(row.table).name;
  for (const auto& [name, value] : row.parameters) signature += "|" + name;
  auto it = statements_.find(signature);
  if (it != statements_.end()) return it->second;
  const std::string name = fmt::format("fleet_insert_{}", statements_.size());
  connection_.prepare(name, insert_sql(schema_, row), static_cast<int>(row.values.size() + row.parameters.size()));
  return statements_.emplace(signature, name).first->second;
}

bool FleetDatabase::write_one(const FleetRow& row) {
  return connection_.execute_prepared(statement_for(row), parameters_of(row)) == 1;
}

FleetWriteCounts FleetDatabase::write(const std::vector<FleetRow>& rows) {
  FleetWriteCounts counts;
  if (rows.empty()) return counts;
  add_missing_columns(rows);
  // Statements are prepared before BEGIN: a failed PREPARE inside the
  // transaction would abort the whole batch.
  for (const FleetRow& row : rows) statement_for(row);
  try {
    connection_.execute("BEGIN");
    for (const FleetRow& row : rows) ++(write_one(row) ? counts.inserted : counts.duplicates);
    connection_.execute("COMMIT");
    return counts;
  } catch (const PgError& e) {
    if (e.connection_lost()) throw;
    connection_.execute("ROLLBACK");
    if (rows.size() == 1) {
      spdlog::error("a {} row refused and left out: {}", table_spec(rows[0].table).name, e.what());
      return FleetWriteCounts{0, 0, 1};
    }
  }
  // One row was refused: write them one by one (each its own transaction), so
  // only that one is left out.
  counts = {};
  for (const FleetRow& row : rows) counts += write({row});
  return counts;
}

}  // namespace sf
