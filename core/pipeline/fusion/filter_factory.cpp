#include "fusion/filter_factory.hpp"

namespace sf {

std::vector<std::filesystem::path> plugin_search_path(const VesselConfig& config) {
  std::vector<std::filesystem::path> path = config.plugin_path;
  for (auto& dir : PluginLoader::default_search_path()) path.push_back(std::move(dir));
  return path;
}

std::unique_ptr<FilterChannel> make_filter_channel(PluginLoader& loader, const FilterConfig& f,
                                                   const std::vector<SensorConfig>& sensors,
                                                   FilterChannel::StateHandler on_state) {
  std::shared_ptr<PluginLibrary> library;
  try {
    library = loader.load(f.plugin, PluginKind::filter);
  } catch (const PluginLoadError& e) {
    throw ConfigError(f.plugin_mark, e.what());
  }
  FilterSetup setup{f.name, {}, f.params};
  for (const auto& input : f.inputs) {
    for (const auto& s : sensors)
      if (s.name == input) setup.inputs.push_back({s.name, s.mounting});
  }
  auto plugin =
      create_plugin_instance(f.plugin_mark, f.plugin, f.name, [&] { return library->descriptor().make_filter(setup); });
  return std::make_unique<FilterChannel>(f.name, library, std::move(plugin), std::move(on_state));
}

}  // namespace sf
