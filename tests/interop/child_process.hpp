#pragma once
// A child program whose standard output the test reads line by line (popen).

#include <cstdio>
#include <memory>
#include <string>
#include <vector>

namespace sf::test {

struct Child {
  explicit Child(const std::string& command) : pipe(popen(command.c_str(), "r"), pclose) {}
  /// One line (without the newline); empty at the end of the output.
  std::string line() {
    char buffer[1 << 16];
    if (!pipe || !fgets(buffer, sizeof buffer, pipe.get())) return {};
    std::string out(buffer);
    if (!out.empty() && out.back() == '\n') out.pop_back();
    return out;
  }
  /// Every remaining line, until the child exits.
  std::vector<std::string> lines() {
    std::vector<std::string> out;
    for (std::string l = line(); !l.empty(); l = line()) out.push_back(l);
    return out;
  }
  std::unique_ptr<FILE, int (*)(FILE*)> pipe;
};

}  // namespace sf::test
