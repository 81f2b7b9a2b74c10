#pragma once
// What a soak run measured, one row per sample, and what it concludes: the
// resident set's slope after warm-up (least squares, with its standard error
// from the residuals), descriptor counts, as a CSV, an SVG plot and a verdict.

#include <filesystem>
#include <string>
#include <vector>

namespace sf::soak {

struct Sample {
  double elapsed_s = 0;
  double rss_mib = 0;
  double heap_mib = -1;  ///< heap bytes allocated and not freed (in-process runs only)
  int fds = 0;
  int threads = 0;
  std::uint64_t states = 0;                 ///< states received at the subscriber in the interval
  double age_p50_ms = -1, age_p99_ms = -1;  ///< state age at the subscriber (host time − time of validity)
  std::uint64_t parse_errors = 0, dropped = 0, reconnects = 0;  ///< totals over the sensors
};

struct Slope {
  double mib_per_h = 0;
  double standard_error_mib_per_h = 0;
  std::size_t samples = 0;
};

/// Least-squares slope of `series` (rss_mib or heap_mib) over elapsed time for
/// samples after `warmup_s`.
Slope slope_of(const std::vector<Sample>& samples, double warmup_s, double Sample::*series = &Sample::rss_mib);

void write_csv(const std::vector<Sample>& samples, const std::filesystem::path& file);
/// `series` (with the fitted line after warm-up) and descriptors against time.
void write_svg(const std::vector<Sample>& samples, double warmup_s, const Slope& slope, double Sample::*series,
               const std::filesystem::path& file);

}  // namespace sf::soak
