#include "dds/participant.hpp"

#include <stdexcept>

#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>

#include "config/security_files.hpp"
#include "dds/participant_links.hpp"
#include "dds/security.hpp"

namespace sf {

namespace dds = eprosima::fastdds::dds;
using eprosima::fastrtps::rtps::IPLocator;
using eprosima::fastrtps::rtps::Locator_t;

DdsParticipantOptions DdsParticipantOptions::loopback(int domain) {
  DdsParticipantOptions o;
  o.domain = domain;
  o.interfaces = {"127.0.0.1"};
  o.peers = {"127.0.0.1"};
  return o;
}

void ParticipantDeleter::operator()(dds::DomainParticipant* p) const {
  if (p == nullptr) return;
  p->delete_contained_entities();
  dds::DomainParticipantFactory::get_instance()->delete_participant(p);
}

ParticipantPtr make_participant(const DdsParticipantOptions& options, dds::DomainParticipantListener* listener) {
  auto* factory = dds::DomainParticipantFactory::get_instance();
  dds::DomainParticipantQos qos = factory->get_default_participant_qos();
  if (!options.profiles_file.empty()) {
    if (factory->load_XML_profiles_file(options.profiles_file) != ReturnCode_t::RETCODE_OK)
      throw std::runtime_error(options.profiles_file + ": cannot load Fast DDS XML profiles");
    if (factory->get_participant_qos_from_profile(options.participant_profile, qos) != ReturnCode_t::RETCODE_OK)
      throw std::runtime_error(options.profiles_file + ": no participant profile '" + options.participant_profile +
                               "'");
  }
  qos.name(options.name);

  if (!options.interfaces.empty()) {
    // Replace the built-in transports (UDP on every interface + SHM) by UDP on the
    // allowed interfaces only, plus SHM, which never leaves the host.
    qos.transport().use_builtin_transports = false;
    auto udp = std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>();
    for (const auto& address : options.interfaces) udp->interfaceWhiteList.push_back(address);
    udp->maxInitialPeersRange = static_cast<std::uint32_t>(options.peer_participants);
    qos.transport().user_transports.push_back(udp);
    if (options.shared_memory) {
      qos.transport().user_transports.push_back(
          std::make_shared<eprosima::fastdds::rtps::SharedMemTransportDescriptor>());
    }
  }
  if (!options.peers.empty()) {
    // Unicast discovery: loopback has no MULTICAST flag here, and a radio link to
    // the shore should not carry multicast either.
    auto& builtin = qos.wire_protocol().builtin;
    for (const auto& address : options.peers) {
      Locator_t peer;
      peer.kind = LOCATOR_KIND_UDPv4;
      if (!IPLocator::setIPv4(peer, address))
        throw std::runtime_error("DDS peer '" + address + "' is not an IPv4 address");
      builtin.initialPeersList.push_back(peer);
    }
  }

  if (options.max_bytes_per_s > 0) apply_flow_control(qos, options.max_bytes_per_s);
  if (!options.discovery_servers.empty()) apply_discovery_servers(qos, options.discovery_servers);

  if (options.security) {
    check_security_files(*options.security);  // Fast DDS would say only "initialization error"
    apply_security(qos, *options.security);
  }

  dds::DomainParticipant* participant =
      factory->create_participant(options.domain, qos, listener,
                                  // Discovery callbacks only: with data_on_readers enabled here, DDS would call
                                  // the participant instead of each reader's on_data_available.
                                  dds::StatusMask::none());
  if (participant == nullptr)
    throw std::runtime_error("cannot create DDS participant on domain " + std::to_string(options.domain));
  return ParticipantPtr(participant);
}

}  // namespace sf
