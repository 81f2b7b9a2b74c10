#include "test_pki.hpp"

#include <cstdlib>
#include <fstream>
#include <iterator>
#include <stdexcept>

namespace sf::test {

TestPki::TestPki() {
  const std::string script = SF_TEST_SOURCE_DIR "/tests/security/make_test_pki.sh";
  const auto log = dir_ / "make_test_pki.log";
  const std::string command = "'" + script + "' '" + dir_.path().string() + "' > '" + log.string() + "' 2>&1";
  if (std::system(command.c_str()) != 0) {
    std::ifstream in(log);
    throw std::runtime_error("make_test_pki.sh failed: " +
                             std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()));
  }
}

const TestPki& TestPki::get() {
  static const TestPki pki;
  return pki;
}

DdsSecurityOptions TestPki::options(const std::string& identity, const std::string& ca) const {
  // "ca" signed governance.p7s, "other-ca" signed other-governance.p7s.
  const std::string documents = ca.substr(0, ca.size() - 2);
  DdsSecurityOptions o;
  o.identity_ca = dir_ / (ca + ".pem");
  o.certificate = dir_ / (identity + ".pem");
  o.private_key = dir_ / (identity + ".key");
  o.permissions_ca = dir_ / (ca + ".pem");
  o.governance = dir_ / (documents + "governance.p7s");
  o.permissions = dir_ / (documents + "permissions.p7s");
  return o;
}

}  // namespace sf::test
