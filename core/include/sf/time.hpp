#pragma once
/// @file
/// One time type everywhere: nanoseconds since the UTC epoch (1970-01-01T00:00:00Z),
/// in a signed 64-bit integer (`TimeNs`). Leap seconds are not counted, as in POSIX
/// time: a GPS receiver's NMEA UTC maps to it directly.

#include <cstdint>
#include <optional>
#include <string>

namespace sf {

using TimeNs = std::int64_t;

inline constexpr TimeNs kNsPerSecond = 1'000'000'000;
inline constexpr TimeNs kNsPerDay = 86'400 * kNsPerSecond;

/// Seconds (floating point) to nanoseconds, rounded to the nearest nanosecond.
/// Defined for every double: beyond ±292 years (int64's range) it saturates, and NaN
/// gives 0 — a converted double out of range would be undefined behaviour. Values from
/// a vessel file are range-checked before (sf::delay_ms, sf::in_range).
constexpr TimeNs seconds_to_ns(double seconds) {
  constexpr double kLimitNs = 9.2e18;  // just inside ±2^63 ≈ ±9.223e18
  const double ns = seconds * 1e9 + (seconds >= 0 ? 0.5 : -0.5);
  if (ns != ns) return 0;  // NaN (std::isnan is not constexpr in C++20)
  if (ns >= kLimitNs) return static_cast<TimeNs>(kLimitNs);
  if (ns <= -kLimitNs) return -static_cast<TimeNs>(kLimitNs);
  return static_cast<TimeNs>(ns);
}

constexpr double ns_to_seconds(TimeNs t_ns) { return static_cast<double>(t_ns) * 1e-9; }

/// Days since the epoch of a proleptic Gregorian civil date (H. Hinnant's algorithm).
/// Returns nullopt when the month or day is out of range.
std::optional<std::int64_t> days_from_civil(int year, int month, int day);

/// UTC civil time to TimeNs; nullopt on an impossible date or time of day, or on a date
/// TimeNs cannot hold with a day to spare (before 1677-09-23 or after 2262-04-09).
std::optional<TimeNs> utc_to_ns(int year, int month, int day, int hour, int minute, double second);

/// ISO 8601 with nanoseconds, e.g. "2026-06-15T09:00:00.200000000Z".
std::string format_iso8601(TimeNs t_ns);

/// Parses "YYYY-MM-DDThh:mm:ss[.fff…]Z"; nullopt when it is not that shape.
std::optional<TimeNs> parse_iso8601(const std::string& text);

}  // namespace sf
