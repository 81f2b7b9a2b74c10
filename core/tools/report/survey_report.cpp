#include "report/survey_report.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <limits>
#include <stdexcept>

#include <fmt/format.h>

#include "output/georeferenced_sample.hpp"
#include "report/survey_data.hpp"
#include "report/survey_lines.hpp"
#include "sf/geodesy.hpp"
#include "sf/time.hpp"

namespace sf {

namespace {

struct Range {
  double lo = std::numeric_limits<double>::infinity(), hi = -std::numeric_limits<double>::infinity();
  void add(double v) {
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  bool valid() const { return lo <= hi; }
  double span() const { return hi > lo ? hi - lo : 1.0; }
};

// Viridis, sampled at five points and interpolated: perceptually even, readable
// in grey and by most colour-blind readers.
std::string colour(double u) {
  static constexpr std::array<std::array<double, 3>, 5> kStops{
      {{68, 1, 84}, {59, 82, 139}, {33, 145, 140}, {94, 201, 98}, {253, 231, 37}}};
  u = std::isfinite(u) ? std::clamp(u, 0.0, 1.0) * 4.0 : 0.0;  // values 1e308 apart: a span of inf
  const int i = std::min(3, static_cast<int>(u));
  const double w = u - i;
  auto c = [&](int k) { return static_cast<int>(std::lround(kStops[i][k] + w * (kStops[i + 1][k] - kStops[i][k]))); };
  return fmt::format("#{:02x}{:02x}{:02x}", c(0), c(1), c(2));
}

// 1, 2 or 5 × 10^k: the nice number nearest below x.
double nice_below(double x) {
  const double p = std::pow(10.0, std::floor(std::log10(x)));
  for (double m : {5.0, 2.0, 1.0})
    if (m * p <= x) return m * p;
  return p;
}

std::string escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '<')
      out += "&lt;";
    else if (c == '>')
      out += "&gt;";
    else if (c == '&')
      out += "&amp;";
    else
      out += c;
  }
  return out;
}

// The soundings' section of the summary: how many, how many placed, and each
// column's range (depths below the transducer and the surface, their σ, the draft).
std::string soundings_summary(const SurveyData& data) {
  if (data.soundings.empty()) return "";
  std::map<std::string, Range> ranges;
  std::map<std::string, std::pair<double, long>> sums;
  long with_fix = 0;
  for (const auto& s : data.soundings) {
    with_fix += s.has_fix;
    for (const auto& [name, v] : s.values) {
      ranges[name].add(v);
      sums[name].first += v;
      ++sums[name].second;
    }
  }
  std::string md = fmt::format("\n## Soundings\n\n- {} soundings, of which {} ({:.1f} %) placed on a fix\n\n",
                               data.soundings.size(), with_fix, 100.0 * with_fix / data.soundings.size());
  md += "| column | unit | soundings | min | mean | max |\n|---|---|---|---|---|---|\n";
  for (const auto& c : data.sounding_columns) {
    if (!sums.count(c)) continue;
    const auto [name, unit] = parameter_label(c);
    md += fmt::format("| {} | {} | {} | {:.4g} | {:.4g} | {:.4g} |\n", name, unit, sums[c].second, ranges[c].lo,
                      sums[c].first / sums[c].second, ranges[c].hi);
  }
  return md;
}

// The share of a layer's placed records within each IHO S-44 order (the column
// the survey database writes from each record's h95 and depth).
std::string iho_s44_summary(const std::vector<SurveyData::Sample>& records, const char* what) {
  std::map<std::string, long> counts;
  long placed = 0;
  for (const auto& r : records) {
    if (!r.has_fix || r.iho_s44_order.empty()) continue;
    ++counts[r.iho_s44_order];
    ++placed;
  }
  if (placed == 0) return "";
  std::string md = fmt::format("\n### IHO S-44 horizontal order of the {} ({} placed)\n\n", what, placed);
  md += "| order | THU limit (95 %) | records | share |\n|---|---|---|---|\n";
  const std::pair<const char*, const char*> kOrders[] = {{"exclusive", "1 m"},
                                                         {"special", "2 m"},
                                                         {"1a/1b", "5 m + 5 % of depth"},
                                                         {"2", "20 m + 10 % of depth"},
                                                         {"none", "beyond order 2"}};
  for (const auto& [order, limit] : kOrders) {
    const long n = counts.count(order) ? counts[order] : 0;
    md += fmt::format("| {} | {} | {} | {:.1f} % |\n", order, limit, n, 100.0 * n / placed);
  }
  return md;
}

}  // namespace

