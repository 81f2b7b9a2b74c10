#include "fusion/capture_replay.hpp"

#include "config/vessel_config.hpp"
#include "fusion/replay_driver.hpp"
#include "transport/replay_transport.hpp"

namespace sf {

namespace {
// The vessel file's default transport.chunk_bytes: the same chunking as run's replays.
const std::size_t kChunkBytes = TransportConfig{}.chunk_bytes;
}  // namespace

CaptureReplayResult replay_capture(const std::string& name, std::shared_ptr<PluginLibrary> library,
                                   std::unique_ptr<SensorPlugin> plugin, const std::filesystem::path& file,
                                   FusionConsumer& consumer, SensorChannel::ErrorObserver on_error) {
  if (!std::filesystem::is_regular_file(file)) throw std::runtime_error(file.string() + ": cannot open");
  Pipeline pipeline(MeasurementQueue::Options{});
  pipeline.add_consumer(consumer);
  SensorChannel channel(name, std::move(library), std::move(plugin), pipeline.queue());
  if (on_error) channel.observe_errors(std::move(on_error));
  auto transport = std::make_unique<ReplayTransport>(file, /*speed=*/0, kChunkBytes);
  ReplayTransport& replay = *transport;
  channel.attach(std::move(transport));
  channel.start();
  ReplayDriver driver({{&channel, &replay}}, pipeline.queue());
  driver.start();
  try {
    pipeline.fuse();
  } catch (...) {
    driver.stop();
    pipeline.queue().close();
    throw;
  }
  driver.join();
  return {channel.counters(), pipeline.queue().stats()};
}

}  // namespace sf
