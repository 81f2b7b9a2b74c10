#include "plugins/plugin_loader.hpp"

#include <cstdlib>
#include <sstream>

#include <dlfcn.h>

#include <boost/dll/runtime_symbol_info.hpp>

namespace sf {

PluginLoader::PluginLoader(std::vector<std::filesystem::path> search_path) : search_path_(std::move(search_path)) {}

std::vector<std::filesystem::path> PluginLoader::default_search_path() {
  std::vector<std::filesystem::path> path;
  if (const char* env = std::getenv("SEAFUSE_PLUGIN_PATH")) {
    std::stringstream dirs(env);
    for (std::string dir; std::getline(dirs, dir, ':');)
      if (!dir.empty()) path.emplace_back(dir);
  }
  const std::filesystem::path exe(boost::dll::program_location().string());
  path.push_back((exe.parent_path() / ".." / "lib" / "seafuse" / "plugins").lexically_normal());
  return path;
}

std::shared_ptr<PluginLibrary> PluginLoader::load_file(const std::filesystem::path& path) {
  boost::dll::shared_library library;
  boost::system::error_code ec;
  library.load(boost::dll::fs::path(path.string()), ec, boost::dll::load_mode::rtld_now);
  if (ec) {
    // dlerror() holds the precise reason (an unresolved symbol, a wrong ELF class);
    // Boost's error code only says that loading failed.
    const char* reason = ::dlerror();
    throw PluginLoadError(path.string() + ": cannot load: " + (reason ? reason : ec.message()));
  }
  if (!library.has("sf_plugin_abi_version") || !library.has("sf_plugin_descriptor")) {
    throw PluginLoadError(path.string() +
                          ": not a seafuse plugin (no sf_plugin_abi_version/sf_plugin_descriptor "
                          "symbol; declare it with SF_SENSOR_PLUGIN or SF_FILTER_PLUGIN)");
  }
  const std::uint32_t abi = library.get<std::uint32_t()>("sf_plugin_abi_version")();
  if (abi != kAbiVersion) {
    throw PluginLoadError(path.string() + ": built against seafuse SDK ABI " + std::to_string(abi) +
                          ", this runtime needs ABI " + std::to_string(kAbiVersion) + "; rebuild the plugin");
  }
  const PluginDescriptor* descriptor = library.get<const PluginDescriptor*()>("sf_plugin_descriptor")();
  if (descriptor == nullptr || descriptor->abi_version != kAbiVersion || descriptor->name == nullptr)
    throw PluginLoadError(path.string() + ": plugin descriptor is invalid");
  return std::make_shared<PluginLibrary>(std::move(library), descriptor, path);
}

std::shared_ptr<PluginLibrary> PluginLoader::load(const std::string& name, PluginKind kind) {
  if (auto it = loaded_.find(name); it != loaded_.end()) {
    if (it->second->descriptor().kind != kind)
      throw PluginLoadError(it->second->path().string() + ": '" + name + "' is a " +
                            (kind == PluginKind::sensor ? "filter" : "sensor") + " plugin, not a " +
                            (kind == PluginKind::sensor ? "sensor" : "filter") + " plugin");
    return it->second;
  }
  const std::string file_name = name + ".so";
  std::string looked;
  for (const auto& dir : search_path_) {
    const std::filesystem::path candidate = dir / file_name;
    looked += " " + candidate.string();
    if (!std::filesystem::exists(candidate)) continue;
    auto library = load_file(candidate);
    if (library->descriptor().name != name)
      throw PluginLoadError(candidate.string() + ": declares plugin '" + library->descriptor().name + "', expected '" +
                            name + "'");
    loaded_.emplace(name, library);
    return load(name, kind);  // checks the kind
  }
  throw PluginLoadError(file_name + ": plugin not found; looked for:" + looked);
}

}  // namespace sf
