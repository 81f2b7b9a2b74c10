#include "dds/participant_links.hpp"

#include <fastdds/rtps/attributes/ServerAttributes.h>
#include <fastrtps/utils/IPLocator.h>

#include <algorithm>
#include <cstdint>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>

namespace sf {

namespace dds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastdds::rtps;
using eprosima::fastrtps::rtps::IPLocator;
using eprosima::fastrtps::rtps::Locator_t;

namespace {

// Fast DDS's limited flow controller lets a period send up to max_bytes_per_period
// and then sleeps until the period has passed; every period lasts at least
// period_ms. So over any window W it sends at most cap × W + 2 × allowance: the
// shorter the period, the closer a short window keeps to the cap (a 1 s period
// would let a whole second's bytes out in one burst). But a message (a sample or
// a fragment) goes out only if it fits in what is left of the period, and the
// remainder is not carried over: a period wastes up to one message. Below one
// sample per period every sample is fragmented (≈ 60 B of headers per fragment).
// So: the shortest period that still carries 4 KiB (≥ 4 fused states of ≈ 0.95 kB
// on the wire, < 1 state lost per period), and never under 20 ms, where the
// sender's wake-ups (~1 ms late on a busy host) would cost several per cent.
constexpr long long kMinBytesPerPeriod = 4096;
constexpr long long kShortestPeriodMs = 20;
constexpr long long kLongestPeriodMs = 1000;

}  // namespace

rtps::FlowControllerDescriptor link_cap_descriptor(long long max_bytes_per_s) {
  if (max_bytes_per_s < 1)
    throw std::invalid_argument("DDS link cap must be at least 1 byte/s, not " + std::to_string(max_bytes_per_s));
  const long long period_ms = std::clamp((1000 * kMinBytesPerPeriod + max_bytes_per_s - 1) / max_bytes_per_s,
                                         kShortestPeriodMs, kLongestPeriodMs);
  // Rounded down, so the cap is never exceeded on average.
  const long long bytes = std::clamp(max_bytes_per_s / 1000 * period_ms + max_bytes_per_s % 1000 * period_ms / 1000,
                                     1LL, static_cast<long long>(std::numeric_limits<int32_t>::max()));
  rtps::FlowControllerDescriptor d;
  d.name = kLinkCapFlowController;  // Fast DDS keeps the pointer: a literal outlives it
  d.scheduler = rtps::FlowControllerSchedulerPolicy::FIFO;
  d.max_bytes_per_period = static_cast<int32_t>(bytes);
  d.period_ms = static_cast<uint64_t>(period_ms);
  return d;
}

void apply_flow_control(dds::DomainParticipantQos& qos, long long max_bytes_per_s) {
  qos.flow_controllers().push_back(
      std::make_shared<rtps::FlowControllerDescriptor>(link_cap_descriptor(max_bytes_per_s)));
}

void apply_discovery_servers(dds::DomainParticipantQos& qos, const std::vector<DdsDiscoveryServer>& servers) {
  if (servers.empty()) throw std::invalid_argument("no DDS discovery server given");
  auto& builtin = qos.wire_protocol().builtin;
  builtin.discovery_config.discoveryProtocol = eprosima::fastrtps::rtps::DiscoveryProtocol_t::CLIENT;
  builtin.discovery_config.m_DiscoveryServers.clear();
  for (const auto& server : servers) {
    const std::string where = server.address + ":" + std::to_string(server.port);
    rtps::RemoteServerAttributes remote;
    // The function `fastdds discovery -i <id>` itself calls, so the prefix follows
    // the installed Fast DDS (2.9: 44.53.<id>.5f.45.50.52.4f.53.49.4d.41, the id in
    // the third octet; some older releases put '0' + id in the last one).
    if (!rtps::get_server_client_default_guidPrefix(server.id, remote.guidPrefix))
      throw std::invalid_argument("DDS discovery server " + where + ": id " + std::to_string(server.id) +
                                  " is not in 0..255");
    if (server.port < 1 || server.port > 65535)
      throw std::invalid_argument("DDS discovery server " + where + ": port is not in 1..65535");
    Locator_t locator;
    locator.kind = LOCATOR_KIND_UDPv4;
    if (!IPLocator::isIPv4(server.address) || !IPLocator::setIPv4(locator, server.address))
      throw std::invalid_argument("DDS discovery server " + where + ": not an IPv4 address");
    locator.port = static_cast<uint32_t>(server.port);
    remote.metatrafficUnicastLocatorList.push_back(locator);
    builtin.discovery_config.m_DiscoveryServers.push_back(remote);
  }
  // Only the servers: peers would be a second, unintended way in.
  builtin.initialPeersList.clear();
}

}  // namespace sf
