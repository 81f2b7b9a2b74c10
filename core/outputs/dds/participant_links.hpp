#pragma once
// The links a participant talks over when it is not on a LAN: a bandwidth cap for
// a radio link to the shore, and discovery through Fast DDS discovery servers
// (fleet mode). Both edit the participant QoS before the participant is created.

#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <fastdds/rtps/flowcontrol/FlowControllerDescriptor.hpp>
#include <vector>

#include "dds/participant.hpp"

namespace sf {

/// The flow controller apply_flow_control() registers. TopicWriter points every
/// writer of a participant that has one at it.
inline constexpr char kLinkCapFlowController[] = "seafuse_link_cap";

/// What a cap of `max_bytes_per_s` becomes: `max_bytes_per_period` bytes per
/// `period_ms` (FIFO). Over any window of W seconds the participant's writers send
/// at most max_bytes_per_s × W + 2 × max_bytes_per_period bytes. Throws
/// std::invalid_argument when max_bytes_per_s < 1.
eprosima::fastdds::rtps::FlowControllerDescriptor link_cap_descriptor(long long max_bytes_per_s);

/// Registers the link-cap flow controller (kLinkCapFlowController) in the QoS. The
/// cap counts RTPS message bytes of user writers (data, fragments, piggybacked
/// heartbeats, repairs), not IP/UDP headers nor discovery traffic. A reader in the
/// same process is served past the transports (Fast DDS intraprocess delivery), so
/// without the cap.
void apply_flow_control(eprosima::fastdds::dds::DomainParticipantQos& qos, long long max_bytes_per_s);

/// Makes the participant a discovery CLIENT of each server (UDPv4 address:port,
/// GUID prefix that of `fastdds discovery -i <id>`), instead of discovering by
/// initial peers or multicast: the initial peers are cleared. Transports are left
/// as they are (loopback-only stays loopback-only). Throws std::invalid_argument on
/// an empty list, a non-IPv4 address, a port outside 1..65535 or an id outside 0..255.
void apply_discovery_servers(eprosima::fastdds::dds::DomainParticipantQos& qos,
                             const std::vector<DdsDiscoveryServer>& servers);

}  // namespace sf
