#include "collect/fleet_collector.hpp"

#include <algorithm>
#include <chrono>
#include <thread>

#include <spdlog/spdlog.h>
#include <nlohmann/json.hpp>

#include "DiagnosticsPubSubTypes.h"
#include "collect/fleet_rows.hpp"
#include "collect/row_buffer.hpp"
#include "dds/fused_state_topic.hpp"
#include "dds/participant.hpp"
#include "dds/water_quality_topic.hpp"

namespace sf {

namespace {

using Clock = std::chrono::steady_clock;
using eprosima::fastdds::dds::SampleInfo;

std::int64_t wall_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch())
      .count();
}

// The QoS the vessels write with (docs/subscribing.md): a reader asks for no more.
const TopicQos kRecordQos = water_quality_qos(100000);
const TopicQos kStateQos{false, 100, false};
const TopicQos kDiagnosticsQos{true, 1, true};

/// One vessel's readers; each row goes into the buffer with its publication time.
struct VesselReaders {
  std::vector<std::unique_ptr<WaterQualityReader>> records;
  std::unique_ptr<FusedStateReader> state;
  std::unique_ptr<TopicReader<msg::SensorDiagnostics, msg::SensorDiagnosticsPubSubType>> sensors;
  std::unique_ptr<TopicReader<msg::FilterDiagnostics, msg::FilterDiagnosticsPubSubType>> filters;
  std::unique_ptr<TopicReader<msg::OutputDiagnostics, msg::OutputDiagnosticsPubSubType>> outputs;
};

double percentile(std::vector<double>& v, double q) {
  if (v.empty()) return 0;
  const auto k = static_cast<std::size_t>(q * static_cast<double>(v.size() - 1));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}

}  // namespace

struct FleetCollector::Impl {
  explicit Impl(ShoreConfig c) : config(std::move(c)), buffer(config.buffer_rows) {}

  ShoreConfig config;
  RowBuffer buffer;
  std::atomic<std::uint64_t> refused{0};
  CollectorStats stats;
  std::vector<double> latencies_ms;  ///< of committed rows, up to kMaxLatencies
  static constexpr std::size_t kMaxLatencies = 4'000'000;

  std::function<void(std::uint64_t)> count_refused() {
    return [this](std::uint64_t n) { refused += n; };
  }

  template <class Message>
  auto feed(std::function<FleetRow(const Message&)> to_row) {
    return std::function<void(const Message&, const SampleInfo&)>(
        [this, to_row](const Message& m, const SampleInfo& info) {
          FleetRow row = to_row(m);
          row.published_ns = info.source_timestamp.to_ns();
          if (buffer.push(std::move(row))) return;
          // Once at the first row given up, then at each power of ten: not a line per row.
          const std::uint64_t given_up = buffer.counts().given_up;
          for (std::uint64_t p = 1; p <= given_up; p *= 10)
            if (p == given_up)
              spdlog::warn(
                  "collector: buffer full ({} rows): {} oldest given up so far (the boats' GeoPackages "
                  "keep them: --backfill)",
                  config.buffer_rows, given_up);
        });
  }

  VesselReaders subscribe(eprosima::fastdds::dds::DomainParticipant& p, const ShoreVessel& v) {
    VesselReaders r;
    for (const auto& [topic, table] :
         {std::pair{v.water_quality, FleetTable::samples}, std::pair{v.soundings, FleetTable::soundings}}) {
      if (topic.empty()) continue;
      r.records.push_back(std::make_unique<WaterQualityReader>(
          p, topic, kRecordQos, feed<msg::WaterQualitySample>([table = table](const msg::WaterQualitySample& m) {
            return placed_record_row(table, m);
          }),
          count_refused()));
    }
    if (!v.state.empty())
      r.state =
          std::make_unique<FusedStateReader>(p, v.state, kStateQos, feed<msg::FusedState>(track_row), count_refused());
    if (!v.diagnostics.empty()) {
      const auto health = [](const auto& m) { return health_row(m); };
      r.sensors = std::make_unique<decltype(r.sensors)::element_type>(
          p, v.diagnostics + "/sensors", kDiagnosticsQos, feed<msg::SensorDiagnostics>(health), count_refused());
      r.filters = std::make_unique<decltype(r.filters)::element_type>(
          p, v.diagnostics + "/filters", kDiagnosticsQos, feed<msg::FilterDiagnostics>(health), count_refused());
      r.outputs = std::make_unique<decltype(r.outputs)::element_type>(
          p, v.diagnostics + "/outputs", kDiagnosticsQos, feed<msg::OutputDiagnostics>(health), count_refused());
    }
    return r;
  }

  void record_latencies(const std::vector<FleetRow>& rows) {
    const std::int64_t now = wall_ns();
    for (const FleetRow& row : rows)
      if (row.published_ns > 0 && latencies_ms.size() < kMaxLatencies)
        latencies_ms.push_back(static_cast<double>(now - row.published_ns) * 1e-6);
  }

  /// Writes batches until `draining` is set and the buffer is empty (or `deadline` passed).
  void write_loop(const std::atomic<bool>& draining, const Clock::time_point& deadline);

