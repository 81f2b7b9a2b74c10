#include "ysi_timestamps.hpp"

#include <charconv>
#include <string>

#include "ysi_text.hpp"

namespace sf::ysi {

namespace {

// Two-digit years: the 6-series dates from the late 1990s, so 80–99 → 19xx, else 20xx.
constexpr int kTwoDigitYearPivot = 80;
constexpr std::size_t kMaxPartDigits = 4;

struct Parts {
  int value[3] = {0, 0, 0};
  std::size_t digits[3] = {0, 0, 0};
};

// "a<sep>b<sep>c", three runs of digits, `sep` one of `separators` (the same twice).
std::optional<Parts> three_numbers(std::string_view s, std::string_view separators) {
  const std::size_t first = s.find_first_of(separators);
  if (first == std::string_view::npos) return std::nullopt;
  const char sep = s[first];
  Parts p;
  for (int i = 0; i < 3; ++i) {
    const std::size_t end = i < 2 ? s.find(sep) : s.size();
    if (end == std::string_view::npos) return std::nullopt;
    const std::string_view part = s.substr(0, end);
    if (!all_digits(part) || part.size() > kMaxPartDigits) return std::nullopt;
    std::from_chars(part.data(), part.data() + part.size(), p.value[i]);
    p.digits[i] = part.size();
    s = i < 2 ? s.substr(end + 1) : std::string_view{};
  }
  return p;
}

// "hh:mm:ss[.fff][ AM|PM]" → the clock part and the 12-hour marker.
struct ClockText {
  std::string_view hms, fraction;
  int meridiem = 0;  // 0: 24-hour clock, 1: AM, 2: PM
};

std::optional<ClockText> split_clock(std::string_view s) {
  ClockText c;
  s = trim(s);
  if (s.size() > 2) {
    const std::string tail = to_lower(s.substr(s.size() - 2));
    if (tail == "am" || tail == "pm") {
      c.meridiem = tail == "am" ? 1 : 2;
      s = trim(s.substr(0, s.size() - 2));
    }
  }
  const std::size_t point = s.find('.');
  c.hms = s.substr(0, point);
  if (point != std::string_view::npos) {
    c.fraction = s.substr(point + 1);
    if (!all_digits(c.fraction)) return std::nullopt;
  }
  return c;
}

}  // namespace

bool is_date_shape(std::string_view s) { return three_numbers(s, "/-.").has_value(); }

bool is_time_shape(std::string_view s) {
  const auto c = split_clock(s);
  return c && three_numbers(c->hms, ":").has_value();
}

bool is_datetime_shape(std::string_view s) {
  const std::size_t cut = s.find_first_of(" T");
  if (cut == std::string_view::npos) return false;
  std::string_view time = trim(s.substr(cut + 1));
  if (time.ends_with('Z')) time.remove_suffix(1);
  return is_date_shape(s.substr(0, cut)) && is_time_shape(time);
}

bool is_year_first(std::string_view s) {
  const std::size_t cut = s.find_first_of("/-.");
  return cut == 4 && all_digits(s.substr(0, 4));
}

std::optional<CivilDate> parse_date(std::string_view s, DateOrder order) {
  const auto p = three_numbers(s, "/-.");
  if (!p) return std::nullopt;
  if (p->digits[0] == 4) order = DateOrder::ymd;  // ISO, whatever the header says
  const int year_index = order == DateOrder::ymd ? 0 : 2;
  const std::size_t year_digits = p->digits[year_index];
  if (year_digits != 2 && year_digits != 4) return std::nullopt;
  CivilDate d;
  d.year = p->value[year_index];
  if (year_digits == 2) d.year += d.year < kTwoDigitYearPivot ? 2000 : 1900;
  d.month = order == DateOrder::mdy ? p->value[0] : p->value[1];
  d.day = order == DateOrder::dmy ? p->value[0] : order == DateOrder::mdy ? p->value[1] : p->value[2];
  if (!days_from_civil(d.year, d.month, d.day)) return std::nullopt;
  return d;
}

std::optional<DateOrder> order_that_reads(std::string_view s) {
  // Only the month–day swap: with two-digit years, y/m/d would read many a wrong
  // date ("31/11/04" as 2031-11-04), and four-digit-first dates are always y/m/d.
  for (const DateOrder o : {DateOrder::mdy, DateOrder::dmy})
    if (parse_date(s, o)) return o;
  return std::nullopt;
}

std::optional<double> parse_time_of_day(std::string_view s) {
  const auto c = split_clock(s);
  if (!c) return std::nullopt;
  const auto p = three_numbers(c->hms, ":");
  if (!p || p->digits[1] > 2 || p->digits[2] > 2) return std::nullopt;
  int hour = p->value[0];
  if (c->meridiem != 0) {
    if (hour < 1 || hour > 12) return std::nullopt;
    hour = hour % 12 + (c->meridiem == 2 ? 12 : 0);
  }
  if (hour > 23 || p->value[1] > 59 || p->value[2] > 59) return std::nullopt;
  double fraction = 0;
  if (!c->fraction.empty()) fraction = *parse_decimal("0." + std::string(c->fraction));
  return hour * 3600.0 + p->value[1] * 60.0 + p->value[2] + fraction;
}

std::optional<TimeNs> parse_datetime(std::string_view s, DateOrder order) {
  if (!is_datetime_shape(s)) return std::nullopt;
  const std::size_t cut = s.find_first_of(" T");
  std::string_view time = trim(s.substr(cut + 1));
  if (time.ends_with('Z')) time.remove_suffix(1);
  const auto date = parse_date(s.substr(0, cut), order);
  const auto seconds = parse_time_of_day(time);
  if (!date || !seconds) return std::nullopt;
  return to_time_ns(*date, *seconds);
}

std::optional<TimeNs> to_time_ns(const CivilDate& date, double seconds_of_day) {
  const auto midnight = utc_to_ns(date.year, date.month, date.day, 0, 0, 0.0);
  if (!midnight) return std::nullopt;
  return *midnight + seconds_to_ns(seconds_of_day);
}

}  // namespace sf::ysi
