#include "sf/time.hpp"

#include <cmath>
#include <cstdio>
#include <limits>

namespace sf {

std::optional<std::int64_t> days_from_civil(int year, int month, int day) {
  static constexpr int kDaysInMonth[] = {31, 29, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
  if (month < 1 || month > 12 || day < 1 || day > kDaysInMonth[month - 1]) return std::nullopt;
  const bool leap = (year % 4 == 0 && year % 100 != 0) || year % 400 == 0;
  if (month == 2 && day == 29 && !leap) return std::nullopt;
  // Shift the year to start in March so the leap day is the year's last day. In 64
  // bits: `year - 1` overflows int for INT_MIN (a parser's year field can be any int).
  const std::int64_t y = static_cast<std::int64_t>(year) - (month <= 2 ? 1 : 0);
  const std::int64_t era = (y >= 0 ? y : y - 399) / 400;
  const std::int64_t year_of_era = y - era * 400;
  const std::int64_t day_of_year = (153 * (month + (month > 2 ? -3 : 9)) + 2) / 5 + day - 1;
  const std::int64_t day_of_era = year_of_era * 365 + year_of_era / 4 - year_of_era / 100 + day_of_year;
  return era * 146097 + day_of_era - 719468;
}

std::optional<TimeNs> utc_to_ns(int year, int month, int day, int hour, int minute, double second) {
  auto days = days_from_civil(year, month, day);
  // 60.x is a leap second: POSIX time folds it onto the next second's start.
  if (!days || hour < 0 || hour > 23 || minute < 0 || minute > 59 || !(second >= 0.0) || second >= 61.0) {
    return std::nullopt;
  }
  // TimeNs spans 1677-09-21 to 2262-04-11: beyond, days × ns per day overflows
  // (found by fuzzing: a sonde line dated 0120/06/24). A day's margin keeps the time of
  // day, and a caller's offset of hours, in range too.
  if (*days <= std::numeric_limits<TimeNs>::min() / kNsPerDay ||
      *days >= std::numeric_limits<TimeNs>::max() / kNsPerDay - 1) {
    return std::nullopt;
  }
  const TimeNs whole = (*days * 86400 + hour * 3600 + minute * 60) * kNsPerSecond;
  return whole + seconds_to_ns(second);
}

std::string format_iso8601(TimeNs t_ns) {
  std::int64_t days = t_ns / kNsPerDay;
  TimeNs rest = t_ns % kNsPerDay;
  if (rest < 0) {
    rest += kNsPerDay;
    --days;
  }
  // Inverse of days_from_civil.
  const std::int64_t z = days + 719468;
  const std::int64_t era = (z >= 0 ? z : z - 146096) / 146097;
  const std::int64_t doe = z - era * 146097;
  const std::int64_t yoe = (doe - doe / 1460 + doe / 36524 - doe / 146096) / 365;
  const std::int64_t doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
  const std::int64_t mp = (5 * doy + 2) / 153;
  const int day = static_cast<int>(doy - (153 * mp + 2) / 5 + 1);
  const int month = static_cast<int>(mp < 10 ? mp + 3 : mp - 9);
  const std::int64_t year = yoe + era * 400 + (month <= 2 ? 1 : 0);

  const std::int64_t secs = rest / kNsPerSecond;
  char text[48];
  std::snprintf(text, sizeof text, "%04lld-%02d-%02dT%02lld:%02lld:%02lld.%09lldZ", static_cast<long long>(year), month,
                day, static_cast<long long>(secs / 3600), static_cast<long long>(secs / 60 % 60),
                static_cast<long long>(secs % 60), static_cast<long long>(rest % kNsPerSecond));
  return text;
}

std::optional<TimeNs> parse_iso8601(const std::string& text) {
  int year, month, day, hour, minute, consumed = 0;
  double second;
  if (std::sscanf(text.c_str(), "%4d-%2d-%2dT%2d:%2d:%lf%n", &year, &month, &day, &hour, &minute, &second, &consumed) !=
      6) {
    return std::nullopt;
  }
  if (text.substr(static_cast<std::size_t>(consumed)) != "Z") return std::nullopt;
  return utc_to_ns(year, month, day, hour, minute, second);
}

}  // namespace sf
