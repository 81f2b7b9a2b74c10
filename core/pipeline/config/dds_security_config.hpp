#pragma once
// The `security:` block of a DDS link in the vessel file: the six DDS-Security
// files, every one required, paths relative to the vessel file's folder.
//
//   security:
//     identity_ca: pki/ca.pem            # CA that signed every participant's certificate
//     certificate: pki/boat.pem          # this participant's identity
//     private_key: pki/boat.key          # its key, PEM, unencrypted
//     permissions_ca: pki/ca.pem         # CA that signed the two documents below
//     governance: pki/governance.p7s     # S/MIME (openssl smime -sign -text)
//     permissions: pki/permissions.p7s   # S/MIME, grants this certificate's subject

#include <filesystem>

#include "config/participant_config.hpp"
#include "sf/params.hpp"

namespace sf {

/// Reads the block strictly (unknown key, missing key, a file that does not
/// exist: ConfigError "file:line:col: …"), then checks the files' contents with
/// check_security_files (dds/security.hpp) so that a wrong certificate or
/// signature stops start-up at the block, with the reason.
DdsSecurityOptions read_dds_security(YamlNode node, const std::filesystem::path& base_dir);

}  // namespace sf
