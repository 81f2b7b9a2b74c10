#pragma once
/// @file
/// The one registration point of a plugin: a single macro in its .cpp.
///
/// ```
/// class MyGps : public sf::SensorPlugin { public: explicit MyGps(const sf::SensorSetup&); … };
/// SF_SENSOR_PLUGIN("my_gps", MyGps)
/// ```
/// The name must match the library's file name (`my_gps.so`), which the runtime
/// finds on its plugin search path when a vessel file says `plugin: my_gps`.
///
/// The macro exports two C symbols. `sf_plugin_abi_version` is read first, and only
/// when it equals the runtime's kAbiVersion is `sf_plugin_descriptor` called, so a
/// plugin built against another SDK is refused before any of its types are used.

#include <cstdint>
#include <memory>

#include "sf/abi.hpp"
#include "sf/filter_plugin.hpp"
#include "sf/sensor_plugin.hpp"

namespace sf {

enum class PluginKind : std::uint32_t { sensor = 1, filter = 2 };

struct PluginDescriptor {
  std::uint32_t abi_version;
  PluginKind kind;
  const char* name;
  SensorFactory make_sensor;  ///< set when kind == sensor
  FilterFactory make_filter;  ///< set when kind == filter
};

}  // namespace sf

#define SF_PLUGIN_EXPORT_ extern "C" __attribute__((visibility("default")))

#define SF_PLUGIN_ABI_SYMBOL_ \
  SF_PLUGIN_EXPORT_ std::uint32_t sf_plugin_abi_version() { return ::sf::kAbiVersion; }

/// Declares a sensor plugin: `Class` derives from sf::SensorPlugin and is
/// constructible from `const sf::SensorSetup&`.
#define SF_SENSOR_PLUGIN(plugin_name, Class)                                        \
  SF_PLUGIN_ABI_SYMBOL_                                                             \
  SF_PLUGIN_EXPORT_ const ::sf::PluginDescriptor* sf_plugin_descriptor() {          \
    static const ::sf::PluginDescriptor descriptor{                                 \
        ::sf::kAbiVersion, ::sf::PluginKind::sensor, plugin_name,                   \
        [](const ::sf::SensorSetup& setup) -> std::unique_ptr<::sf::SensorPlugin> { \
          return std::make_unique<Class>(setup);                                    \
        },                                                                          \
        nullptr};                                                                   \
    return &descriptor;                                                             \
  }

/// Declares a filter plugin: `Class` derives from sf::FilterPlugin and is
/// constructible from `const sf::FilterSetup&`.
#define SF_FILTER_PLUGIN(plugin_name, Class)                                        \
  SF_PLUGIN_ABI_SYMBOL_                                                             \
  SF_PLUGIN_EXPORT_ const ::sf::PluginDescriptor* sf_plugin_descriptor() {          \
    static const ::sf::PluginDescriptor descriptor{                                 \
        ::sf::kAbiVersion, ::sf::PluginKind::filter, plugin_name, nullptr,          \
        [](const ::sf::FilterSetup& setup) -> std::unique_ptr<::sf::FilterPlugin> { \
          return std::make_unique<Class>(setup);                                    \
        }};                                                                         \
    return &descriptor;                                                             \
  }
