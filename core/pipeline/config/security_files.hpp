#pragma once
// DDS-Security for one participant: its files checked before Fast DDS sees them
// (the vessel file's reader calls this; dds/security.hpp hands them to Fast DDS).

#include "config/participant_config.hpp"

namespace sf {

/// Checks every file of `options` the way Fast DDS 2.9 will use it, because a bad
/// file there ends participant creation with only "initialization error" and no
/// log. Throws std::runtime_error "<file>: <why>" for the first problem found:
/// a file that is missing or unreadable; a CA or certificate that is not X.509
/// PEM, is out of its validity dates or is signed with an algorithm Fast DDS
/// refuses; a certificate not signed by the identity CA; a private key that does
/// not parse or does not match the certificate; a governance or permissions
/// document that is not S/MIME, is not signed by the permissions CA, whose signer
/// lacks digitalSignature in keyUsage, or whose signed content is not the
/// expected XML. Call it before make_participant (which does, when
/// DdsParticipantOptions::security is set).
void check_security_files(const DdsSecurityOptions& options);

}  // namespace sf
