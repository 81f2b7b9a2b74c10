// The security block of a DDS link, read from a vessel file: strict keys, paths
// relative to the vessel file, and every error at file:line:col.

#include "config/dds_security_config.hpp"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "test_pki.hpp"

namespace sf {
namespace {

class DdsSecurityConfig : public ::testing::Test {
 protected:
  // A vessel folder holding its PKI in pki/, as a deployment would.
  DdsSecurityConfig() {
    const auto& pki = test::TestPki::get();
    std::filesystem::create_directories(dir_ / "pki");
    for (const char* name :
         {"ca.pem", "publisher.pem", "publisher.key", "intruder.pem", "governance.p7s", "permissions.p7s"})
      std::filesystem::copy_file(pki / name, dir_ / "pki" / name);
  }

  // Reads `security:` of the text as a vessel file would.
  DdsSecurityOptions read(const std::string& yaml) {
    file_ = dir_.write("boat.yaml", yaml);
    const YAML::Node doc = YAML::LoadFile(file_.string());
    Params root(YamlNode{doc, file_.string(), ""});
    const YamlNode security = root.at("security");
    return read_dds_security(security, dir_.path());
  }

  // The error without its "<file>:" prefix ("" if none).
  std::string error_of(const std::string& yaml) {
    try {
      read(yaml);
    } catch (const ConfigError& e) {
      const std::string what = e.what();
      const std::string prefix = file_.string() + ":";
      EXPECT_EQ(what.rfind(prefix, 0), 0u) << what;
      return what.substr(prefix.size());
    }
    return "";
  }

  std::string in_pki(const std::string& name) const { return (dir_ / "pki" / name).string(); }

  test::TempDir dir_;
  std::filesystem::path file_;
};

constexpr const char* kValid = R"(security:
  identity_ca: pki/ca.pem
  certificate: pki/publisher.pem
  private_key: pki/publisher.key
  permissions_ca: pki/ca.pem
  governance: pki/governance.p7s
  permissions: pki/permissions.p7s
)";

TEST_F(DdsSecurityConfig, PathsAreRelativeToTheVesselFile) {
  const DdsSecurityOptions s = read(kValid);
  EXPECT_EQ(s.identity_ca, dir_ / "pki/ca.pem");
  EXPECT_EQ(s.certificate, dir_ / "pki/publisher.pem");
  EXPECT_EQ(s.private_key, dir_ / "pki/publisher.key");
  EXPECT_EQ(s.permissions_ca, dir_ / "pki/ca.pem");
  EXPECT_EQ(s.governance, dir_ / "pki/governance.p7s");
  EXPECT_EQ(s.permissions, dir_ / "pki/permissions.p7s");
}

TEST_F(DdsSecurityConfig, AnUnknownKey) {
  EXPECT_EQ(error_of(std::string(kValid) + "  password: secret\n"),
            "8:3: security: unknown key 'password' (expected one of: certificate governance identity_ca "
            "permissions permissions_ca private_key)");
}

TEST_F(DdsSecurityConfig, AMisspeltKey) {
  EXPECT_EQ(error_of(R"(security:
  identity_ca: pki/ca.pem
  certificate: pki/publisher.pem
  private_key: pki/publisher.key
  permissions_ca: pki/ca.pem
  goverance: pki/governance.p7s
  permissions: pki/permissions.p7s
)"),
            "6:3: security: unknown key 'goverance' (did you mean 'governance'?)");
}

TEST_F(DdsSecurityConfig, AMissingKey) {
  EXPECT_EQ(error_of(R"(security:
  identity_ca: pki/ca.pem
  certificate: pki/publisher.pem
  private_key: pki/publisher.key
  permissions_ca: pki/ca.pem
  governance: pki/governance.p7s
)"),
            "2:3: security: missing required key 'permissions'");
}

TEST_F(DdsSecurityConfig, AMissingFile) {
  EXPECT_EQ(error_of(R"(security:
  identity_ca: pki/ca.pem
  certificate: pki/shore.pem
  private_key: pki/publisher.key
  permissions_ca: pki/ca.pem
  governance: pki/governance.p7s
  permissions: pki/permissions.p7s
)"),
            "3:16: security.certificate: file '" + in_pki("shore.pem") + "' does not exist");
}

TEST_F(DdsSecurityConfig, AFileThatFailsItsCheckIsReportedAtTheBlock) {
  // Given the intruder's certificate (another CA) in place of the boat's
  EXPECT_EQ(error_of(R"(security:
  identity_ca: pki/ca.pem
  certificate: pki/intruder.pem
  private_key: pki/publisher.key
  permissions_ca: pki/ca.pem
  governance: pki/governance.p7s
  permissions: pki/permissions.p7s
)"),
            "2:3: security: " + in_pki("intruder.pem") + ": not signed by the identity CA " + in_pki("ca.pem") +
                " (its issuer is 'CN=Other CA,O=Seafuse Test', the CA is 'CN=Seafuse Test "
                "CA,O=Seafuse Test')");
}

}  // namespace
}  // namespace sf
