#pragma once
// What a DDS participant is made with (a light header: the vessel file's reader
// fills it without pulling in Fast DDS).

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace sf {

/// DDS-Security (authentication, access control, encryption): the identity CA,
/// this participant's certificate and private key, the permissions CA, and the
/// signed governance and permissions documents (all PEM / S/MIME files).
struct DdsSecurityOptions {
  std::filesystem::path identity_ca;
  std::filesystem::path certificate;
  std::filesystem::path private_key;
  std::filesystem::path permissions_ca;
  std::filesystem::path governance;
  std::filesystem::path permissions;
};

/// A Fast DDS discovery server this participant is a client of (fleet mode:
/// several vessels and a shore station find each other through it).
struct DdsDiscoveryServer {
  std::string address;
  int port = 11811;
  /// The server's id as given to `fastdds discovery -i <id>` (0..255).
  int id = 0;
};

struct DdsParticipantOptions {
  int domain = 0;
  std::string name = "seafuse";
  /// Addresses of the interfaces to use; empty: Fast DDS's defaults (all).
  std::vector<std::string> interfaces;
  /// Unicast discovery peers (e.g. "127.0.0.1"); empty: multicast discovery.
  std::vector<std::string> peers;
  /// How many participants per peer host unicast discovery reaches: announcements
  /// go to this many ports of each peer (participant ids 0..n-1), and Fast DDS
  /// never reuses an id within a process. Fast DDS's own default is 4.
  int peer_participants = 16;
  bool shared_memory = true;
  /// Optional Fast DDS XML profiles file and the participant profile to take from it.
  std::string profiles_file;
  std::string participant_profile;
  /// Cap on the bytes per second all of this participant's writers send
  /// (a radio link to the shore); 0: no cap.
  long long max_bytes_per_s = 0;
  /// Non-empty: discover through these servers instead of by peers/multicast.
  std::vector<DdsDiscoveryServer> discovery_servers;
  std::optional<DdsSecurityOptions> security;

  /// Loopback only: UDP on 127.0.0.1 plus shared memory, unicast discovery. What
  /// every test and the demo use (only loopback may carry traffic here).
  static DdsParticipantOptions loopback(int domain);
};

}  // namespace sf
