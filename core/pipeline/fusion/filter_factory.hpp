#pragma once
// Builds one filter instance from its vessel-file entry: loads the plugin and
// hands it its setup (inputs with their mountings, params). Shared by the
// runtime and `seafuse evaluate`.

#include <memory>
#include <vector>

#include "config/vessel_config.hpp"
#include "fusion/filter_channel.hpp"
#include "plugins/plugin_loader.hpp"

namespace sf {

/// Throws ConfigError at the plugin key for a load failure or rejected params.
std::unique_ptr<FilterChannel> make_filter_channel(PluginLoader& loader, const FilterConfig& filter,
                                                   const std::vector<SensorConfig>& sensors,
                                                   FilterChannel::StateHandler on_state);

/// The plugin search path a vessel file implies: its plugin_path, then the defaults.
std::vector<std::filesystem::path> plugin_search_path(const VesselConfig& config);

/// Calls `make`, turning a non-ConfigError exception into a ConfigError at the
/// plugin key naming the instance.
template <class Make>
auto create_plugin_instance(const SourceMark& plugin_mark, const std::string& plugin, const std::string& instance,
                            Make make) {
  try {
    return make();
  } catch (const ConfigError&) {
    throw;
  } catch (const std::exception& e) {
    throw ConfigError(plugin_mark,
                      "plugin '" + plugin + "' rejected the configuration of '" + instance + "': " + e.what());
  }
}

}  // namespace sf
