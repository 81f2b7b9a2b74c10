#pragma once
// DDS-Security for one participant: the checked files (config/security_files.hpp)
// handed to Fast DDS's built-in plugins as participant properties.

#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>

#include "config/participant_config.hpp"

namespace sf {

/// Turns on authentication (builtin.PKI-DH), access control
/// (builtin.Access-Permissions) and encryption (builtin.AES-GCM-GMAC) with the
/// files of `options`, given to Fast DDS as file:// URIs of absolute paths.
void apply_security(eprosima::fastdds::dds::DomainParticipantQos& qos, const DdsSecurityOptions& options);

}  // namespace sf
