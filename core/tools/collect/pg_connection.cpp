#include "collect/pg_connection.hpp"

#include <libpq-fe.h>
#include <spdlog/spdlog.h>

namespace sf {

namespace {

struct ResultGuard {
  PGresult* r;
  ~ResultGuard() { PQclear(r); }
};

std::vector<const char*> pointers(const std::vector<PgValue>& params) {
  std::vector<const char*> out;
  out.reserve(params.size());
  for (const auto& p : params) out.push_back(p ? p->c_str() : nullptr);
  return out;
}

std::uint64_t changed_rows(PGresult* r) {
  const char* n = PQcmdTuples(r);
  return (n && *n) ? std::stoull(n) : 0;
}

}  // namespace

PgConnection::PgConnection(const std::string& conninfo) {
  conn_ = PQconnectdb(conninfo.c_str());
  if (conn_ == nullptr) throw PgError("PostgreSQL: out of memory connecting", true);
  const char* host = PQhost(conn_);
  const char* db = PQdb(conn_);
  description_ = std::string("PostgreSQL ") + (db ? db : "?") + " on " + (host ? host : "?");
  if (PQstatus(conn_) != CONNECTION_OK) {
    const std::string message = PQerrorMessage(conn_);
    PQfinish(conn_);
    conn_ = nullptr;
    throw PgError(description_ + ": cannot connect: " + message, true);
  }
  // The server's NOTICEs ("… already exists, skipping") go to the debug log, not stderr.
  PQsetNoticeProcessor(
      conn_, [](void*, const char* message) { spdlog::debug("PostgreSQL: {}", message); }, nullptr);
}

PgConnection::~PgConnection() {
  if (conn_) PQfinish(conn_);
}

PGresult* PgConnection::check(PGresult* r, const std::string& what) {
  const ExecStatusType status = r ? PQresultStatus(r) : PGRES_FATAL_ERROR;
  if (status == PGRES_COMMAND_OK || status == PGRES_TUPLES_OK) return r;
  std::string message = r ? PQresultErrorMessage(r) : PQerrorMessage(conn_);
  while (!message.empty() && message.back() == '\n') message.pop_back();
  PQclear(r);
  const bool lost = PQstatus(conn_) == CONNECTION_BAD;
  throw PgError(description_ + ": " + what + ": " + message, lost);
}

void PgConnection::execute(const std::string& sql) { ResultGuard r{check(PQexec(conn_, sql.c_str()), sql)}; }

std::uint64_t PgConnection::execute(const std::string& sql, const std::vector<PgValue>& params) {
  const auto values = pointers(params);
  ResultGuard r{check(
      PQexecParams(conn_, sql.c_str(), static_cast<int>(values.size()), nullptr, values.data(), nullptr, nullptr, 0),
      sql)};
  return changed_rows(r.r);
}

PgRows PgConnection::query(const std::string& sql, const std::vector<PgValue>& params) {
  const auto values = pointers(params);
  ResultGuard r{check(
      PQexecParams(conn_, sql.c_str(), static_cast<int>(values.size()), nullptr, values.data(), nullptr, nullptr, 0),
      sql)};
  PgRows out;
  const int n_fields = PQnfields(r.r), n_rows = PQntuples(r.r);
  for (int c = 0; c < n_fields; ++c) out.columns.emplace_back(PQfname(r.r, c));
  out.rows.resize(static_cast<std::size_t>(n_rows));
  for (int i = 0; i < n_rows; ++i)
    for (int c = 0; c < n_fields; ++c)
      out.rows[static_cast<std::size_t>(i)].push_back(PQgetisnull(r.r, i, c) ? PgValue{}
                                                                             : PgValue{PQgetvalue(r.r, i, c)});
  return out;
}

void PgConnection::prepare(const std::string& name, const std::string& sql, int n_params) {
  ResultGuard r{check(PQprepare(conn_, name.c_str(), sql.c_str(), n_params, nullptr), "prepare " + sql)};
}

std::uint64_t PgConnection::execute_prepared(const std::string& name, const std::vector<PgValue>& params) {
  const auto values = pointers(params);
  ResultGuard r{
      check(PQexecPrepared(conn_, name.c_str(), static_cast<int>(values.size()), values.data(), nullptr, nullptr, 0),
            "statement " + name)};
  return changed_rows(r.r);
}

std::string PgConnection::quote_identifier(const std::string& name) {
  std::string out = "\"";
  for (const char c : name) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

}  // namespace sf
