// Example plugin: a position logger that writes one CSV line per fix,
//
//   2026-06-15T09:00:00.2Z,46.4900123,6.6200456,421.50,2.5
//
// (UTC time, latitude °, longitude °, ellipsoidal height m, horizontal σ m, the
// last optional). It shows everything a sensor plugin needs: strict parameters,
// input split anywhere, measurements with their time of validity, and counted
// errors instead of exceptions.

#include <cmath>
#include <sstream>
#include <string>

#include "sf/plugin_export.hpp"

namespace {

class CsvGnssPlugin : public sf::SensorPlugin {
 public:
  explicit CsvGnssPlugin(const sf::SensorSetup& setup) {
    sf::Params p(setup.params);  // rejects unknown keys with file:line:col
    default_sigma_m_ = p.get("default_sigma_m", 3.0, sf::positive);
    vertical_factor_ = p.get("vertical_factor", 2.0, sf::positive);
    p.finish();
  }

  void on_bytes(std::span<const std::uint8_t> bytes, sf::TimeNs t_receive_ns, sf::SensorContext& context) override {
    for (const std::uint8_t b : bytes) {
      if (b != '\n') {
        if (line_.size() < 512) line_ += static_cast<char>(b);
        continue;
      }
      parse_line(t_receive_ns, context);
      line_.clear();
    }
  }

  void on_reconnect(sf::SensorContext&) override { line_.clear(); }

 private:
  void parse_line(sf::TimeNs t_receive_ns, sf::SensorContext& context) {
    if (!line_.empty() && line_.back() == '\r') line_.pop_back();
    if (line_.empty() || line_[0] == '#') return;
    std::stringstream in(line_);
    std::string time, lat, lon, height, sigma;
    std::getline(in, time, ',');
    std::getline(in, lat, ',');
    std::getline(in, lon, ',');
    std::getline(in, height, ',');
    std::getline(in, sigma, ',');
    const auto t = sf::parse_iso8601(time);
    sf::GnssFix fix;
    double s = default_sigma_m_;
    try {
      fix.lat_deg = std::stod(lat);
      fix.lon_deg = std::stod(lon);
      fix.height_m = std::stod(height);
      if (!sigma.empty()) s = std::stod(sigma);
    } catch (const std::exception&) {  // std::stod throws on text that is no number
      return context.parse_error("malformed line", line_);
    }
    if (!t) return context.parse_error("malformed time", line_);
    // std::stod reads "nan" and "inf": not positions. (The runtime would drop such a
    // fix anyway, sf/validate.hpp, but the reason is clearer here.)
    if (!std::isfinite(fix.lat_deg) || !std::isfinite(fix.lon_deg) || !std::isfinite(fix.height_m) ||
        std::abs(fix.lat_deg) > 90 || std::abs(fix.lon_deg) > 180)
      return context.parse_error("position not on the globe", line_);
    if (!std::isfinite(s) || s <= 0) return context.parse_error("sigma not a positive number", line_);
    fix.height_msl_m = fix.height_m;
    fix.fix = sf::FixType::gps;
    fix.cov_ned_m2 = Eigen::Vector3d(s * s, s * s, vertical_factor_ * vertical_factor_ * s * s).asDiagonal();
    fix.cov_from_receiver = !sigma.empty();

    sf::Measurement m;
    m.header.t_valid_ns = *t;
    m.header.t_receive_ns = t_receive_ns;
    m.data = fix;
    context.emit(std::move(m));
  }

  double default_sigma_m_ = 3.0;
  double vertical_factor_ = 2.0;
  std::string line_;
};

}  // namespace

SF_SENSOR_PLUGIN("csv_gnss", CsvGnssPlugin)
