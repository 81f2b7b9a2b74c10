#include "dds/security.hpp"

#include <filesystem>
#include <string>

namespace sf {

namespace {

namespace fs = std::filesystem;

std::string file_uri(const fs::path& file) {
  // Fast DDS strips "file://" and opens the rest as it is: no percent-encoding.
  return "file://" + fs::absolute(file).lexically_normal().string();
}

}  // namespace

void apply_security(eprosima::fastdds::dds::DomainParticipantQos& qos, const DdsSecurityOptions& options) {
  auto& properties = qos.properties().properties();
  // Replace rather than append: Fast DDS reads the first property of a name, which
  // could be one an XML profile set.
  const auto set = [&](const std::string& name, const std::string& value) {
    for (auto& property : properties) {
      if (property.name() == name) {
        property.value(value);
        return;
      }
    }
    properties.emplace_back(name, value);
  };
  set("dds.sec.auth.plugin", "builtin.PKI-DH");
  set("dds.sec.auth.builtin.PKI-DH.identity_ca", file_uri(options.identity_ca));
  set("dds.sec.auth.builtin.PKI-DH.identity_certificate", file_uri(options.certificate));
  set("dds.sec.auth.builtin.PKI-DH.private_key", file_uri(options.private_key));
  set("dds.sec.access.plugin", "builtin.Access-Permissions");
  set("dds.sec.access.builtin.Access-Permissions.permissions_ca", file_uri(options.permissions_ca));
  set("dds.sec.access.builtin.Access-Permissions.governance", file_uri(options.governance));
  set("dds.sec.access.builtin.Access-Permissions.permissions", file_uri(options.permissions));
  set("dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC");
}

}  // namespace sf
