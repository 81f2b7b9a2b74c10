#include "survey/clock_offset.hpp"

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include <fmt/format.h>

namespace sf {

namespace {

double median(std::vector<double> v) {
  const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  if (v.size() % 2 == 1) return *mid;
  return 0.5 * (*mid + *std::max_element(v.begin(), mid));
}

}  // namespace

std::string values_key(const std::map<std::string, double>& values) {
  std::string key;
  // %a: the double's exact bits, so equal values give equal keys and no others do.
  for (const auto& [name, value] : values) key += fmt::format("{}={:a};", name, value);
  return key;
}

std::optional<ClockOffsetEstimate> estimate_clock_offset(const std::vector<TimedValues>& logged,
                                                         const std::vector<TimedValues>& live) {
  std::unordered_map<std::string, std::vector<TimeNs>> live_by_values;
  for (const auto& s : live) live_by_values[values_key(s.values)].push_back(s.t_ns);
  std::vector<double> votes;
  for (const auto& s : logged) {
    const auto it = live_by_values.find(values_key(s.values));
    // Several live samples with these values (a still probe): no telling which.
    if (it == live_by_values.end() || it->second.size() != 1) continue;
    votes.push_back(ns_to_seconds(s.t_ns - it->second.front()));
  }
  if (votes.empty()) return std::nullopt;
  ClockOffsetEstimate e;
  e.offset_s = median(votes);
  std::vector<double> deviations;
  for (const double v : votes) deviations.push_back(std::abs(v - e.offset_s));
  e.spread_s = median(deviations);
  e.votes = votes.size();
  return e;
}

}  // namespace sf
