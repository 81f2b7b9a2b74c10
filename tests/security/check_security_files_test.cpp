// check_security_files names the file and the reason, where Fast DDS 2.9 would
// say only "initialization error".

#include <gtest/gtest.h>

#include <fstream>
#include <stdexcept>
#include <string>

#include "config/security_files.hpp"
#include "test_pki.hpp"

namespace sf {
namespace {

// The message check_security_files throws, or "" when it accepts the files.
std::string problem_with(const DdsSecurityOptions& options) {
  try {
    check_security_files(options);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

class CheckSecurityFiles : public ::testing::Test {
 protected:
  const test::TestPki& pki = test::TestPki::get();
  std::string at(const std::string& name) const { return (pki / name).string(); }
};

TEST_F(CheckSecurityFiles, TheFleetsFilesPass) {
  EXPECT_EQ(problem_with(pki.options("publisher")), "");
  EXPECT_EQ(problem_with(pki.options("subscriber")), "");
  EXPECT_EQ(problem_with(pki.options("intruder", "other-ca")), "");  // consistent in its own world
}

TEST_F(CheckSecurityFiles, AMissingFile) {
  DdsSecurityOptions options = pki.options("publisher");
  options.governance = pki / "nope.p7s";
  EXPECT_EQ(problem_with(options), at("nope.p7s") + ": does not exist (the governance document)");
}

TEST_F(CheckSecurityFiles, ACertificateFromAnotherCa) {
  // Given the intruder's certificate (another CA, the subscriber's subject name)
  // presented to our fleet's identity CA
  DdsSecurityOptions options = pki.options("publisher");
  options.certificate = pki / "intruder.pem";
  options.private_key = pki / "intruder.key";
  EXPECT_EQ(problem_with(options), at("intruder.pem") + ": not signed by the identity CA " + at("ca.pem") +
                                       " (its issuer is 'CN=Other CA,O=Seafuse Test', the CA is "
                                       "'CN=Seafuse Test CA,O=Seafuse Test')");
}

TEST_F(CheckSecurityFiles, AKeyThatDoesNotMatchTheCertificate) {
  DdsSecurityOptions options = pki.options("publisher");
  options.private_key = pki / "subscriber.key";
  EXPECT_EQ(problem_with(options), at("subscriber.key") + ": does not match the certificate " + at("publisher.pem") +
                                       " (the certificate holds the public key of another key pair)");
}

TEST_F(CheckSecurityFiles, AGovernanceSignedByTheWrongCa) {
  DdsSecurityOptions options = pki.options("publisher");
  options.governance = pki / "other-governance.p7s";
  EXPECT_EQ(problem_with(options), at("other-governance.p7s") + ": not signed by the permissions CA " + at("ca.pem") +
                                       " (its signer is 'CN=Other CA,O=Seafuse Test')");
}

TEST_F(CheckSecurityFiles, ACaWithoutDigitalSignatureInKeyUsage) {
  // Given a fleet whose CA (identity and permissions CA) has keyUsage
  // keyCertSign, cRLSign only — Fast DDS 2.9 refuses it with "initialization
  // error" because OpenSSL refuses S/MIME signatures from such a certificate
  EXPECT_EQ(problem_with(pki.options("no-digsig-publisher", "no-digsig-ca")),
            at("no-digsig-ca.pem") +
                ": keyUsage lacks digitalSignature, which OpenSSL requires of the certificate that "
                "signs " +
                at("no-digsig-governance.p7s") + " (Fast DDS 2.9 then fails with only 'initialization error')");
}

TEST_F(CheckSecurityFiles, AnIdentityCaWithoutDigitalSignatureIsFine) {
  // Only the S/MIME signer needs digitalSignature: Fast DDS 2.9 verifies
  // identity certificates with no purpose (secure_delivery_test shows such a
  // pair exchanging data).
  DdsSecurityOptions options = pki.options("no-digsig-publisher", "no-digsig-ca");
  options.permissions_ca = pki / "ca.pem";
  options.governance = pki / "governance.p7s";
  options.permissions = pki / "permissions.p7s";
  EXPECT_EQ(problem_with(options), "");
}

TEST_F(CheckSecurityFiles, AnExpiredCertificate) {
  DdsSecurityOptions options = pki.options("publisher");
  options.certificate = pki / "expired.pem";
  options.private_key = pki / "expired.key";
  EXPECT_EQ(problem_with(options), at("expired.pem") + ": expired on 2020-01-02 00:00:00Z");
}

TEST_F(CheckSecurityFiles, ACertificateSignedWithAnAlgorithmFastDdsRefuses) {
  DdsSecurityOptions options = pki.options("publisher");
  options.certificate = pki / "sha384-publisher.pem";
  options.private_key = pki / "sha384-publisher.key";
  EXPECT_EQ(problem_with(options), at("sha384-publisher.pem") +
                                       ": signed with ecdsa-with-SHA384, which Fast DDS 2.9 refuses: sign "
                                       "with ecdsa-with-SHA256 or sha256WithRSAEncryption (openssl -sha256)");
}

TEST_F(CheckSecurityFiles, AFileThatIsNotACertificate) {
  DdsSecurityOptions options = pki.options("publisher");
  options.identity_ca = pki / "governance.xml";
  EXPECT_EQ(problem_with(options).rfind(at("governance.xml") + ": not an X.509 certificate in PEM form (", 0), 0u)
      << problem_with(options);
}

TEST_F(CheckSecurityFiles, AnUnsignedGovernance) {
  DdsSecurityOptions options = pki.options("publisher");
  options.governance = pki / "governance.xml";
  const std::string problem = problem_with(options);
  EXPECT_EQ(problem.rfind(at("governance.xml") + ": not an S/MIME document (", 0), 0u) << problem;
  EXPECT_NE(problem.find("sign it with openssl smime -sign -text"), std::string::npos) << problem;
}

TEST_F(CheckSecurityFiles, AGovernanceChangedAfterSigning) {
  // Given the governance with unauthenticated participants allowed after it was signed
  std::ifstream in(pki / "governance.p7s");
  std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  const std::string before = "<allow_unauthenticated_participants>false";
  ASSERT_NE(text.find(before), std::string::npos);
  text.replace(text.find(before), before.size(), "<allow_unauthenticated_participants>true");
  test::TempDir dir;
  DdsSecurityOptions options = pki.options("publisher");
  options.governance = dir.write("governance.p7s", text);
  const std::string problem = problem_with(options);
  EXPECT_EQ(
      problem.rfind(options.governance.string() + ": its S/MIME signature does not verify against the permissions CA " +
                        at("ca.pem") + " (",
                    0),
      0u)
      << problem;
}

TEST_F(CheckSecurityFiles, GovernanceAndPermissionsSwapped) {
  DdsSecurityOptions options = pki.options("publisher");
  std::swap(options.governance, options.permissions);
  EXPECT_EQ(problem_with(options), at("permissions.p7s") +
                                       ": the signed XML has no <domain_access_rules>: it is not a "
                                       "governance document");
}

}  // namespace
}  // namespace sf
