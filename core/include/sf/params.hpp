#pragma once
/// @file
/// Strict reading of a YAML mapping (a plugin's `params`, or any section of the
/// vessel file): every key read is checked for type, every key not read is an
/// error with a "did you mean" hint, and every error is a ConfigError that names
/// file:line:col.
///
/// Typical plugin use, in one `from_yaml()`:
/// ```
/// sf::Params p(setup.params);
/// cfg.sigma_m = p.get("sigma_m", 2.5, sf::positive);
/// cfg.port = p.require<std::string>("port");
/// p.finish();   // rejects any key not read above
/// ```

#include <functional>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include <yaml-cpp/yaml.h>
#include <Eigen/Core>

#include "sf/config_error.hpp"

namespace sf {

/// A YAML node with the file it came from, so that errors can name it.
struct YamlNode {
  YAML::Node node;
  std::string file;
  std::string path;  ///< dotted path from the document root, e.g. "sensors[0].params"
  /// Where to point when the node is absent: the mapping that should have held it.
  SourceMark absent_mark{};

  SourceMark mark() const;
  /// ConfigError at this node: "file:line:col: path: message".
  [[noreturn]] void fail(const std::string& message) const;
  bool defined() const { return node && node.IsDefined() && !node.IsNull(); }
};

/// Checks that a read value obeys a constraint; returns an error message or "".
template <class T>
using Check = std::function<std::string(const T&)>;

std::string positive(const double& v);
std::string non_negative(const double& v);
std::string probability(const double& v);  ///< in (0, 1)
/// An innovation gate's probability: 0 (no gate) or in (0, 1).
std::string gate_probability(const double& v);

/// Finite and within [lo, hi]: "must be within [lo, hi] <unit> (got v)".
Check<double> in_range(double lo, double hi, std::string unit = "");
/// Exactly one of `choices`: "must be a, b or c (got 'x')", with a "did you mean"
/// when `x` looks like a typo of one.
Check<std::string> one_of(std::vector<std::string> choices);
/// A sensor's delay (a latency, a response lag), in milliseconds or seconds: not
/// negative and less than a day. A day or more is no sensor delay but a mistake, and
/// refusing it keeps seconds_to_ns() and t_receive − delay far from overflow.
std::string delay_ms(const double& v);
std::string delay_s(const double& v);

class Params {
 public:
  /// `section` must be a mapping or absent/null (then every get() takes its default).
  explicit Params(YamlNode section);

  template <class T>
  T get(std::string_view key, T fallback, std::type_identity_t<Check<T>> check = {}) {
    auto value = optional<T>(key, std::move(check));
    return value ? *value : fallback;
  }

  template <class T>
  T require(std::string_view key, std::type_identity_t<Check<T>> check = {}) {
    auto value = optional<T>(key, std::move(check));
    if (!value) missing(key);
    return *value;
  }

  template <class T>
  std::optional<T> optional(std::string_view key, std::type_identity_t<Check<T>> check = {}) {
    YamlNode child = at(key);
    if (!child.defined()) return std::nullopt;
    T value = convert<T>(child);
    if (check) {
      std::string problem = check(value);
      if (!problem.empty()) child.fail(problem);
    }
    return value;
  }

  /// The child node (marked as read); undefined when absent.
  YamlNode at(std::string_view key);
  bool has(std::string_view key) const;
  const YamlNode& section() const { return section_; }

  /// Throws for the first key that no get/require/optional/at asked for.
  void finish() const;
  /// Throws "missing required key" — or, when an unread key in the section looks
  /// like a typo of it, "unknown key … (did you mean …)" at that key.
  [[noreturn]] void missing(std::string_view key) const;

  /// Converts a node to T (bool, int, double, std::string, std::vector of those,
  /// Eigen::Vector3d), or fails with a message that names the expected type.
  template <class T>
  static T convert(const YamlNode& node);

 private:
  YamlNode section_;
  std::set<std::string, std::less<>> read_;
};

/// Levenshtein distance, for "did you mean" hints.
std::size_t edit_distance(std::string_view a, std::string_view b);

/// The candidate closest to `word` if it is a plausible typo of it, else "".
std::string closest_match(std::string_view word, const std::vector<std::string>& candidates);

}  // namespace sf
