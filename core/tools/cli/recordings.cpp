#include "cli/recordings.hpp"

#include <stdexcept>

#include <spdlog/spdlog.h>

#include "run/runtime.hpp"

namespace sf {

VesselConfig recordings_pass(const VesselConfig& vessel, const std::string& live_hint) {
  VesselConfig pass = vessel;
  for (auto& s : pass.sensors) {
    if (s.transport.type != TransportConfig::Type::replay)
      throw std::runtime_error(vessel.file.string() + ": sensor " + s.name + " is live, not a recording: " + live_hint);
    s.transport.speed = 0;
  }
  pass.filters.clear();
  pass.dds.clear();
  pass.files.clear();
  pass.truth.reset();
  pass.survey.reset();
  return pass;
}

std::uint64_t replay_recordings(const VesselConfig& pass, FusionConsumer& consumer) {
  Runtime runtime(pass);
  runtime.add_consumer(consumer);
  const RunSummary summary = runtime.run(/*handle_signals=*/true);
  spdlog::info("{}: {} measurements replayed in {:.1f} s", pass.file.string(), summary.measurements_in, summary.wall_s);
  return summary.measurements_in;
}

}  // namespace sf
