#pragma once
// One sensor plugin over one recorded file, through the pipeline exactly as
// `seafuse run` replays it at speed 0: the same replay transport (a .sfcap record
// by record with its receive times, any other file in chunks stamped on
// arrival), the same SensorChannel (the SDK contract, the time checks, plugin
// exceptions caught and counted) and the same time-ordered queue. What
// `consumer` sees is what run would fuse. For `seafuse decode` and `import-sonde`.

#include <filesystem>
#include <memory>
#include <string>

#include "fusion/pipeline.hpp"
#include "fusion/sensor_channel.hpp"

namespace sf {

struct CaptureReplayResult {
  SensorCounters counters;
  MeasurementQueue::Stats queue;
};

/// `name` is the sensor's name in every measurement's header. `on_error` (may be
/// empty) sees each parse error as it happens, from the replay thread.
CaptureReplayResult replay_capture(const std::string& name, std::shared_ptr<PluginLibrary> library,
                                   std::unique_ptr<SensorPlugin> plugin, const std::filesystem::path& file,
                                   FusionConsumer& consumer, SensorChannel::ErrorObserver on_error = {});

}  // namespace sf
