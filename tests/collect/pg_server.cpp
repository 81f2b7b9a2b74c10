#include "pg_server.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <stdexcept>

#ifndef SF_PG_CLUSTER_SCRIPT
#error "SF_PG_CLUSTER_SCRIPT: the path of tests/support/pg_cluster.py"
#endif

namespace sf::test {

PgServer::PgServer() {
  int in[2], out[2];
  if (pipe(in) != 0 || pipe(out) != 0) throw std::runtime_error("pipe failed");
  pid_ = fork();
  if (pid_ < 0) throw std::runtime_error("fork failed");
  if (pid_ == 0) {
    dup2(in[0], STDIN_FILENO);
    dup2(out[1], STDOUT_FILENO);
    close(in[1]);
    close(out[0]);
    execlp("python3", "python3", SF_PG_CLUSTER_SCRIPT, "serve", static_cast<char*>(nullptr));
    _exit(127);
  }
  close(in[0]);
  close(out[1]);
  to_child_ = in[1];
  from_child_ = out[0];
  conninfo_ = read_line();
  read_line();  // its folder
  if (conninfo_.empty()) throw std::runtime_error("tests/support/pg_cluster.py could not start a server");
}

PgServer::~PgServer() {
  close(to_child_);  // the child stops the server and removes its folder
  int status = 0;
  waitpid(pid_, &status, 0);
  close(from_child_);
}

std::string PgServer::read_line() {
  std::string line;
  char c = 0;
  while (read(from_child_, &c, 1) == 1 && c != '\n') line += c;
  return line;
}

void PgServer::command(const char* line) {
  const std::string text = std::string(line) + "\n";
  if (write(to_child_, text.data(), text.size()) != static_cast<ssize_t>(text.size()))
    throw std::runtime_error("pg_cluster.py is gone");
  if (read_line() != "done") throw std::runtime_error(std::string("pg_cluster.py: ") + line + " failed");
}

void PgServer::crash() { command("stop"); }
void PgServer::restart() { command("start"); }

}  // namespace sf::test
