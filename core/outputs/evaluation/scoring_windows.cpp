#include "evaluation/scoring_windows.hpp"

#include <charconv>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace sf {

namespace {

double number(std::string_view text, const std::string& what) {
  double v = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || end != text.data() + text.size() || !std::isfinite(v))
    throw std::invalid_argument(what + ": '" + std::string(text) + "' is not a number");
  return v;
}

std::pair<std::string_view, std::string_view> halves(const std::string& text, const std::string& what) {
  const auto colon = text.find(':');
  if (colon == std::string::npos || text.find(':', colon + 1) != std::string::npos)
    throw std::invalid_argument(what + ": expected two values separated by ':', got '" + text + "'");
  const std::string_view all(text);
  return {all.substr(0, colon), all.substr(colon + 1)};
}

}  // namespace

TimeSpan parse_window(const std::string& text, TimeNs start_ns) {
  const auto [from, to] = halves(text, "--window");
  TimeSpan span{std::numeric_limits<TimeNs>::min(), std::numeric_limits<TimeNs>::max()};
  // Bounded so that the nanosecond conversion stays defined (a year is 3.2e7 s).
  const auto offset = [&](std::string_view v) {
    const double s = number(v, "--window");
    if (std::abs(s) > 1e9) throw std::invalid_argument("--window: " + std::string(v) + " s is out of range");
    return start_ns + seconds_to_ns(s);
  };
  if (!from.empty()) span.begin_ns = offset(from);
  if (!to.empty()) span.end_ns = offset(to);
  if (span.end_ns <= span.begin_ns) throw std::invalid_argument("--window: the end must come after the start");
  return span;
}

OutagePlan parse_outages(const std::string& text) {
  const auto [n, s] = halves(text, "--outages");
  const double count = number(n, "--outages");
  OutagePlan plan{static_cast<int>(count), number(s, "--outages")};
  if (count != plan.count || plan.count < 1 || plan.count > 1000)
    throw std::invalid_argument("--outages: the count must be a whole number from 1 to 1000");
  if (!(plan.seconds > 0) || plan.seconds > 1e6)
    throw std::invalid_argument("--outages: the length must be in (0, 1e6] s");
  return plan;
}

std::vector<TimeSpan> spread_outages(const OutagePlan& plan, TimeSpan span) {
  const double total_s = ns_to_seconds(span.end_ns - span.begin_ns);
  const double gap_s = (total_s - plan.count * plan.seconds) / (plan.count + 1);
  if (!(gap_s > 0))
    throw std::invalid_argument("--outages: " + std::to_string(plan.count) + " outages of " +
                                std::to_string(plan.seconds) + " s do not fit in the " + std::to_string(total_s) +
                                " s scored");
  std::vector<TimeSpan> out;
  for (int k = 0; k < plan.count; ++k) {
    const TimeNs begin = span.begin_ns + seconds_to_ns(gap_s * (k + 1) + plan.seconds * k);
    out.push_back({begin, begin + seconds_to_ns(plan.seconds)});
  }
  return out;
}

}  // namespace sf
