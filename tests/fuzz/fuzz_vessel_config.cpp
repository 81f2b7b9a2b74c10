// libFuzzer target: the vessel file loader, load_vessel_config(), and the strict
// `params` readers of the sensor plugins that expose one (run, as the runtime
// does while validating, for each sensor naming that plugin). Rejecting a file
// with sf::ConfigError is the documented behaviour; any other exception escapes
// and counts as a failure: a bad vessel file must always be reported with
// file:line:col.
//
// The input is written to vessel.yaml in a scratch folder that also holds the
// files a vessel file may name (replay captures, a truth trajectory, a Fast DDS
// profiles file), so that seeds get past the "file does not exist" checks.

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "compass_config.hpp"
#include "config/vessel_config.hpp"
#include "fuzz_harness.hpp"
#include "microstrain_gx2_plugin.hpp"
#include "ysi_config.hpp"

namespace {

namespace fs = std::filesystem;

class ScratchFolder {
 public:
  ScratchFolder() {
    std::string pattern = (fs::temp_directory_path() / "seafuse-fuzz-XXXXXX").string();
    if (!mkdtemp(pattern.data())) sf::fuzz::fail("cannot create a scratch folder");
    dir_ = pattern;
    for (const char* name :
         {"gps_main.nmea", "imu.sfcap", "compass.sfcap", "sonde.sfcap", "truth.csv", "profiles.xml"}) {
      std::ofstream(dir_ / name) << "x\n";
    }
  }
  ~ScratchFolder() {
    std::error_code ignored;
    fs::remove_all(dir_, ignored);
  }
  fs::path write(const std::uint8_t* data, std::size_t size) const {
    const fs::path file = dir_ / "vessel.yaml";
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    return file;
  }

 private:
  fs::path dir_;
};

// What the runtime does with each sensor's params before opening anything.
void read_plugin_params(const sf::SensorConfig& sensor) {
  try {
    if (sensor.plugin == "nmea_compass") {
      (void)sf::compass_config_from_yaml(sensor.params);
    } else if (sensor.plugin == "microstrain_gx2") {
      (void)sf::gx2_plugin_config_from_yaml(sensor.params, sensor.mounting);
    } else if (sensor.plugin == "ysi_sonde") {
      (void)sf::ysi_config_from_yaml(sensor.params);
    }
  } catch (const sf::ConfigError& e) {
    sf::fuzz::require(e.where().line >= 0 && e.where().column >= 0, "negative mark");
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const ScratchFolder scratch;
  const fs::path file = scratch.write(data, size);
  try {
    const sf::VesselConfig vessel = sf::load_vessel_config(file);
    sf::fuzz::require(!vessel.sensors.empty(), "a vessel without sensors was accepted");
    for (const auto& sensor : vessel.sensors) read_plugin_params(sensor);
  } catch (const sf::ConfigError& e) {
    sf::fuzz::require(e.where().line >= 0 && e.where().column >= 0, "negative mark");
    sf::fuzz::require(!e.message().empty(), "ConfigError without a message");
  }
  return 0;
}
