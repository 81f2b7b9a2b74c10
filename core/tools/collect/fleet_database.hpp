#pragma once
// Writes fleet rows into PostgreSQL: one transaction per batch, an upsert per row
// (ON CONFLICT DO NOTHING on the table's key), parameter columns added as new
// parameters appear. A batch is written again whole after a lost connection:
// rows already committed are then counted as duplicates, never doubled.

#include <cstdint>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "collect/fleet_schema.hpp"
#include "collect/pg_connection.hpp"

namespace sf {

struct FleetWriteCounts {
  std::uint64_t inserted = 0;
  std::uint64_t duplicates = 0;  ///< already there: the key existed
  std::uint64_t rejected = 0;    ///< refused by the server (logged with the reason)

  FleetWriteCounts& operator+=(const FleetWriteCounts& o) {
    inserted += o.inserted;
    duplicates += o.duplicates;
    rejected += o.rejected;
    return *this;
  }
};

class FleetDatabase {
 public:
  /// Connects and makes whatever of the schema is missing. Throws PgError.
  FleetDatabase(const std::string& conninfo, std::string schema);

  /// Writes `rows` in one transaction. Throws PgError with connection_lost() when
  /// the server went away: nothing of the batch is known to be committed, and
  /// writing it again on a new connection is safe. A row the server refuses is
  /// logged, counted and left out; the others are written.
  FleetWriteCounts write(const std::vector<FleetRow>& rows);

  PgConnection& connection() { return connection_; }
  const std::string& schema() const { return schema_; }

 private:
  void add_missing_columns(const std::vector<FleetRow>& rows);
  const std::string& statement_for(const FleetRow& row);
  bool write_one(const FleetRow& row);

  PgConnection connection_;
  std::string schema_;
  std::map<FleetTable, std::set<std::string>> columns_;  ///< what each table has now
  std::map<std::string, std::string> statements_;        ///< table and parameter columns → prepared name
};

}  // namespace sf
