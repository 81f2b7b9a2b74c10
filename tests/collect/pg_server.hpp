#pragma once
// A throwaway PostgreSQL + PostGIS server for a test: tests/support/pg_cluster.py
// in its `serve` mode, a child process that stops and removes the cluster when
// its standard input closes (so also when the test dies).

#include <string>

namespace sf::test {

class PgServer {
 public:
  PgServer();  ///< starts it; throws std::runtime_error when it cannot
  ~PgServer();
  PgServer(const PgServer&) = delete;
  PgServer& operator=(const PgServer&) = delete;

  const std::string& conninfo() const { return conninfo_; }
  void crash();    ///< stops it as in a crash (immediate mode)
  void restart();  ///< starts it again

 private:
  void command(const char* line);
  std::string read_line();

  int pid_ = -1;
  int to_child_ = -1, from_child_ = -1;
  std::string conninfo_;
};

}  // namespace sf::test
