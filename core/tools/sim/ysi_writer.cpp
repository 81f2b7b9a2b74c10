#include "sim/ysi_writer.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace sf::sim {

namespace {

constexpr std::size_t kDateWidth = 8;   // "10/10/04"
constexpr std::size_t kTimeWidth = 9;   // " 15:00:31"
constexpr std::size_t kValueWidth = 7;  // "  101.5", "  0.870"

// Right-aligned in `width`, with at least one blank before it.
std::string right(const std::string& text, std::size_t width) {
  return fmt::format("{:>{}}", text, std::max(width, text.size() + 1));
}

}  // namespace

std::string ysi_header_lines(const std::vector<std::pair<std::string, std::string>>& columns_name_unit) {
  std::string names = fmt::format("{:>{}}{:>{}}", "Date", kDateWidth, "Time", kTimeWidth);
  std::string units = fmt::format("{:>{}}{:>{}}", "y/m/d", kDateWidth, "hh:mm:ss", kTimeWidth);
  for (const auto& [name, unit] : columns_name_unit) {
    const std::size_t width = std::max({kValueWidth, name.size() + 1, unit.size() + 1});
    names += fmt::format("{:>{}}", name, width);
    units += fmt::format("{:>{}}", unit, width);
  }
  return names + "\r\n" + units + "\r\n" + std::string(names.size(), '-') + "\r\n";
}

std::string ysi_data_line(TimeNs t_local_ns, const std::vector<double>& values, const std::vector<int>& decimals) {
  if (values.size() != decimals.size()) throw std::invalid_argument("ysi_data_line: one decimals entry per value");
  // "YYYY-MM-DDThh:mm:ss.fffffffffZ": the sonde prints whole seconds of its clock.
  const std::string iso = format_iso8601(t_local_ns);
  std::string line = iso.substr(2, 2) + "/" + iso.substr(5, 2) + "/" + iso.substr(8, 2) + " " + iso.substr(11, 8);
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (decimals[i] < 0) throw std::invalid_argument("ysi_data_line: negative decimals");
    line += right(fmt::format("{:.{}f}", values[i], decimals[i]), kValueWidth);
  }
  return line + "\r\n";
}

std::string sdi12_measurement_response(char address, int seconds, int count) {
  if (seconds < 0 || seconds > 999 || count < 0 || count > 9)
    throw std::invalid_argument("sdi12_measurement_response: ttt in 0..999, n in 0..9");
  return fmt::format("{}{:03d}{}\r\n", address, seconds, count);
}

std::string sdi12_service_request(char address) { return std::string{address} + "\r\n"; }

std::string sdi12_data_response(char address, const std::vector<double>& values, int decimals) {
  if (decimals < 0) throw std::invalid_argument("sdi12_data_response: negative decimals");
  std::string line{address};
  for (const double v : values) {
    const std::string magnitude = fmt::format("{:.{}f}", std::abs(v), decimals);
    // The sign of the printed value: -0.001 at two decimals is "+0.00".
    const bool negative = v < 0 && magnitude.find_first_not_of("0.") != std::string::npos;
    line += (negative ? "-" : "+") + magnitude;
  }
  return line + "\r\n";
}

}  // namespace sf::sim
