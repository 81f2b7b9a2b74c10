#include "soak_report.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <stdexcept>

#include <fmt/format.h>

namespace sf::soak {

Slope slope_of(const std::vector<Sample>& samples, double warmup_s, double Sample::*series) {
  std::vector<std::pair<double, double>> xy;  // (hours, MiB)
  for (const auto& s : samples)
    if (s.elapsed_s >= warmup_s) xy.emplace_back(s.elapsed_s / 3600.0, s.*series);
  Slope out;
  out.samples = xy.size();
  if (xy.size() < 3) return out;
  const double n = static_cast<double>(xy.size());
  double mx = 0, my = 0;
  for (const auto& [x, y] : xy) mx += x / n, my += y / n;
  double sxx = 0, sxy = 0;
  for (const auto& [x, y] : xy) sxx += (x - mx) * (x - mx), sxy += (x - mx) * (y - my);
  out.mib_per_h = sxy / sxx;
  double residuals = 0;
  for (const auto& [x, y] : xy) {
    const double r = y - (my + out.mib_per_h * (x - mx));
    residuals += r * r;
  }
  // The slope's standard error: σ̂ / √Sxx, σ̂² the residual variance on n − 2 degrees of freedom.
  out.standard_error_mib_per_h = std::sqrt(residuals / (n - 2) / sxx);
  return out;
}

void write_csv(const std::vector<Sample>& samples, const std::filesystem::path& file) {
  std::ofstream out(file);
  if (!out) throw std::runtime_error("cannot write " + file.string());
  out << "elapsed_s,rss_mib,heap_mib,fds,threads,states,state_age_p50_ms,state_age_p99_ms,parse_errors,dropped,"
         "reconnects\n";
  for (const auto& s : samples)
    out << fmt::format("{:.1f},{:.3f},{:.3f},{},{},{},{:.3f},{:.3f},{},{},{}\n", s.elapsed_s, s.rss_mib, s.heap_mib,
                       s.fds, s.threads, s.states, s.age_p50_ms, s.age_p99_ms, s.parse_errors, s.dropped, s.reconnects);
}

namespace {

/// One panel: a polyline of (x, y) scaled into a box, with its range labelled.
std::string panel(const std::vector<std::pair<double, double>>& points, double top, double height,
                  const std::string& label, const std::string& colour, double x_max, double y_lo, double y_hi) {
  constexpr double left = 70, width = 620;
  std::string svg = fmt::format(R"(<rect x="{}" y="{}" width="{}" height="{}" fill="none" stroke="#888"/>)", left, top,
                                width, height);
  svg += fmt::format(R"(<text x="{}" y="{}" font-size="12">{}</text>)", left, top - 6, label);
  svg +=
      fmt::format(R"(<text x="4" y="{}" font-size="11">{:.1f}</text><text x="4" y="{}" font-size="11">{:.1f}</text>)",
                  top + 10, y_hi, top + height, y_lo);
  std::string path;
  for (const auto& [x, y] : points) {
    const double px = left + width * x / x_max;
    const double py = top + height * (1 - (y - y_lo) / std::max(y_hi - y_lo, 1e-9));
    path += fmt::format("{:.1f},{:.1f} ", px, py);
  }
  svg += fmt::format(R"(<polyline fill="none" stroke="{}" stroke-width="1.5" points="{}"/>)", colour, path);
  return svg;
}

}  // namespace

void write_svg(const std::vector<Sample>& samples, double warmup_s, const Slope& slope, double Sample::*series,
               const std::filesystem::path& file) {
  if (samples.empty()) return;
  const double x_max = std::max(samples.back().elapsed_s, 1.0);
  std::vector<std::pair<double, double>> rss, fds, fit;
  double rss_lo = 1e300, rss_hi = -1e300, fd_lo = 1e300, fd_hi = -1e300;
  for (const auto& s : samples) {
    rss.emplace_back(s.elapsed_s, s.*series);
    fds.emplace_back(s.elapsed_s, s.fds);
    rss_lo = std::min(rss_lo, s.*series), rss_hi = std::max(rss_hi, s.*series);
    fd_lo = std::min(fd_lo, double(s.fds)), fd_hi = std::max(fd_hi, double(s.fds));
  }
  // The fitted line through the post-warm-up mean.
  double mx = 0, my = 0, n = 0;
  for (const auto& s : samples)
    if (s.elapsed_s >= warmup_s) mx += s.elapsed_s, my += s.*series, ++n;
  if (n > 0) {
    mx /= n, my /= n;
    for (double x : {warmup_s, x_max}) fit.emplace_back(x, my + slope.mib_per_h * (x - mx) / 3600.0);
  }
  std::ofstream out(file);
  if (!out) throw std::runtime_error("cannot write " + file.string());
  out << R"(<svg xmlns="http://www.w3.org/2000/svg" width="720" height="420" font-family="sans-serif">)";
  out << panel(rss, 30, 200,
               fmt::format("resident set (MiB); after {:.0f} s warm-up: {:+.2f} ± {:.2f} MiB/h", warmup_s,
                           slope.mib_per_h, slope.standard_error_mib_per_h),
               "#1f77b4", x_max, rss_lo - 0.5, rss_hi + 0.5);
  if (!fit.empty()) out << panel(fit, 30, 200, "", "#d62728", x_max, rss_lo - 0.5, rss_hi + 0.5);
  out << panel(fds, 270, 110, "open file descriptors", "#2ca02c", x_max, fd_lo - 1, fd_hi + 1);
  out << fmt::format(R"(<text x="330" y="412" font-size="12">elapsed (s, 0 to {:.0f})</text></svg>)", x_max) << "\n";
}

}  // namespace sf::soak
