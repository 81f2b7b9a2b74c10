#pragma once
// `seafuse echo`: subscribes to a fused-state topic and prints each sample.

#include <cstdint>
#include <cstdio>
#include <string>

#include "dds/participant.hpp"

namespace sf {

struct EchoOptions {
  DdsParticipantOptions dds;
  std::string topic;
  bool json = false;
  bool reliable = false;
  std::uint64_t every = 1;  ///< print one sample in this many
  std::uint64_t count = 0;  ///< stop after this many received; 0: until stopped
  double timeout_s = 0;     ///< stop after this long; 0: no limit
  double idle_exit_s = 0;   ///< stop once data stopped for this long; 0: never
};

/// Returns the number of samples received. Stops on SIGINT/SIGTERM too.
std::uint64_t echo_states(const EchoOptions& options, std::FILE* out);

}  // namespace sf
