// Measurement queue throughput (Google Benchmark): 4 producer threads, each a
// replay source pushing IMU samples in time order with the replay driver's
// back-pressure (wait_for_space before each push), and the fusion side popping in
// time order on the benchmark's thread until every source has finished. Reported
// as records/s through push and ordered pop together, wall clock (the producers
// and the consumer share the machine's cores). `scripts/bench` runs it.
//
// The producers keep within `lead` records of the slowest one, as the runtime's one
// replay thread keeps its files together (replay_driver.hpp). Without that the
// queue deadlocks: fast sources fill it to capacity − capacity/8, where every
// wait_for_space() blocks, while the slowest source's watermark holds back every
// release (the forced release happens only at full capacity, which back-pressured
// pushes never reach).

#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <thread>
#include <vector>

#include "queue/measurement_queue.hpp"

namespace sf {
namespace {

constexpr int kMaxProducers = 4;
constexpr std::int64_t kRecords = 1'000'000;  // per iteration, over all producers

void BM_QueuePushPop(benchmark::State& state) {
  const auto capacity = static_cast<std::size_t>(state.range(0));
  const int producer_count = static_cast<int>(state.range(1));
  const std::int64_t per_producer = kRecords / producer_count;
  // How far (records) a producer may run ahead of the slowest: the heap then holds
  // at most a quarter of its capacity, and back-pressure never blocks.
  const auto lead = static_cast<std::int64_t>(capacity / (4 * producer_count));
  std::uint64_t released = 0, forced = 0;
  for (auto _ : state) {
    MeasurementQueue queue(MeasurementQueue::Options{std::chrono::milliseconds(100), capacity});
    std::vector<SourceId> ids;
    for (int p = 0; p < producer_count; ++p) ids.push_back(queue.add_source("imu" + std::to_string(p), false));
    std::array<std::atomic<std::int64_t>, kMaxProducers> progress{};
    auto slowest = [&] {
      std::int64_t v = progress[0].load(std::memory_order_relaxed);
      for (int p = 1; p < producer_count; ++p) v = std::min(v, progress[p].load(std::memory_order_relaxed));
      return v;
    };
    std::vector<std::thread> producers;
    for (int p = 0; p < producer_count; ++p)
      producers.emplace_back([&, id = ids[p], p] {
        Measurement m;
        m.data = ImuSample{};
        for (std::int64_t i = 0; i < per_producer; ++i) {
          while (i > slowest() + lead) std::this_thread::yield();
          // 100 Hz each, the sources interleaved by a quarter period.
          m.header.t_valid_ns = i * 10'000'000 + p * 2'500'000;
          m.header.seq = static_cast<std::uint64_t>(i);
          if (!queue.wait_for_space()) return;
          queue.push(id, m);
          progress[p].store(i + 1, std::memory_order_relaxed);
        }
        progress[p].store(per_producer + lead, std::memory_order_relaxed);
        queue.finish_source(id);
      });
    while (auto item = queue.pop()) benchmark::DoNotOptimize(item->measurement.header.t_valid_ns);
    for (auto& t : producers) t.join();
    released += queue.stats().released;
    forced += queue.stats().forced;
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(released));
  state.counters["forced"] = static_cast<double>(forced);
}
// {capacity, producers}: the runtime's default capacity (65536) and a small one;
// one producer for comparison (no contention between producers).
BENCHMARK(BM_QueuePushPop)
    ->Args({65536, 4})
    ->Args({1024, 4})
    ->Args({65536, 1})
    ->ArgNames({"capacity", "producers"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
}  // namespace sf

BENCHMARK_MAIN();