  void log_status() const {
    const auto b = buffer.counts();
    spdlog::info("collector: {} received, {} written, {} already there, {} refused; {} buffered (peak {}), {} given up",
                 b.received, stats.inserted, stats.duplicates, stats.rejected, b.held, b.peak, b.given_up);
  }
};

// `deadline` is read only once `draining` is seen set, after the thread that set
// it wrote it: the atomic orders the two.
void FleetCollector::Impl::write_loop(const std::atomic<bool>& draining, const Clock::time_point& deadline) {
  std::optional<FleetDatabase> db;
  std::vector<FleetRow> pending;  // taken from the buffer, not yet committed
  bool ever_connected = false;
  Clock::time_point next_attempt{}, next_status = Clock::now();
  const auto status_period = std::chrono::duration<double>(config.status_period_s);
  for (;;) {
    if (draining && (Clock::now() > deadline || (pending.empty() && buffer.counts().held == 0))) break;
    if (Clock::now() >= next_status) {
      log_status();
      next_status = Clock::now() + std::chrono::duration_cast<Clock::duration>(status_period);
    }
    if (!db) {
      if (Clock::now() < next_attempt) {
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
        continue;
      }
      try {
        db.emplace(config.connection, config.schema);
        if (ever_connected) ++stats.reconnects;
        spdlog::info("collector: connected to {} (schema {})", db->connection().describe(), config.schema);
        ever_connected = true;
      } catch (const PgError& e) {
        // Not the server's absence but a refusal (no PostGIS, no right to create
        // the schema): retrying will not help, and the user must know now.
        if (!e.connection_lost()) throw;
        spdlog::warn("collector: {}; buffering, retrying every {} s", e.what(), config.retry_s);
        next_attempt =
            Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(config.retry_s));
        continue;
      }
    }
    if (pending.empty()) pending = buffer.take(config.batch_rows, std::chrono::milliseconds(100));
    if (pending.empty()) continue;
    try {
      const FleetWriteCounts counts = db->write(pending);
      stats.inserted += counts.inserted;
      stats.duplicates += counts.duplicates;
      stats.rejected += counts.rejected;
      record_latencies(pending);
      pending.clear();
    } catch (const PgError& e) {
      if (!e.connection_lost()) throw;
      spdlog::warn("collector: lost the database ({}); {} rows held, reconnecting", e.what(),
                   pending.size() + buffer.counts().held);
      db.reset();
      next_attempt =
          Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(config.retry_s));
    }
  }
  stats.unwritten = pending.size() + buffer.counts().held;
}

FleetCollector::FleetCollector(ShoreConfig config) : impl_(std::make_unique<Impl>(std::move(config))) {}
FleetCollector::~FleetCollector() = default;

CollectorStats FleetCollector::run(const std::atomic<bool>& stop, double flush_s) {
  const auto start = Clock::now();
  auto participant = make_participant(impl_->config.dds);
  std::vector<VesselReaders> readers;
  for (const ShoreVessel& v : impl_->config.vessels) readers.push_back(impl_->subscribe(*participant, v));
  spdlog::info("collector '{}': {} vessels on DDS domain {}, into {}", impl_->config.station, readers.size(),
               impl_->config.dds.domain, impl_->config.schema);

  std::atomic<bool> draining{false};
  Clock::time_point deadline = Clock::time_point::max();
  std::exception_ptr failure;  // written by the writer before it sets `failed`
  std::atomic<bool> failed{false};
  std::thread writer([&] {
    try {
      impl_->write_loop(draining, deadline);
    } catch (...) {
      failure = std::current_exception();
      failed = true;
    }
  });
  while (!stop && !failed) std::this_thread::sleep_for(std::chrono::milliseconds(100));
  // No new rows from here: the readers go first, then what is buffered is written.
  readers.clear();
  participant.reset();
  deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(flush_s));
  draining = true;
  writer.join();
  if (failure) std::rethrow_exception(failure);

  CollectorStats s = impl_->stats;
  const auto b = impl_->buffer.counts();
  s.received = b.received;
  s.given_up = b.given_up;
  s.peak_buffered = b.peak;
  s.refused_samples = impl_->refused;
  s.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  auto& l = impl_->latencies_ms;
  s.latency_rows = l.size();
  s.latency_p50_ms = percentile(l, 0.50);
  s.latency_p95_ms = percentile(l, 0.95);
  s.latency_p99_ms = percentile(l, 0.99);
  s.latency_max_ms = l.empty() ? 0 : *std::max_element(l.begin(), l.end());
  impl_->log_status();
  return s;
}

std::string stats_json(const CollectorStats& s) {
  nlohmann::json j{{"received", s.received},
                   {"inserted", s.inserted},
                   {"duplicates", s.duplicates},
                   {"rejected", s.rejected},
                   {"given_up", s.given_up},
                   {"unwritten", s.unwritten},
                   {"reconnects", s.reconnects},
                   {"refused_samples", s.refused_samples},
                   {"peak_buffered", s.peak_buffered},
                   {"seconds", s.seconds},
                   {"latency_rows", s.latency_rows},
                   {"latency_p50_ms", s.latency_p50_ms},
                   {"latency_p95_ms", s.latency_p95_ms},
                   {"latency_p99_ms", s.latency_p99_ms},
                   {"latency_max_ms", s.latency_max_ms}};
  return j.dump(2);
}

}  // namespace sf
