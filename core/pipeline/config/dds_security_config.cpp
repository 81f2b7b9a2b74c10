#include "config/dds_security_config.hpp"

#include <stdexcept>
#include <string>

#include "config/config_reading.hpp"
#include "config/security_files.hpp"

namespace sf {

namespace {

std::filesystem::path read_path(Params& p, const std::string& key, const std::filesystem::path& base_dir) {
  const YamlNode node = p.at(key);
  if (!node.defined()) p.missing(key);
  std::filesystem::path path = config::resolve(base_dir, Params::convert<std::string>(node));
  if (!config::is_file(path)) node.fail("file '" + path.string() + "' does not exist");
  return path;
}

}  // namespace

DdsSecurityOptions read_dds_security(YamlNode node, const std::filesystem::path& base_dir) {
  Params p(node);
  DdsSecurityOptions s;
  s.identity_ca = read_path(p, "identity_ca", base_dir);
  s.certificate = read_path(p, "certificate", base_dir);
  s.private_key = read_path(p, "private_key", base_dir);
  s.permissions_ca = read_path(p, "permissions_ca", base_dir);
  s.governance = read_path(p, "governance", base_dir);
  s.permissions = read_path(p, "permissions", base_dir);
  p.finish();
  try {
    check_security_files(s);
  } catch (const std::runtime_error& e) {
    node.fail(e.what());
  }
  return s;
}

}  // namespace sf
