#include "report/survey_lines.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include <fmt/format.h>

#include "sf/geodesy.hpp"
#include "sf/time.hpp"

namespace sf {

namespace {

// North and east metres from a to b (a plane tangent at a: lines are short).
std::pair<double, double> ne_between(const SurveyData::Sample& a, const SurveyData::Sample& b) {
  const double lat = deg_to_rad(a.lat_deg);
  const double north = deg_to_rad(b.lat_deg - a.lat_deg) * wgs84::meridian_radius_m(lat);
  const double east =
      deg_to_rad(std::remainder(b.lon_deg - a.lon_deg, 360.0)) * wgs84::prime_vertical_radius_m(lat) * std::cos(lat);
  return {north, east};
}

double wrap_180(double deg) { return std::remainder(deg, 360.0); }

// Each record's course over ground from its neighbours within the window;
// none where the boat covered less than the baseline.
std::vector<std::optional<double>> courses(const std::vector<const SurveyData::Sample*>& r, const LineOptions& o) {
  std::vector<std::optional<double>> out(r.size());
  std::size_t first = 0, last = 0;
  for (std::size_t i = 0; i < r.size(); ++i) {
    last = std::max(last, i);
    while (r[first]->t_s < r[i]->t_s - o.course_window_s) ++first;
    while (last + 1 < r.size() && r[last + 1]->t_s <= r[i]->t_s + o.course_window_s) ++last;
    const auto [north, east] = ne_between(*r[first], *r[last]);
    if (std::hypot(north, east) >= o.min_baseline_m) out[i] = rad_to_deg(std::atan2(east, north));
  }
  return out;
}

std::size_t order_index(const std::string& order) {
  for (std::size_t k = 0; k < kIhoOrderNames.size(); ++k)
    if (order == kIhoOrderNames[k]) return k;
  return kIhoOrderNames.size() - 1;
}

// A line being grown: its records and the running sums of its course's unit vector.
struct Growing {
  SurveyLine line;
  double sum_cos = 0, sum_sin = 0;
  const SurveyData::Sample* last = nullptr;

  double mean_course_deg() const { return rad_to_deg(std::atan2(sum_sin, sum_cos)); }
  void add(const SurveyData::Sample& s, double course_deg) {
    if (line.records == 0) line.start_s = s.t_s;
    if (last != nullptr) {
      const auto [north, east] = ne_between(*last, s);
      line.length_m += std::hypot(north, east);
    }
    line.end_s = s.t_s;
    ++line.records;
    ++line.by_order[order_index(s.iho_s44_order)];
    sum_cos += std::cos(deg_to_rad(course_deg));
    sum_sin += std::sin(deg_to_rad(course_deg));
    last = &s;
  }
};

}  // namespace

SurveyLines survey_lines(const std::vector<SurveyData::Sample>& records, const LineOptions& o) {
  std::vector<const SurveyData::Sample*> placed;
  for (const auto& r : records)
    if (r.has_fix && !r.iho_s44_order.empty()) placed.push_back(&r);
  std::stable_sort(placed.begin(), placed.end(), [](auto* a, auto* b) { return a->t_s < b->t_s; });
  const auto course = courses(placed, o);

  SurveyLines out;
  Growing g;
  const auto close = [&] {
    if (g.line.records > 0 && g.line.end_s - g.line.start_s >= o.min_duration_s) {
      g.line.course_deg = std::fmod(g.mean_course_deg() + 360.0, 360.0);
      out.lines.push_back(g.line);
    } else {
      out.outside += g.line.records;
    }
    g = Growing{};
  };
  for (std::size_t i = 0; i < placed.size(); ++i) {
    const SurveyData::Sample& s = *placed[i];
    const bool continues = g.line.records > 0 && course[i] && s.t_s - g.last->t_s <= o.max_gap_s &&
                           std::abs(wrap_180(*course[i] - g.mean_course_deg())) <= o.course_tolerance_deg;
    if (!continues) close();
    if (!course[i]) {
      ++out.outside;  // stopped: on no line
      continue;
    }
    g.add(s, *course[i]);
  }
  close();
  return out;
}

std::string survey_lines_summary(const SurveyLines& found, const char* what) {
  if (found.lines.empty()) return "";
  std::string md = fmt::format(
      "\n### IHO S-44 horizontal order of the {} line by line\n\n"
      "{} lines (runs of at least a minute on a steady course); {} {} in turns, stops and short runs are on none.\n\n",
      what, found.lines.size(), found.outside, what);
  md += "| line | start (UTC) | min | course | length | records |";
  for (const char* order : kIhoOrderNames) md += fmt::format(" {} |", order);
  md += "\n|---|---|---|---|---|---|";
  for (std::size_t k = 0; k < kIhoOrderNames.size(); ++k) md += "---|";
  md += "\n";
  for (std::size_t i = 0; i < found.lines.size(); ++i) {
    const SurveyLine& l = found.lines[i];
    md += fmt::format("| {} | {} | {:.1f} | {:.0f}° | {:.0f} m | {} |", i + 1,
                      format_iso8601(seconds_to_ns(l.start_s)).substr(0, 19), (l.end_s - l.start_s) / 60.0,
                      l.course_deg, l.length_m, l.records);
    for (const std::size_t n : l.by_order) md += fmt::format(" {:.0f} % |", 100.0 * n / l.records);
    md += "\n";
  }
  return md;
}

}  // namespace sf
