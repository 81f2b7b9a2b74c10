// A sensor plugin that breaks the SDK's contract on purpose, for the runtime's
// guards (docs/writing-a-plugin.md, "When a plugin fails"). It reads lines
// "t_ns,lat,lon" into GnssFix measurements; with `mode: throw` the line "boom"
// makes it throw, with `mode: nan` the line "nan" makes it emit a NaN latitude.

#include <stdexcept>
#include <string>

#include "sf/params.hpp"
#include "sf/plugin_export.hpp"

namespace {

class MisbehavingGnss : public sf::SensorPlugin {
 public:
  explicit MisbehavingGnss(const sf::SensorSetup& setup) {
    sf::Params p(setup.params);
    throws_ = p.require<std::string>("mode") == "throw";
    p.finish();
  }

  void on_bytes(std::span<const std::uint8_t> bytes, sf::TimeNs t_receive_ns, sf::SensorContext& context) override {
    for (const std::uint8_t b : bytes) {
      if (b != '\n') {
        line_ += static_cast<char>(b);
        continue;
      }
      const std::string line = std::move(line_);
      line_.clear();
      on_line(line, t_receive_ns, context);
    }
  }

 private:
  void on_line(const std::string& line, sf::TimeNs t_receive_ns, sf::SensorContext& context) {
    if (line == "boom") {
      if (throws_) throw std::runtime_error("a bug in the plugin");
      return;
    }
    sf::GnssFix fix;
    sf::Measurement m;
    if (line == "nan") {
      fix.lat_deg = std::stod("nan");
      m.header.t_valid_ns = ++last_ns_;
    } else {
      const auto a = line.find(','), b = line.find(',', a + 1);
      m.header.t_valid_ns = last_ns_ = std::stoll(line.substr(0, a));
      fix.lat_deg = std::stod(line.substr(a + 1, b - a - 1));
      fix.lon_deg = std::stod(line.substr(b + 1));
    }
    fix.fix = sf::FixType::gps;
    fix.has_height = false;  // a 2-D fix: only the position matters here
    fix.cov_ned_m2 = Eigen::Matrix3d::Identity() * 0.25;
    m.header.t_receive_ns = t_receive_ns;
    m.data = fix;
    context.emit(std::move(m));
  }

  bool throws_ = false;
  std::string line_;
  sf::TimeNs last_ns_ = 0;
};

}  // namespace

SF_SENSOR_PLUGIN("misbehaving_gnss", MisbehavingGnss)
