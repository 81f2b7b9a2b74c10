#include "config/security_files.hpp"

#include <openssl/err.h>
#include <openssl/objects.h>
#include <openssl/pem.h>
#include <openssl/pkcs7.h>
#include <openssl/x509.h>
#include <openssl/x509_vfy.h>
#include <openssl/x509v3.h>

#include <cerrno>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <memory>
#include <stdexcept>
#include <string>

namespace sf {

namespace {

namespace fs = std::filesystem;

// OpenSSL objects freed on scope exit.
template <auto Free>
struct Freer {
  template <class T>
  void operator()(T* p) const {
    Free(p);
  }
};
using BioPtr = std::unique_ptr<BIO, Freer<BIO_free_all>>;
using X509Ptr = std::unique_ptr<X509, Freer<X509_free>>;
using KeyPtr = std::unique_ptr<EVP_PKEY, Freer<EVP_PKEY_free>>;
using Pkcs7Ptr = std::unique_ptr<PKCS7, Freer<PKCS7_free>>;
using StorePtr = std::unique_ptr<X509_STORE, Freer<X509_STORE_free>>;
using StoreCtxPtr = std::unique_ptr<X509_STORE_CTX, Freer<X509_STORE_CTX_free>>;

[[noreturn]] void fail(const fs::path& file, const std::string& why) {
  throw std::runtime_error(file.string() + ": " + why);
}

// The first error OpenSSL queued (the root cause, e.g. "no start line") with its
// detail, and an empty queue for the next call.
std::string openssl_reason() {
  std::string reason;
  const char* data = nullptr;
  int flags = 0;
  while (unsigned long code = ERR_get_error_all(nullptr, nullptr, nullptr, &data, &flags)) {
    if (!reason.empty()) continue;
    const char* text = ERR_reason_error_string(code);
    reason = text ? text : "error " + std::to_string(code);
    if (data != nullptr && (flags & ERR_TXT_STRING) && *data != '\0') reason += ": " + std::string(data);
  }
  return reason.empty() ? "no detail from OpenSSL" : reason;
}

// `role` says what the file is for: "identity CA", "private key", ...
std::string read_file(const fs::path& file, const std::string& role) {
  std::error_code ec;
  const fs::file_status status = fs::status(file, ec);
  if (!fs::exists(status)) fail(file, "does not exist (the " + role + ")");
  if (!fs::is_regular_file(status)) fail(file, "is not a regular file (the " + role + ")");
  errno = 0;
  std::ifstream in(file, std::ios::binary);
  if (!in) fail(file, "cannot be read (" + std::string(std::strerror(errno)) + ")");
  std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  if (text.empty()) fail(file, "is empty (the " + role + ")");
  return text;
}

// The six files' contents, read once: every missing file is reported before
// any is parsed.
struct SecurityTexts {
  std::string identity_ca, certificate, private_key, permissions_ca, governance, permissions;
};

BioPtr memory_bio(const std::string& text) {
  return BioPtr(BIO_new_mem_buf(text.data(), static_cast<int>(text.size())));
}

std::string bio_text(BIO* bio) {
  char* data = nullptr;
  const long size = BIO_get_mem_data(bio, &data);
  return size > 0 ? std::string(data, static_cast<std::size_t>(size)) : std::string();
}

std::string name_of(const X509_NAME* name) {
  BioPtr out(BIO_new(BIO_s_mem()));
  X509_NAME_print_ex(out.get(), name, 0, XN_FLAG_RFC2253);
  return bio_text(out.get());
}

std::string time_of(const ASN1_TIME* t) {
  BioPtr out(BIO_new(BIO_s_mem()));
  ASN1_TIME_print_ex(out.get(), t, ASN1_DTFLGS_ISO8601);
  return bio_text(out.get());
}

bool has_key_usage(X509* cert, std::uint32_t usage) {
  // No keyUsage extension at all allows every usage.
  return (X509_get_extension_flags(cert) & EXFLAG_KUSAGE) == 0 || (X509_get_key_usage(cert) & usage) != 0;
}

X509Ptr parse_certificate(const fs::path& file, const std::string& pem) {
  ERR_clear_error();
  X509Ptr cert(PEM_read_bio_X509(memory_bio(pem).get(), nullptr, nullptr, nullptr));
  if (!cert) fail(file, "not an X.509 certificate in PEM form (" + openssl_reason() + ")");
  return cert;
}

// Fast DDS 2.9 (PKIDH and Access-Permissions) knows only these signature
// algorithms and refuses a CA or certificate signed otherwise (e.g. -sha384).
void check_signature_algorithm(const fs::path& file, X509* cert) {
  const int nid = X509_get_signature_nid(cert);
  if (nid == NID_ecdsa_with_SHA256 || nid == NID_sha256WithRSAEncryption || nid == NID_sha1WithRSAEncryption) return;
  fail(file, std::string("signed with ") + (nid == NID_undef ? "an unknown algorithm" : OBJ_nid2ln(nid)) +
                 ", which Fast DDS 2.9 refuses: sign with ecdsa-with-SHA256 or "
                 "sha256WithRSAEncryption (openssl -sha256)");
}

void check_dates(const fs::path& file, X509* cert) {
  if (X509_cmp_current_time(X509_get0_notBefore(cert)) > 0)
    fail(file, "not valid before " + time_of(X509_get0_notBefore(cert)));
  if (X509_cmp_current_time(X509_get0_notAfter(cert)) < 0)
    fail(file, "expired on " + time_of(X509_get0_notAfter(cert)));
}

void check_identity_ca(const fs::path& file, X509* ca) {
  check_signature_algorithm(file, ca);
  check_dates(file, ca);
  if (X509_check_ca(ca) == 0) fail(file, "not a CA certificate (no basicConstraints CA:TRUE)");
  if (!has_key_usage(ca, KU_KEY_CERT_SIGN))
    fail(file, "keyUsage lacks keyCertSign, so it cannot sign identity certificates");
}

void check_certificate(const fs::path& file, X509* cert, const fs::path& ca_file, X509* ca) {
  check_signature_algorithm(file, cert);
  if (X509_NAME_cmp(X509_get_issuer_name(cert), X509_get_subject_name(ca)) != 0) {
    fail(file, "not signed by the identity CA " + ca_file.string() + " (its issuer is '" +
                   name_of(X509_get_issuer_name(cert)) + "', the CA is '" + name_of(X509_get_subject_name(ca)) + "')");
  }
  ERR_clear_error();
  if (X509_verify(cert, X509_get0_pubkey(ca)) != 1) {
    fail(file, "not signed by the identity CA " + ca_file.string() +
                   " (the issuer's name matches, but the signature does not verify with the CA's key)");
  }
  check_dates(file, cert);
  // What Fast DDS itself runs (PKIDH verify_certificate), for anything left.
  StorePtr store(X509_STORE_new());
  X509_STORE_add_cert(store.get(), ca);
  StoreCtxPtr ctx(X509_STORE_CTX_new());
  X509_STORE_CTX_init(ctx.get(), store.get(), cert, nullptr);
  X509_STORE_CTX_set_flags(ctx.get(), X509_V_FLAG_CHECK_SS_SIGNATURE | X509_V_FLAG_POLICY_CHECK);
  if (X509_verify_cert(ctx.get()) != 1) {
    fail(file, "rejected by the identity CA " + ca_file.string() + " (" +
                   X509_verify_cert_error_string(X509_STORE_CTX_get_error(ctx.get())) + ")");
  }
  ERR_clear_error();
}

// Fast DDS passes no password for the key; never let OpenSSL prompt for one.
int no_password(char*, int, int, void*) { return 0; }

void check_private_key(const fs::path& file, const std::string& pem, const fs::path& cert_file, X509* cert) {
  ERR_clear_error();
  KeyPtr key(PEM_read_bio_PrivateKey(memory_bio(pem).get(), nullptr, no_password, nullptr));
  if (!key) {
    if (pem.find("ENCRYPTED") != std::string::npos)
      fail(file, "is encrypted; Fast DDS is given no password, so store the key unencrypted");
    fail(file, "not a private key in PEM form (" + openssl_reason() + ")");
  }
  if (X509_check_private_key(cert, key.get()) != 1) {
    ERR_clear_error();
    fail(file, "does not match the certificate " + cert_file.string() +
                   " (the certificate holds the public key of another key pair)");
  }
}

struct SignedDocument {
  const fs::path& file;
  const std::string& text;
  std::string role;          // "governance document", "permissions document"
  std::string root_element;  // what the signed XML must hold
};

// Governance and permissions: S/MIME (openssl smime -sign -text), verified the
// way Fast DDS's Access-Permissions plugin does (PKCS7_verify, PKCS7_TEXT,
// against a store holding the permissions CA only).
void check_signed_document(const SignedDocument& doc, const fs::path& ca_file, X509* ca) {
  ERR_clear_error();
  BIO* content_raw = nullptr;
  Pkcs7Ptr p7(SMIME_read_PKCS7(memory_bio(doc.text).get(), &content_raw));
  BioPtr content(content_raw);
  if (!p7) fail(doc.file, "not an S/MIME document (" + openssl_reason() + "); sign it with openssl smime -sign -text");
  if (!PKCS7_type_is_signed(p7.get())) fail(doc.file, "an S/MIME document that is not signed");

  STACK_OF(X509)* signers = PKCS7_get0_signers(p7.get(), nullptr, 0);
  X509* signer = signers != nullptr && sk_X509_num(signers) > 0 ? sk_X509_value(signers, 0) : nullptr;
  sk_X509_free(signers);  // the certificates themselves belong to p7
  if (signer == nullptr) fail(doc.file, "holds no signer certificate (" + openssl_reason() + ")");
  const bool signed_by_ca = X509_cmp(signer, ca) == 0;
  ERR_clear_error();
  if (!signed_by_ca && (X509_NAME_cmp(X509_get_issuer_name(signer), X509_get_subject_name(ca)) != 0 ||
                        X509_verify(signer, X509_get0_pubkey(ca)) != 1)) {
    ERR_clear_error();
    fail(doc.file, "not signed by the permissions CA " + ca_file.string() + " (its signer is '" +
                       name_of(X509_get_subject_name(signer)) + "')");
  }
  // OpenSSL's S/MIME signing purpose wants digitalSignature (or nonRepudiation)
  // in the signer's keyUsage; without it Fast DDS 2.9 says only
  // "initialization error" (openssl smime -verify: "unsuitable certificate purpose").
  if (!has_key_usage(signer, KU_DIGITAL_SIGNATURE | KU_NON_REPUDIATION)) {
    if (signed_by_ca) {
      fail(ca_file,
           "keyUsage lacks digitalSignature, which OpenSSL requires of the certificate "
           "that signs " +
               doc.file.string() + " (Fast DDS 2.9 then fails with only 'initialization error')");
    }
    fail(doc.file, "its signer '" + name_of(X509_get_subject_name(signer)) +
                       "' lacks digitalSignature in keyUsage, which OpenSSL requires of S/MIME signers");
  }

  StorePtr store(X509_STORE_new());
  X509_STORE_add_cert(store.get(), ca);
  BioPtr out(BIO_new(BIO_s_mem()));
  if (PKCS7_verify(p7.get(), nullptr, store.get(), content.get(), out.get(), PKCS7_TEXT) != 1) {
    fail(doc.file, "its S/MIME signature does not verify against the permissions CA " + ca_file.string() + " (" +
                       openssl_reason() + ")");
  }
  const std::string xml = bio_text(out.get());
  const auto start = xml.find_first_not_of(" \t\r\n");
  if (start == std::string::npos || xml[start] != '<')
    fail(doc.file, "the signed content is not XML (the " + doc.role + " must be XML)");
  if (xml.find("<" + doc.root_element) == std::string::npos)
    fail(doc.file, "the signed XML has no <" + doc.root_element + ">: it is not a " + doc.role);
}

}  // namespace

void check_security_files(const DdsSecurityOptions& options) {
  const SecurityTexts text{
      read_file(options.identity_ca, "identity CA"),        read_file(options.certificate, "certificate"),
      read_file(options.private_key, "private key"),        read_file(options.permissions_ca, "permissions CA"),
      read_file(options.governance, "governance document"), read_file(options.permissions, "permissions document")};

  const X509Ptr identity_ca = parse_certificate(options.identity_ca, text.identity_ca);
  check_identity_ca(options.identity_ca, identity_ca.get());
  const X509Ptr certificate = parse_certificate(options.certificate, text.certificate);
  check_certificate(options.certificate, certificate.get(), options.identity_ca, identity_ca.get());
  check_private_key(options.private_key, text.private_key, options.certificate, certificate.get());

  const X509Ptr permissions_ca = parse_certificate(options.permissions_ca, text.permissions_ca);
  check_signature_algorithm(options.permissions_ca, permissions_ca.get());
  check_dates(options.permissions_ca, permissions_ca.get());
  check_signed_document({options.governance, text.governance, "governance document", "domain_access_rules"},
                        options.permissions_ca, permissions_ca.get());
  check_signed_document({options.permissions, text.permissions, "permissions document", "permissions"},
                        options.permissions_ca, permissions_ca.get());
}

}  // namespace sf
