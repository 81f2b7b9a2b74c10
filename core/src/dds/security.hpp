#pragma once
// DDS-Security for one participant: its files checked before Fast DDS sees them,
// then handed to Fast DDS's built-in plugins as participant properties.

#include "dds/participant_config.hpp"

// Declared, not included: the vessel file's reader checks the files too and
// should not pull in Fast DDS for it.
namespace eprosima::fastdds::dds {
class DomainParticipantQos;
}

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

/// Turns on authentication (builtin.PKI-DH), access control
/// (builtin.Access-Permissions) and encryption (builtin.AES-GCM-GMAC) with the
/// files of `options`, given to Fast DDS as file:// URIs of absolute paths.
void apply_security(eprosima::fastdds::dds::DomainParticipantQos& qos, const DdsSecurityOptions& options);

}  // namespace sf
