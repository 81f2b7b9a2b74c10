#pragma once
// `seafuse topics`, `seafuse echo <topic>` (any of seafuse's types) and
// `seafuse record`: the bus for users without a DDS toolchain.

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "dds/participant.hpp"

namespace sf {

/// Prints every topic announced within `listen_s`: name, type, writers, QoS.
/// Returns the number of topics.
std::size_t list_topics(const DdsParticipantOptions& dds, double listen_s, std::FILE* out);

struct BusReadOptions {
  DdsParticipantOptions dds;
  std::vector<std::string> topics;
  double discover_s = 10;   ///< how long to wait for each topic's writer (its type comes from it)
  std::uint64_t count = 0;  ///< stop after this many samples in all; 0: until stopped
  double timeout_s = 0;     ///< stop after this long; 0: no limit
  double idle_exit_s = 0;   ///< stop once no sample came for this long; 0: never
};

/// Prints each sample of every topic as a JSON line ({"topic": …, …}).
std::uint64_t echo_topics(const BusReadOptions& options, std::FILE* out);

enum class RecordFormat { jsonl, csv };
/// Writes every sample to `file`: JSON lines, or CSV (one topic only; columns
/// from the first sample, arrays flattened as name_0, name_1, …).
std::uint64_t record_topics(const BusReadOptions& options, const std::filesystem::path& file, RecordFormat format);

}  // namespace sf
