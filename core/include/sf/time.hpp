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
constexpr TimeNs seconds_to_ns(double seconds) {
  return static_cast<TimeNs>(seconds * 1e9 + (seconds >= 0 ? 0.5 : -0.5));
}

constexpr double ns_to_seconds(TimeNs t_ns) { return static_cast<double>(t_ns) * 1e-9; }

/// Days since the epoch of a proleptic Gregorian civil date (H. Hinnant's algorithm).
/// Returns nullopt when the month or day is out of range.
std::optional<std::int64_t> days_from_civil(int year, int month, int day);

/// UTC civil time to TimeNs; nullopt on an impossible date or time of day, or on a date
/// TimeNs cannot hold with a day to spare (before 1677-09-23 or after 2262-04-09).
std::optional<TimeNs> utc_to_ns(int year, int month, int day, int hour, int minute,
                                double second);

/// ISO 8601 with nanoseconds, e.g. "2026-06-15T09:00:00.200000000Z".
std::string format_iso8601(TimeNs t_ns);

/// Parses "YYYY-MM-DDThh:mm:ss[.fff…]Z"; nullopt when it is not that shape.
std::optional<TimeNs> parse_iso8601(const std::string& text);

}  // namespace sf