std::pair<std::string, std::string> parameter_label(const std::string& column) {
  static const std::vector<std::pair<std::string, std::string>> kUnits{
      {"_uS_per_cm", "µS/cm"}, {"_mg_per_L", "mg/L"}, {"_ug_per_L", "µg/L"}, {"_g_per_L", "g/L"}, {"_degC", "°C"},
      {"_pct", "%"},           {"_pH", ""},           {"_NTU", "NTU"},       {"_FNU", "FNU"},     {"_RFU", "RFU"},
      {"_mV", "mV"},           {"_psia", "psia"},     {"_m", "m"},           {"_V", "V"}};
  std::string name = column, unit;
  for (const auto& [suffix, shown] : kUnits) {
    if (name.size() > suffix.size() && name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0) {
      name.erase(name.size() - suffix.size());
      unit = shown;
      break;
    }
  }
  std::replace(name.begin(), name.end(), '_', ' ');
  return {name, unit};
}

namespace {

// The column to colour by: the one asked for, else what a reader of a lake survey
// looks at first, else the first column with values.
// What the report is of, for messages: the file, or the vessel in the database.
std::string source_name(const ReportOptions& o) {
  return o.fleet ? "vessel '" + o.fleet->vessel + "' in the fleet database" : o.survey.string();
}

std::string choose_parameter(const SurveyData& data, const ReportOptions& options) {
  std::string parameter = options.parameter;
  if (parameter.empty()) {
    auto has_values = [&](const std::string& p) {
      return std::any_of(data.samples.begin(), data.samples.end(), [&](const auto& s) { return s.values.count(p); });
    };
    for (const char* preferred : {"temperature_degC", "turbidity_NTU", "do_concentration_mg_per_L"})
      if (parameter.empty() && has_values(preferred)) parameter = preferred;
    for (const auto& p : data.parameters)
      if (parameter.empty() && has_values(p)) parameter = p;
  }
  if (std::find(data.parameters.begin(), data.parameters.end(), parameter) == data.parameters.end())
    throw std::runtime_error(source_name(options) + ": no parameter column '" + parameter + "'");
  return parameter;
}

// Extent, time span, per-parameter ranges and means.
struct SurveyStats {
  Range lat, lon, time;
  std::map<std::string, Range> ranges;
  std::map<std::string, std::pair<double, long>> sums;
  long with_fix = 0;
  std::vector<std::string> plotted;  ///< the parameters with values, in the file's order
};

SurveyStats survey_stats(const SurveyData& data) {
  SurveyStats st;
  for (const auto& s : data.samples) {
    st.time.add(s.t_s);
    if (s.has_fix) {
      ++st.with_fix;
      st.lat.add(s.lat_deg);
      st.lon.add(s.lon_deg);
    }
    for (const auto& [name, v] : s.values) {
      st.ranges[name].add(v);
      st.sums[name].first += v;
      ++st.sums[name].second;
    }
  }
  for (const auto& seg : data.track)
    for (const auto& [x, y] : seg) {
      st.lon.add(x);
      st.lat.add(y);
    }
  for (const auto& p : data.parameters)
    if (st.ranges.count(p)) st.plotted.push_back(p);
  return st;
}

// Map panel: a local equirectangular projection in metres, aspect kept.
struct MapFrame {
  static constexpr double x = 60, y = 90, w = 640, h = 640;
  double lat0, lon0, m_per_deg_lat, m_per_deg_lon, width_m, height_m, scale;  // scale: px per metre

