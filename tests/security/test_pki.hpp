#pragma once
// A throw-away DDS-Security PKI, made once per test binary by make_test_pki.sh
// (see there for every file it holds).

#include <filesystem>
#include <string>

#include "config/participant_config.hpp"
#include "temp_dir.hpp"

namespace sf::test {

class TestPki {
 public:
  /// This test binary's PKI, made on first use; throws if `openssl` fails.
  static const TestPki& get();

  std::filesystem::path operator/(const std::string& name) const { return dir_ / name; }
  const std::filesystem::path& dir() const { return dir_.path(); }

  /// The files of a participant whose identity is <identity>.pem/.key, in the
  /// world of the CA <ca>.pem, which is both its identity and permissions CA
  /// and signed its governance and permissions ("ca": governance.p7s, …;
  /// "other-ca": other-governance.p7s, …).
  DdsSecurityOptions options(const std::string& identity, const std::string& ca = "ca") const;

 private:
  TestPki();
  TempDir dir_;
};

}  // namespace sf::test
