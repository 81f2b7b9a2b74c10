#pragma once
// Finds plugin libraries on the search path and loads them with Boost.DLL.

#include <filesystem>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <boost/dll/shared_library.hpp>

#include "sf/plugin_export.hpp"

namespace sf {

/// A plugin library could not be used; what() names the file and the reason.
class PluginLoadError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A loaded plugin library. Objects it created must be destroyed before it.
class PluginLibrary {
 public:
  PluginLibrary(boost::dll::shared_library library, const PluginDescriptor* descriptor, std::filesystem::path path)
      : library_(std::move(library)), descriptor_(descriptor), path_(std::move(path)) {}

  const PluginDescriptor& descriptor() const { return *descriptor_; }
  const std::filesystem::path& path() const { return path_; }

 private:
  boost::dll::shared_library library_;
  const PluginDescriptor* descriptor_;
  std::filesystem::path path_;
};

class PluginLoader {
 public:
  explicit PluginLoader(std::vector<std::filesystem::path> search_path);

  /// The default search path: $SEAFUSE_PLUGIN_PATH (colon-separated), then
  /// ../lib/seafuse/plugins next to the running executable.
  static std::vector<std::filesystem::path> default_search_path();

  /// Loads `<name>.so` from the first folder that has it (each library once).
  /// Throws PluginLoadError naming the file and the reason.
  std::shared_ptr<PluginLibrary> load(const std::string& name, PluginKind kind);

  /// Loads one library file directly.
  static std::shared_ptr<PluginLibrary> load_file(const std::filesystem::path& path);

  const std::vector<std::filesystem::path>& search_path() const { return search_path_; }

 private:
  std::vector<std::filesystem::path> search_path_;
  std::map<std::string, std::shared_ptr<PluginLibrary>> loaded_;
};

}  // namespace sf
