#include <gtest/gtest.h>

#include "plugins/plugin_loader.hpp"

namespace sf {
namespace {

template <class F>
std::string load_error(F f) {
  try {
    f();
  } catch (const PluginLoadError& e) {
    return e.what();
  }
  return "";
}

TEST(PluginLoader, LoadsAGoodPluginAndMakesInstances) {
  PluginLoader loader({SF_TEST_PLUGIN_DIR});
  auto library = loader.load("topcon_gps", PluginKind::sensor);
  EXPECT_EQ(std::string(library->descriptor().name), "topcon_gps");
  EXPECT_EQ(library->descriptor().abi_version, kAbiVersion);
  auto plugin = library->descriptor().make_sensor(SensorSetup{"gps", {}, {}});
  EXPECT_NE(plugin, nullptr);
  EXPECT_EQ(loader.load("topcon_gps", PluginKind::sensor), library);  // loaded once
}

TEST(PluginLoader, MissingFileNamesTheFileAndWhereItLooked) {
  PluginLoader loader({"/nonexistent/a", "/nonexistent/b"});
  EXPECT_EQ(load_error([&] { loader.load("topcon_gps", PluginKind::sensor); }),
            "topcon_gps.so: plugin not found; looked for: /nonexistent/a/topcon_gps.so "
            "/nonexistent/b/topcon_gps.so");
}

TEST(PluginLoader, AbiMismatchIsRefused) {
  const std::string path = std::string(SF_TEST_FIXTURE_PLUGIN_DIR) + "/abi_mismatch_plugin.so";
  EXPECT_EQ(load_error([&] { PluginLoader::load_file(path); }),
            path + ": built against seafuse SDK ABI " + std::to_string(kAbiVersion + 1) + ", this runtime needs ABI " +
                std::to_string(kAbiVersion) + "; rebuild the plugin");
}

TEST(PluginLoader, LibraryWithoutEntryPointsIsRefused) {
  const std::string path = std::string(SF_TEST_FIXTURE_PLUGIN_DIR) + "/not_a_plugin.so";
  const std::string e = load_error([&] { PluginLoader::load_file(path); });
  EXPECT_EQ(e.rfind(path + ": not a seafuse plugin", 0), 0u) << e;
}

TEST(PluginLoader, FileThatIsNotALibraryGivesTheLinkerReason) {
  const std::string path = std::string(SF_TEST_SOURCE_DIR) + "/CMakeLists.txt";
  const std::string e = load_error([&] { PluginLoader::load_file(path); });
  EXPECT_EQ(e.rfind(path + ": cannot load: ", 0), 0u) << e;
  EXPECT_NE(e.find("invalid ELF header"), std::string::npos) << e;
}

TEST(PluginLoader, WrongKindIsRefused) {
  PluginLoader loader({SF_TEST_PLUGIN_DIR});
  const std::string e = load_error([&] { loader.load("linear_kf", PluginKind::sensor); });
  EXPECT_NE(e.find("'linear_kf' is a filter plugin, not a sensor plugin"), std::string::npos) << e;
}

}  // namespace
}  // namespace sf
