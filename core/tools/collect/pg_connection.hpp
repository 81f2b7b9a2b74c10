#pragma once
// One connection to PostgreSQL through libpq, the server's own client library.
// Text parameters only: every value goes through PQexecParams/PQexecPrepared as a
// bound parameter, never spliced into SQL.

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

struct pg_conn;
struct pg_result;

namespace sf {

/// A failed statement or connection. `connection_lost`: the server is gone (or
/// never answered) — retry on a new connection; otherwise the statement itself
/// was refused (a value the column cannot take) and retrying it fails again.
class PgError : public std::runtime_error {
 public:
  PgError(const std::string& what, bool connection_lost)
      : std::runtime_error(what), connection_lost_(connection_lost) {}
  bool connection_lost() const { return connection_lost_; }

 private:
  bool connection_lost_;
};

/// A bound parameter: text in PostgreSQL's input syntax, or NULL.
using PgValue = std::optional<std::string>;

/// A query's rows as text (NULL as std::nullopt).
struct PgRows {
  std::vector<std::string> columns;
  std::vector<std::vector<PgValue>> rows;
};

class PgConnection {
 public:
  /// `conninfo`: a libpq connection string ("host=/run/postgresql dbname=fleet")
  /// or URI. Throws PgError (connection_lost) when the server cannot be reached.
  explicit PgConnection(const std::string& conninfo);
  ~PgConnection();
  PgConnection(const PgConnection&) = delete;
  PgConnection& operator=(const PgConnection&) = delete;

  /// Runs statements without parameters (DDL, BEGIN, COMMIT).
  void execute(const std::string& sql);
  /// Runs one statement with parameters; returns the rows it changed.
  std::uint64_t execute(const std::string& sql, const std::vector<PgValue>& params);
  PgRows query(const std::string& sql, const std::vector<PgValue>& params = {});

  /// Prepares `sql` once under `name`; run it with execute_prepared.
  void prepare(const std::string& name, const std::string& sql, int n_params);
  std::uint64_t execute_prepared(const std::string& name, const std::vector<PgValue>& params);

  /// "host … db …" for messages (never the password).
  const std::string& describe() const { return description_; }
  /// An identifier quoted for SQL ("name" with inner quotes doubled).
  static std::string quote_identifier(const std::string& name);

 private:
  pg_result* check(pg_result* result, const std::string& what);

  pg_conn* conn_ = nullptr;
  std::string description_;
};

}  // namespace sf
