#include "sf/nmea.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>

namespace sf::nmea {

std::string_view to_string(FrameError error) {
  switch (error) {
    case FrameError::bad_checksum: return "bad checksum";
    case FrameError::missing_checksum: return "missing checksum";
    case FrameError::too_long: return "sentence too long";
    case FrameError::bad_character: return "non-printable byte in sentence";
    case FrameError::truncated: return "truncated sentence";
  }
  return "unknown";
}

std::string_view Sentence::type() const {
  if (proprietary() || tag.size() < 5) return tag;
  return tag.substr(tag.size() - 3);
}

std::string_view Sentence::talker() const {
  if (proprietary() || tag.size() < 5) return {};
  return tag.substr(0, 2);
}

std::uint8_t checksum(std::string_view body) {
  std::uint8_t sum = 0;
  for (const char c : body) sum ^= static_cast<std::uint8_t>(c);
  return sum;
}

bool printable_ascii(std::string_view line) {
  return std::all_of(line.begin(), line.end(), [](char c) { return c >= 0x20 && c <= 0x7e; });
}

std::string with_checksum(std::string_view body) {
  static constexpr char kHex[] = "0123456789ABCDEF";
  const std::uint8_t sum = checksum(body);
  std::string line;
  line.reserve(body.size() + 6);
  line += '$';
  line += body;
  line += '*';
  line += kHex[sum >> 4];
  line += kHex[sum & 0xF];
  line += "\r\n";
  return line;
}

void split_fields(std::string_view body, std::vector<std::string_view>& out) {
  out.clear();
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = body.find(',', start);
    if (comma == std::string_view::npos) {
      out.push_back(body.substr(start));
      return;
    }
    out.push_back(body.substr(start, comma - start));
    start = comma + 1;
  }
}

std::optional<double> parse_double(std::string_view field) {
  if (field.empty()) return std::nullopt;
  if (field.front() == '+') field.remove_prefix(1);
  double value = 0;
  const auto [end, ec] = std::from_chars(field.data(), field.data() + field.size(), value);
  if (ec != std::errc() || end != field.data() + field.size() || !std::isfinite(value)) return std::nullopt;
  return value;
}

std::optional<int> parse_int(std::string_view field) {
  if (field.empty()) return std::nullopt;
  int value = 0;
  const auto [end, ec] = std::from_chars(field.data(), field.data() + field.size(), value);
  if (ec != std::errc() || end != field.data() + field.size()) return std::nullopt;
  return value;
}

namespace {

std::optional<double> parse_angle(std::string_view value, std::string_view hemisphere, int degree_digits, char positive,
                                  char negative, double limit) {
  const std::size_t dot = value.find('.');
  const std::size_t int_digits = dot == std::string_view::npos ? value.size() : dot;
  if (int_digits != static_cast<std::size_t>(degree_digits) + 2 || hemisphere.size() != 1) return std::nullopt;
  for (std::size_t i = 0; i < int_digits; ++i)
    if (value[i] < '0' || value[i] > '9') return std::nullopt;
  auto degrees = parse_int(value.substr(0, degree_digits));
  auto minutes = parse_double(value.substr(degree_digits));
  if (!degrees || !minutes || *minutes < 0 || *minutes >= 60) return std::nullopt;
  const double angle = *degrees + *minutes / 60.0;
  if (angle > limit) return std::nullopt;
  if (hemisphere[0] == positive) return angle;
  if (hemisphere[0] == negative) return -angle;
  return std::nullopt;
}

}  // namespace

std::optional<double> parse_latitude(std::string_view value, std::string_view hemisphere) {
  return parse_angle(value, hemisphere, 2, 'N', 'S', 90.0);
}

std::optional<double> parse_longitude(std::string_view value, std::string_view hemisphere) {
  return parse_angle(value, hemisphere, 3, 'E', 'W', 180.0);
}

std::optional<TimeNs> parse_time_of_day(std::string_view field) {
  if (field.size() < 6) return std::nullopt;
  for (int i = 0; i < 6; ++i)
    if (field[i] < '0' || field[i] > '9') return std::nullopt;
  const int hh = (field[0] - '0') * 10 + (field[1] - '0');
  const int mm = (field[2] - '0') * 10 + (field[3] - '0');
  auto ss = parse_double(field.substr(4));
  // 60.x is a leap second (POSIX folds it onto the next second).
  if (hh > 23 || mm > 59 || !ss || *ss < 0 || *ss >= 61) return std::nullopt;
  return (static_cast<TimeNs>(hh) * 3600 + mm * 60) * kNsPerSecond + seconds_to_ns(*ss);
}

std::optional<std::int64_t> parse_date_ddmmyy(std::string_view field) {
  if (field.size() != 6) return std::nullopt;
  for (const char c : field)
    if (c < '0' || c > '9') return std::nullopt;
  const int dd = (field[0] - '0') * 10 + (field[1] - '0');
  const int mo = (field[2] - '0') * 10 + (field[3] - '0');
  const int yy = (field[4] - '0') * 10 + (field[5] - '0');
  return days_from_civil(yy >= 80 ? 1900 + yy : 2000 + yy, mo, dd);
}

}  // namespace sf::nmea
