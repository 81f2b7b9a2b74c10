#include "sf/params.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace sf {

SourceMark YamlNode::mark() const {
  if (!defined() && absent_mark.line > 0) return absent_mark;
  SourceMark where{file, 0, 0};
  if (node) {
    const YAML::Mark m = node.Mark();
    if (m.line >= 0) {
      where.line = m.line + 1;
      where.column = m.column + 1;
    }
  }
  return where;
}

void YamlNode::fail(const std::string& message) const {
  throw ConfigError(mark(), path.empty() ? message : path + ": " + message);
}

std::string positive(const double& v) { return v > 0 ? "" : "must be greater than 0"; }
std::string non_negative(const double& v) { return v >= 0 ? "" : "must not be negative"; }
std::string probability(const double& v) {
  return v > 0 && v < 1 ? "" : "must be a probability strictly between 0 and 1";
}

std::string gate_probability(const double& v) {
  return v == 0 || (v > 0 && v < 1) ? "" : "must be 0 (no gate) or a probability in (0, 1)";
}

namespace {
std::string number_text(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}
}  // namespace

Check<double> in_range(double lo, double hi, std::string unit) {
  return [lo, hi, unit = std::move(unit)](const double& v) -> std::string {
    if (std::isfinite(v) && v >= lo && v <= hi) return "";
    return "must be within [" + number_text(lo) + ", " + number_text(hi) + "]" + (unit.empty() ? "" : " " + unit) +
           " (got " + number_text(v) + ")";
  };
}

Check<std::string> one_of(std::vector<std::string> choices) {
  return [choices = std::move(choices)](const std::string& v) -> std::string {
    for (const auto& c : choices)
      if (v == c) return "";
    std::string list;
    for (std::size_t i = 0; i < choices.size(); ++i)
      list += (i == 0 ? "" : i + 1 == choices.size() ? " or " : ", ") + choices[i];
    const std::string hint = closest_match(v, choices);
    return "must be " + list + " (got '" + v + "'" + (hint.empty() ? "" : "; did you mean '" + hint + "'?") + ")";
  };
}

std::string delay_ms(const double& v) {
  if (!(v >= 0)) return non_negative(v);
  return v < 86'400'000.0 ? "" : "must be less than a day (86400000 ms)";
}

std::string delay_s(const double& v) {
  if (!(v >= 0)) return non_negative(v);
  return v < 86'400.0 ? "" : "must be less than a day (86400 s)";
}

Params::Params(YamlNode section) : section_(std::move(section)) {
  if (section_.defined() && !section_.node.IsMap()) section_.fail("expected a mapping of keys");
}

bool Params::has(std::string_view key) const {
  return section_.defined() && section_.node[std::string(key)].IsDefined();
}

YamlNode Params::at(std::string_view key) {
  read_.emplace(key);
  YamlNode child{YAML::Node(YAML::NodeType::Undefined), section_.file,
                 section_.path.empty() ? std::string(key) : section_.path + "." + std::string(key), section_.mark()};
  if (section_.defined()) {
    // Look up through a const node: operator[] on a non-const node would insert.
    const YAML::Node& map = section_.node;
    YAML::Node found = map[std::string(key)];
    if (found.IsDefined()) child.node = found;
  }
  return child;
}

void Params::finish() const {
  if (!section_.defined()) return;
  std::vector<std::string> known(read_.begin(), read_.end());
  for (auto it = section_.node.begin(); it != section_.node.end(); ++it) {
    const std::string key = it->first.Scalar();
    if (read_.contains(key)) continue;
    std::string message = "unknown key '" + key + "'";
    const std::string hint = closest_match(key, known);
    if (!hint.empty()) {
      message += " (did you mean '" + hint + "'?)";
    } else if (!known.empty()) {
      message += " (expected one of:";
      for (const auto& k : known) message += " " + k;
      message += ")";
    }
    YamlNode{it->first, section_.file, section_.path}.fail(message);
  }
}

void Params::missing(std::string_view key) const {
  if (section_.defined()) {
    for (auto it = section_.node.begin(); it != section_.node.end(); ++it) {
      const std::string unread = it->first.Scalar();
      if (read_.contains(unread) || closest_match(unread, {std::string(key)}).empty()) continue;
      YamlNode{it->first, section_.file, section_.path}.fail("unknown key '" + unread + "' (did you mean '" +
                                                             std::string(key) + "'?)");
    }
  }
  section_.fail("missing required key '" + std::string(key) + "'");
}

namespace {

std::string shown(const YAML::Node& node) {
  if (node.IsScalar()) return "'" + node.Scalar() + "'";
  if (node.IsSequence()) return "a list";
  if (node.IsMap()) return "a mapping";
  return "nothing";
}

double to_double(const YamlNode& n) {
  double value = 0;
  if (!n.node.IsScalar() || !YAML::convert<double>::decode(n.node, value) || !std::isfinite(value))
    n.fail("expected a finite number, got " + shown(n.node));
  return value;
}

}  // namespace

template <>
double Params::convert<double>(const YamlNode& n) {
  return to_double(n);
}

template <>
int Params::convert<int>(const YamlNode& n) {
  int value = 0;
  if (!n.node.IsScalar() || !YAML::convert<int>::decode(n.node, value))
    n.fail("expected a whole number, got " + shown(n.node));
  return value;
}

template <>
bool Params::convert<bool>(const YamlNode& n) {
  bool value = false;
  if (!n.node.IsScalar() || !YAML::convert<bool>::decode(n.node, value))
    n.fail("expected true or false, got " + shown(n.node));
  return value;
}

template <>
std::string Params::convert<std::string>(const YamlNode& n) {
  if (!n.node.IsScalar()) n.fail("expected a string, got " + shown(n.node));
  return n.node.Scalar();
}

namespace {

template <class T>
std::vector<T> to_vector(const YamlNode& n) {
  if (!n.node.IsSequence()) n.fail("expected a list, got " + shown(n.node));
  std::vector<T> out;
  for (std::size_t i = 0; i < n.node.size(); ++i) {
    out.push_back(Params::convert<T>(YamlNode{n.node[i], n.file, n.path + "[" + std::to_string(i) + "]"}));
  }
  return out;
}

}  // namespace

template <>
std::vector<double> Params::convert<std::vector<double>>(const YamlNode& n) {
  return to_vector<double>(n);
}

template <>
std::vector<std::string> Params::convert<std::vector<std::string>>(const YamlNode& n) {
  return to_vector<std::string>(n);
}

template <>
Eigen::Vector3d Params::convert<Eigen::Vector3d>(const YamlNode& n) {
  const auto values = to_vector<double>(n);
  if (values.size() != 3) n.fail("expected a list of 3 numbers, got " + std::to_string(values.size()));
  return {values[0], values[1], values[2]};
}

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

std::string closest_match(std::string_view word, const std::vector<std::string>& candidates) {
  std::string best;
  std::size_t best_distance = std::max<std::size_t>(2, word.size() / 3) + 1;
  for (const auto& c : candidates) {
    std::size_t d = edit_distance(word, c);
    // A candidate that extends the word ("lever_arm" → "lever_arm_m") is a likely typo too.
    if (c.starts_with(word) || word.starts_with(c)) d = std::min<std::size_t>(d, 2);
    if (d < best_distance) {
      best_distance = d;
      best = c;
    }
  }
  return best;
}

}  // namespace sf