  explicit MapFrame(const SurveyStats& st)
      : lat0(0.5 * (st.lat.lo + st.lat.hi)),
        lon0(0.5 * (st.lon.lo + st.lon.hi)),
        m_per_deg_lat(deg_to_rad(1.0) * (wgs84::meridian_radius_m(deg_to_rad(lat0)))),
        m_per_deg_lon(deg_to_rad(1.0) * wgs84::prime_vertical_radius_m(deg_to_rad(lat0)) * std::cos(deg_to_rad(lat0))),
        width_m(std::max(1.0, st.lon.span() * m_per_deg_lon)),
        height_m(std::max(1.0, st.lat.span() * m_per_deg_lat)),
        scale(0.92 * std::min(w / width_m, h / height_m)) {}

  std::pair<double, double> px(double lon_deg, double lat_deg) const {
    return std::pair{x + w / 2 + (lon_deg - lon0) * m_per_deg_lon * scale,
                     y + h / 2 - (lat_deg - lat0) * m_per_deg_lat * scale};
  }
};

std::string svg_heading(const SurveyData& data, const SurveyStats& st, const std::string& title,
                        const std::string& parameter) {
  constexpr double W = 1400, H = 860;
  std::string svg;
  svg += fmt::format(
      R"(<svg xmlns="http://www.w3.org/2000/svg" width="{}" height="{}" viewBox="0 0 {} {}" font-family="DejaVu Sans, Helvetica, Arial, sans-serif">)"
      "\n",
      W, H, W, H);
  svg += fmt::format(R"(<rect width="{}" height="{}" fill="white"/>)"
                     "\n",
                     W, H);
  const auto pname = parameter_label(parameter).first;
  svg += fmt::format(R"(<text x="{}" y="40" font-size="22" font-weight="bold">{}</text>)"
                     "\n",
                     MapFrame::x, escape(title));
  svg += fmt::format(
      R"(<text x="{}" y="64" font-size="14" fill="#444">{} — {} · {} samples ({:.0f} % with a fix) · coloured by {}</text>)"
      "\n",
      MapFrame::x, format_iso8601(seconds_to_ns(st.time.lo)).substr(0, 19) + "Z",
      format_iso8601(seconds_to_ns(st.time.hi)).substr(11, 8) + "Z", data.samples.size(),
      100.0 * st.with_fix / data.samples.size(), escape(pname));
  return svg;
}

// The track, the samples coloured by the parameter, a scale bar and a north arrow.
std::string svg_map(const SurveyData& data, const MapFrame& map, const std::string& parameter, const Range& shown) {
  std::string svg;
  svg += fmt::format(R"(<rect x="{}" y="{}" width="{}" height="{}" fill="#eef4f8" stroke="#99a"/>)"
                     "\n",
                     MapFrame::x, MapFrame::y, MapFrame::w, MapFrame::h);
  for (const auto& seg : data.track) {
    std::string points;
    for (const auto& [x, y] : seg) {
      const auto [u, v] = map.px(x, y);
      points += fmt::format("{:.1f},{:.1f} ", u, v);
    }
    svg += fmt::format(R"(<polyline points="{}" fill="none" stroke="#8a8f98" stroke-width="1.2"/>)"
                       "\n",
                       points);
  }
  for (const auto& s : data.samples) {
    auto it = s.values.find(parameter);
    if (!s.has_fix || it == s.values.end()) continue;
    const auto [u, v] = map.px(s.lon_deg, s.lat_deg);
    const bool doubtful = s.flags & (kSampleExtrapolated | kSampleDeadReckoning | kSampleStateGap);
    svg += fmt::format(R"(<circle cx="{:.1f}" cy="{:.1f}" r="3.2" fill="{}"{}/>)"
                       "\n",
                       u, v, colour((it->second - shown.lo) / shown.span()),
                       doubtful ? R"( stroke="red" stroke-width="1")" : "");
  }
  const double bar_m = nice_below(map.width_m / 4);
  const double bx = MapFrame::x + 20, by = MapFrame::y + MapFrame::h - 24;
  svg += fmt::format(
      R"(<rect x="{}" y="{}" width="{:.1f}" height="6" fill="black"/><text x="{}" y="{}" font-size="13">{:g} m</text>)"
      "\n",
      bx, by, bar_m * map.scale, bx, by - 6, bar_m);
  svg += fmt::format(
      R"(<path d="M {0} {1} l 8 22 l -8 -6 l -8 6 z" fill="black"/><text x="{2}" y="{3}" font-size="14" font-weight="bold">N</text>)"
      "\n",
      MapFrame::x + MapFrame::w - 30, MapFrame::y + 16, MapFrame::x + MapFrame::w - 35, MapFrame::y + 54);
  return svg;
}

std::string svg_colour_bar(const std::string& parameter, const Range& shown) {
  const auto [pname, punit] = parameter_label(parameter);
  const double cx = MapFrame::x + MapFrame::w + 20, cy = MapFrame::y + 40, ch = 300;
  std::string svg = R"(<defs><linearGradient id="bar" x1="0" y1="1" x2="0" y2="0">)";
  for (int k = 0; k <= 10; ++k)
    svg += fmt::format(R"(<stop offset="{:.1f}" stop-color="{}"/>)", k / 10.0, colour(k / 10.0));
  svg += "</linearGradient></defs>\n";
  svg += fmt::format(R"svg(<rect x="{}" y="{}" width="18" height="{}" fill="url(#bar)" stroke="#555"/>)svg"
                     "\n",
                     cx, cy, ch);
  for (int k = 0; k <= 4; ++k) {
    const double v = shown.lo + k / 4.0 * (shown.hi - shown.lo);
    svg += fmt::format(R"(<text x="{}" y="{:.1f}" font-size="12">{:.4g}</text>)"
                       "\n",
                       cx + 24, cy + ch - k / 4.0 * ch + 4, v);
  }
  svg += fmt::format(R"(<text x="{}" y="{}" font-size="13">{}{}</text>)"
                     "\n",
                     cx - 4, cy - 12, escape(pname), punit.empty() ? "" : " (" + punit + ")");
  return svg;
}

// One small panel per parameter against time, and the picture's footnote.
std::string svg_time_series(const SurveyData& data, const SurveyStats& st, const std::string& parameter) {
  std::string svg;
  const double tx = 880, tw = 480, ty0 = 90, th_total = 700;
  const double th = th_total / std::max<std::size_t>(1, st.plotted.size());
  for (std::size_t k = 0; k < st.plotted.size(); ++k) {
    const std::string& p = st.plotted[k];
    const Range r = st.ranges.at(p);
    const double y0 = ty0 + k * th;
    const auto [name, unit] = parameter_label(p);
    svg += fmt::format(R"(<text x="{}" y="{:.1f}" font-size="12" fill="#222">{}{}</text>)"
                       "\n",
                       tx, y0 + 11, escape(name), unit.empty() ? "" : " (" + unit + ")");
    svg += fmt::format(
        R"(<text x="{}" y="{:.1f}" font-size="10" fill="#666" text-anchor="end">{:.4g}</text><text x="{}" y="{:.1f}" font-size="10" fill="#666" text-anchor="end">{:.4g}</text>)"
        "\n",
        tx - 4, y0 + 18, r.hi, tx - 4, y0 + th - 6, r.lo);
    svg += fmt::format(R"(<rect x="{}" y="{:.1f}" width="{}" height="{:.1f}" fill="none" stroke="#ccc"/>)"
                       "\n",
                       tx, y0 + 14, tw, th - 20);
    std::string points;
    for (const auto& s : data.samples) {
      auto it = s.values.find(p);
      if (it == s.values.end()) continue;
      const double u = tx + (s.t_s - st.time.lo) / st.time.span() * tw;
      const double v = y0 + th - 8 - (it->second - r.lo) / r.span() * (th - 26);
      points += fmt::format("{:.1f},{:.1f} ", u, v);
    }
    svg += fmt::format(R"(<polyline points="{}" fill="none" stroke="{}" stroke-width="1"/>)"
                       "\n",
                       points, p == parameter ? "#21918c" : "#3b528b");
  }
  svg += fmt::format(
      R"(<text x="{}" y="{}" font-size="11" fill="#666">0</text><text x="{}" y="{}" font-size="11" fill="#666" text-anchor="end">{:.1f} min</text>)"
      "\n",
      tx, ty0 + th_total + 14, tx + tw, ty0 + th_total + 14, st.time.span() / 60.0);
  svg += fmt::format(
      R"(<text x="{}" y="{}" font-size="11" fill="#666">Points ringed in red: placed by extrapolation or dead reckoning. Track: the fused path.</text>)"
      "\n",
      MapFrame::x, MapFrame::y + MapFrame::h + 24);
  return svg;
}

std::string summary_markdown(const SurveyData& data, const SurveyStats& st, const MapFrame& map,
                             const std::string& title, const std::filesystem::path& svg) {
  std::string md = fmt::format("# Survey {}\n\n", title);
  md += fmt::format("- Time: {} to {} ({:.1f} min)\n", format_iso8601(seconds_to_ns(st.time.lo)),
                    format_iso8601(seconds_to_ns(st.time.hi)), st.time.span() / 60.0);
  md += fmt::format("- Extent: latitude {:.6f}° to {:.6f}°, longitude {:.6f}° to {:.6f}° ({:.0f} m × {:.0f} m)\n",
                    st.lat.lo, st.lat.hi, st.lon.lo, st.lon.hi, map.width_m, map.height_m);
  md += fmt::format("- Samples: {}, of which {} ({:.1f} %) with a valid fix\n\n", data.samples.size(), st.with_fix,
                    100.0 * st.with_fix / data.samples.size());
  md += "| parameter | unit | samples | min | mean | max |\n|---|---|---|---|---|---|\n";
  for (const auto& p : st.plotted) {
    const auto [name, unit] = parameter_label(p);
    const auto& [sum, n] = st.sums.at(p);
    md += fmt::format("| {} | {} | {} | {:.4g} | {:.4g} | {:.4g} |\n", name, unit, n, st.ranges.at(p).lo, sum / n,
                      st.ranges.at(p).hi);
  }
  md += iho_s44_summary(data.samples, "samples");
  md += survey_lines_summary(survey_lines(data.samples), "samples");
  md += soundings_summary(data);
  md += iho_s44_summary(data.soundings, "soundings");
  md += survey_lines_summary(survey_lines(data.soundings), "soundings");
  md += fmt::format("\n![survey]({})\n", svg.filename().string());
  return md;
}

}  // namespace

ReportFiles write_report(const ReportOptions& options) {
  const SurveyData data = options.fleet ? read_fleet_survey(*options.fleet) : read_survey(options.survey);
  if (data.samples.empty()) throw std::runtime_error(source_name(options) + ": no samples");
  const std::string parameter = choose_parameter(data, options);
  std::filesystem::create_directories(options.output_dir);
  const std::string stem = options.fleet ? options.fleet->vessel : options.survey.stem().string();
  const std::string title = options.title.empty() ? stem : options.title;
  const SurveyStats st = survey_stats(data);
  if (!st.lat.valid()) throw std::runtime_error(source_name(options) + ": no sample has a position");
  const Range shown = st.ranges.at(parameter);
  const MapFrame map(st);

  ReportFiles files{options.output_dir / (stem + ".svg"), options.output_dir / (stem + "-summary.md")};
  std::ofstream(files.svg) << svg_heading(data, st, title, parameter) << svg_map(data, map, parameter, shown)
                           << svg_colour_bar(parameter, shown) << svg_time_series(data, st, parameter) << "</svg>\n";
  std::ofstream(files.summary) << summary_markdown(data, st, map, title, files.svg);
  return files;
}

}  // namespace sf
