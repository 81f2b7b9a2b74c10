#pragma once
// Small readers shared by the vessel file's sections: paths relative to the
// vessel file, one-of-these choices with "did you mean", names, topic names, lists.

#include <algorithm>
#include <filesystem>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#include "sf/params.hpp"

namespace sf::config {

inline std::filesystem::path resolve(const std::filesystem::path& base_dir, const std::string& p) {
  std::filesystem::path path(p);
  return path.is_absolute() ? path : (base_dir / path).lexically_normal();
}

template <class Enum>
Enum choose(const YamlNode& node, const std::string& value, const std::vector<std::pair<std::string, Enum>>& choices) {
  std::vector<std::string> names;
  for (const auto& [name, e] : choices) {
    if (name == value) return e;
    names.push_back(name);
  }
  std::string message = "unknown value '" + value + "'";
  const std::string hint = closest_match(value, names);
  if (!hint.empty()) {
    message += " (did you mean '" + hint + "'?)";
  } else {
    message += " (expected one of:";
    for (const auto& n : names) message += " " + n;
    message += ")";
  }
  node.fail(message);
}

/// Reads `key` (when present) as one of `choices`, else returns `fallback`.
template <class Enum>
Enum choose_key(Params& p, const std::string& key, Enum fallback,
                const std::vector<std::pair<std::string, Enum>>& choices) {
  const YamlNode node = p.at(key);
  if (!node.defined()) return fallback;
  return choose(node, Params::convert<std::string>(node), choices);
}

// Names are checked with loops, not std::regex: libstdc++'s matcher recurses once per
// character, so a 50 000-character vessel name overflowed the stack (found with the
// vessel_config fuzz target). Both patterns are ASCII: [A-Za-z], [0-9].
inline bool is_letter(char c) { return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z'); }
inline bool is_digit(char c) { return c >= '0' && c <= '9'; }

// [A-Za-z][A-Za-z0-9_-]*
inline std::string check_name(const std::string& name) {
  const bool ok = !name.empty() && is_letter(name.front()) && std::all_of(name.begin() + 1, name.end(), [](char c) {
    return is_letter(c) || is_digit(c) || c == '_' || c == '-';
  });
  return ok ? ""
            : "must start with a letter and hold only letters, "
              "digits, '_' and '-'";
}

// DDS topic names (OMG DDS 1.4, §2.2.2.3.2 TOPIC_NAME): [A-Za-z_/][A-Za-z0-9_/]*.
// Fast DDS accepts more (a '-'), but other vendors refuse such a topic outright.
inline std::string check_topic(const std::string& name) {
  const auto topic_char = [](char c) { return is_letter(c) || c == '_' || c == '/'; };
  const bool ok = !name.empty() && topic_char(name.front()) &&
                  std::all_of(name.begin() + 1, name.end(), [&](char c) { return topic_char(c) || is_digit(c); });
  return ok ? ""
            : "is not a portable DDS topic name: use letters, digits, '_' "
              "and '/' only (Cyclone DDS and ROS 2 refuse '-')";
}

// The non-throwing is_regular_file: a path the system refuses to look up (a name over
// 255 bytes: ENAMETOOLONG, found with the vessel_config fuzz target) is no file either.
// The throwing overload escaped the loader as std::filesystem::filesystem_error
// instead of a ConfigError.
inline bool is_file(const std::filesystem::path& path) {
  std::error_code error;
  return std::filesystem::is_regular_file(path, error);
}

inline std::string check_port(const int& port) {
  return port > 0 && port < 65536 ? "" : "must be a port number in 1..65535";
}

template <class T, class Read>
std::vector<T> read_list(YamlNode node, Read read) {
  std::vector<T> out;
  if (!node.defined()) return out;
  if (!node.node.IsSequence()) node.fail("expected a list");
  for (std::size_t i = 0; i < node.node.size(); ++i) {
    out.push_back(read(YamlNode{node.node[i], node.file, node.path + "[" + std::to_string(i) + "]"}));
  }
  return out;
}

}  // namespace sf::config
