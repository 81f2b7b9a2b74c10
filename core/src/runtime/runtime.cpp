#include "runtime/runtime.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <future>
#include <mutex>
#include <thread>

#include <spdlog/spdlog.h>
#include <boost/asio/executor_work_guard.hpp>
#include <boost/asio/io_context.hpp>
#include <boost/asio/post.hpp>
#include <boost/asio/signal_set.hpp>
#include <boost/asio/steady_timer.hpp>

#include "dds/participant.hpp"
#include "evaluation/accuracy_table.hpp"
#include "output/async_output.hpp"
#include "output/csv_state_output.hpp"
#include "output/dds_outputs.hpp"
#include "output/state_selection.hpp"
#include "runtime/dds_input.hpp"
#include "runtime/diagnostics.hpp"
#include "runtime/filter_factory.hpp"
#include "runtime/replay_driver.hpp"
#include "survey/sample_georeferencer.hpp"
#include "survey/survey_output.hpp"
#include "transport/replay_transport.hpp"
#include "transport/serial_transport.hpp"
#include "transport/tcp_transport.hpp"
#include "transport/udp_transport.hpp"

namespace sf {

namespace asio = boost::asio;

namespace {

constexpr std::size_t kOutputQueueCapacity = 8192;

std::unique_ptr<Transport> make_transport(const TransportConfig& t, asio::io_context& io) {
  switch (t.type) {
    case TransportConfig::Type::serial: return std::make_unique<SerialTransport>(io, t.device, t.baud);
    case TransportConfig::Type::udp: return std::make_unique<UdpTransport>(io, t.host, t.port);
    case TransportConfig::Type::tcp: return std::make_unique<TcpTransport>(io, t.host, t.port);
    case TransportConfig::Type::replay: return std::make_unique<ReplayTransport>(t.file, t.speed, t.chunk_bytes);
    case TransportConfig::Type::dds:
      return std::make_unique<DdsInputTransport>("dds " + t.dds_topic + " (link " + t.dds_link + ")");
    case TransportConfig::Type::none: break;  // load_vessel_config(…, VesselUse::run) requires a transport
  }
  throw std::logic_error("unknown transport type");
}

}  // namespace

struct Runtime::Impl {
  explicit Impl(const VesselConfig& config)
      : loader(plugin_search_path(config)),
        queue(MeasurementQueue::Options{
            std::chrono::nanoseconds(static_cast<std::int64_t>(config.queue.reorder_window_ms * 1e6)),
            static_cast<std::size_t>(config.queue.capacity)}) {}

  PluginLoader loader;
  MeasurementQueue queue;
  std::map<std::string, ParticipantPtr, std::less<>> participants;  // by link; outlives DDS readers and writers
  std::vector<std::unique_ptr<SensorChannel>> sensors;
  std::vector<std::unique_ptr<FilterChannel>> filters;
  std::vector<std::vector<FilterChannel*>> routes;  // by queue SourceId
  std::optional<TruthEvaluator> evaluator;
  std::optional<SampleGeoreferencer> georeferencer;
  RunSummary::Samples samples, soundings, quantities;
  std::vector<std::unique_ptr<AsyncOutput>> outputs;

  std::mutex mutex;
  std::condition_variable wake;
  bool stop_requested = false;
  bool fusion_done = false;
  std::uint64_t measurements_in = 0;
  std::uint64_t states_out = 0;
  double fusion_busy_s = 0;

  std::mutex latest_mutex;  // the filters' latest states, for diagnostics
  std::map<std::string, FusedState, std::less<>> latest_states;
  std::vector<FilterHealthReport> filter_health;  // by filter, as of the last request
  std::atomic<bool> health_wanted{false};         // set by the diagnostics timer
  std::vector<std::unique_ptr<DiagnosticsWriter>> diagnostics;

  void on_state(const FusedState& state) {
    ++states_out;
    if (!diagnostics.empty()) {
      std::lock_guard lock(latest_mutex);
      latest_states.insert_or_assign(std::string(state.filter), state);
    }
    if (evaluator) evaluator->on_state(state);
    if (georeferencer) georeferencer->on_state(state);
    for (auto& o : outputs) o->on_state(state);
  }

  void on_sample(const GeoreferencedSample& g) {
    RunSummary::Samples& count = g.record == SurveyRecord::sounding   ? soundings
                                 : g.record == SurveyRecord::quantity ? quantities
                                                                      : samples;
    ++count.placed;
    if (g.has(kSampleNoFix)) ++count.no_fix;
    if (g.has(kSampleExtrapolated)) ++count.extrapolated;
    if (g.has(kSampleDeadReckoning)) ++count.dead_reckoning;
    for (auto& o : outputs) o->on_sample(g);
  }

  void fuse() {
    using Clock = std::chrono::steady_clock;
    Clock::duration busy{};
    while (auto item = queue.pop()) {
      const auto start = Clock::now();
      ++measurements_in;
      const Measurement& m = item->measurement;
      for (FilterChannel* f : routes[item->source]) f->process(m);
      if (evaluator) evaluator->on_measurement(m);
      if (georeferencer) {
        georeferencer->on_sample(m);
        georeferencer->on_time(m.header.t_valid_ns);
      }
      for (auto& o : outputs) o->on_measurement(m);
      // Filters are single-threaded: their health is read here, between measurements.
      if (health_wanted.exchange(false, std::memory_order_relaxed)) {
        std::lock_guard lock(latest_mutex);
        filter_health.resize(filters.size());
        for (std::size_t f = 0; f < filters.size(); ++f) filter_health[f] = filters[f]->health();
      }
      busy += Clock::now() - start;
    }
    fusion_busy_s = std::chrono::duration<double>(busy).count();
    for (auto& f : filters) f->finish();
    if (georeferencer) georeferencer->flush();
    std::lock_guard lock(mutex);
    fusion_done = true;
    wake.notify_all();
  }
};

Runtime::Runtime(VesselConfig config) : config_(std::move(config)), impl_(std::make_unique<Impl>(config_)) {
  spdlog::debug("plugin search path: {}", [&] {
    std::string s;
    for (const auto& p : impl_->loader.search_path()) s += " " + p.string();
    return s;
  }());
  const auto max_time_ahead_ns = static_cast<TimeNs>(config_.queue.max_time_ahead_s * 1e9);
  for (const SensorConfig& s : config_.sensors) {
    if (s.transport.type == TransportConfig::Type::dds) {
      // The participant exists once run() has made the links.
      auto lookup = [impl = impl_.get()](const std::string& link) -> eprosima::fastdds::dds::DomainParticipant& {
        return *impl->participants.at(link);
      };
      impl_->sensors.push_back(std::make_unique<SensorChannel>(s.name, nullptr, make_dds_input(s.transport, lookup),
                                                               impl_->queue, max_time_ahead_ns));
      continue;
    }
    std::shared_ptr<PluginLibrary> library;
    try {
      library = impl_->loader.load(s.plugin, PluginKind::sensor);
    } catch (const PluginLoadError& e) {
      throw ConfigError(s.plugin_mark, e.what());
    }
    SensorSetup setup{s.name, s.mounting, s.params};
    auto plugin = create_plugin_instance(s.plugin_mark, s.plugin, s.name,
                                         [&] { return library->descriptor().make_sensor(setup); });
    impl_->sensors.push_back(
        std::make_unique<SensorChannel>(s.name, library, std::move(plugin), impl_->queue, max_time_ahead_ns));
  }
  for (const FilterConfig& f : config_.filters) {
    impl_->filters.push_back(make_filter_channel(impl_->loader, f, config_.sensors,
                                                 [impl = impl_.get()](const FusedState& st) { impl->on_state(st); }));
  }
  if (config_.truth) {
    std::map<std::string, Mounting, std::less<>> mountings;
    for (const auto& s : config_.sensors) mountings.emplace(s.name, s.mounting);
    impl_->evaluator.emplace(TruthTrajectory::load(config_.truth->file), std::move(mountings));
  }
}

Runtime::~Runtime() = default;

void Runtime::stop() {
  std::lock_guard lock(impl_->mutex);
  impl_->stop_requested = true;
  impl_->wake.notify_all();
}

RunSummary Runtime::run(bool handle_signals) {
  Impl& impl = *impl_;
  const auto wall_start = std::chrono::steady_clock::now();
  asio::io_context io;
  // Live transports hold sockets and timers of `io`: they must be destroyed
  // before it, however run() ends (AddressSanitizer caught them outliving it).
  struct TransportsBeforeIo {
    Impl& impl;
    ~TransportsBeforeIo() {
      for (auto& c : impl.sensors) c->release_transport();
    }
  } transports_before_io{impl};
  auto work = asio::make_work_guard(io);

  // Replaying only: outputs make fusion wait rather than drop (nothing is live).
  const bool replay_only = std::all_of(config_.sensors.begin(), config_.sensors.end(), [](const SensorConfig& s) {
    return s.transport.type == TransportConfig::Type::replay;
  });
  // Outputs first: a path that cannot be written fails before any sensor opens.
  for (const DdsLinkConfig& link : config_.dds) {
    auto participant = make_participant(link.participant);
    spdlog::info("DDS link '{}': domain {}{}", link.name, link.participant.domain,
                 link.participant.max_bytes_per_s > 0
                     ? fmt::format(", capped at {} bytes/s", link.participant.max_bytes_per_s)
                     : std::string());
    for (const auto& topic : link.topics) {
      if (topic.type != DdsTopicType::diagnostics) continue;
      impl.diagnostics.push_back(std::make_unique<DiagnosticsWriter>(*participant, topic, config_.vessel));
      spdlog::info("publishing diagnostics on '{}/sensors' and '{}/filters' every {} s", topic.name, topic.name,
                   topic.period_s);
    }
    for (auto& output : make_dds_outputs(link, *participant, config_.vessel)) {
      spdlog::info("publishing {}", output->describe());
      impl.outputs.push_back(std::make_unique<AsyncOutput>(std::move(output), kOutputQueueCapacity, replay_only));
    }
    impl.participants.emplace(link.name, std::move(participant));
  }
  if (config_.survey) {
    const SurveyOutputConfig& sc = *config_.survey;
    impl.outputs.push_back(
        std::make_unique<AsyncOutput>(std::make_unique<SurveyOutput>(sc), kOutputQueueCapacity, replay_only));
    FilterChannel* chosen = nullptr;
    for (const auto& f : impl.filters)
      if (f->name() == sc.filter) chosen = f.get();
    std::map<std::string, Eigen::Vector3d, std::less<>> arms;
    for (const auto& s : config_.sensors) arms.emplace(s.name, s.mounting.lever_arm_b_m);
    impl.georeferencer.emplace(
        sc.filter, sc.max_wait_s, sc.history_s,
        [arms](std::string_view sensor) {
          auto it = arms.find(sensor);
          return it == arms.end() ? Eigen::Vector3d::Zero() : it->second;
        },
        [chosen](TimeNs t) { return chosen->predict(t); },
        [&impl](const GeoreferencedSample& g) { impl.on_sample(g); });
    spdlog::info("survey: samples placed by filter '{}' into {}", sc.filter, sc.geopackage.string());
  }
  for (const FileOutputConfig& f : config_.files) {
    std::unique_ptr<Output> output;
    if (f.format == FileOutputConfig::Format::csv) {
      output = std::make_unique<CsvStateOutput>(f.path);
    } else {
      output = std::make_unique<JsonLinesOutput>(f.path, f.content == FileOutputConfig::Content::measurements);
    }
    if (!f.filter.empty() || f.rate_hz > 0)
      output = std::make_unique<StateSelection>(std::move(output), f.filter, f.rate_hz);
    spdlog::info("writing {}", output->describe());
    impl.outputs.push_back(std::make_unique<AsyncOutput>(std::move(output), kOutputQueueCapacity, replay_only));
  }

  // Every source registers with the queue before any starts.
  std::vector<ReplayDriver::Source> replays;
  bool any_live = false;
  for (std::size_t i = 0; i < impl.sensors.size(); ++i) {
    SensorChannel& channel = *impl.sensors[i];
    channel.attach(make_transport(config_.sensors[i].transport, io));
    spdlog::info("{}: {} via {}", channel.name(),
                 config_.sensors[i].plugin.empty() ? "typed samples" : config_.sensors[i].plugin,
                 channel.transport().describe());
    if (auto* replay = dynamic_cast<ReplayTransport*>(&channel.transport())) {
      replays.push_back({&channel, replay});
    } else {
      any_live = true;
    }
  }
  impl.routes.assign(impl.sensors.size(), {});
  for (std::size_t f = 0; f < config_.filters.size(); ++f) {
    for (const auto& input : config_.filters[f].inputs) {
      for (const auto& channel : impl.sensors)
        if (channel->name() == input) impl.routes[channel->source()].push_back(impl.filters[f].get());
    }
  }

  std::thread fusion([&impl] { impl.fuse(); });
  for (auto& channel : impl.sensors) channel->start();
  std::thread io_thread([&io] { io.run(); });
  ReplayDriver replay_driver(std::move(replays), impl.queue);
  replay_driver.start();

  asio::signal_set signals(io);
  if (handle_signals) {
    signals.add(SIGINT);
    signals.add(SIGTERM);
    signals.async_wait([this](const boost::system::error_code& ec, int signal) {
      if (ec) return;
      spdlog::info("signal {}: stopping", signal);
      stop();
    });
  }
  // Periodic per-sensor report.
  asio::steady_timer stats_timer(io);
  std::vector<SensorCounters> previous(impl.sensors.size());
  const auto interval = std::chrono::milliseconds(static_cast<std::int64_t>(config_.stats_interval_s * 1000));
  std::function<void()> report = [&] {
    stats_timer.expires_after(interval);
    stats_timer.async_wait([&](const boost::system::error_code& ec) {
      if (ec) return;
      const TimeNs now = host_now_ns();
      for (std::size_t i = 0; i < impl.sensors.size(); ++i) {
        const SensorCounters c = impl.sensors[i]->counters();
        const double rate = static_cast<double>(c.messages - previous[i].messages) / config_.stats_interval_s;
        const std::string age = c.last_message_host_ns == 0
                                    ? std::string("no message yet")
                                    : fmt::format("last {:.1f} s ago", ns_to_seconds(now - c.last_message_host_ns));
        spdlog::info("{}: {:.1f} msg/s, {} bytes, {} parse errors, {} dropped, {}{}", impl.sensors[i]->name(), rate,
                     c.bytes, c.parse_errors, c.dropped_late + c.dropped_overflow, age,
                     impl.sensors[i]->transport().connected() ? "" : "; disconnected, reopening");
        previous[i] = c;
      }
      report();
    });
  };
  report();

  // Diagnostics topics, each on its own period.
  std::vector<std::unique_ptr<asio::steady_timer>> diagnostics_timers;
  std::vector<std::vector<SensorCounters>> diagnostics_before(impl.diagnostics.size(),
                                                              std::vector<SensorCounters>(impl.sensors.size()));
  std::function<void(std::size_t)> diagnose = [&](std::size_t d) {
    DiagnosticsWriter& writer = *impl.diagnostics[d];
    auto& timer = *diagnostics_timers[d];
    timer.expires_after(std::chrono::milliseconds(static_cast<std::int64_t>(writer.topic().period_s * 1000)));
    timer.async_wait([&, d](const boost::system::error_code& ec) {
      if (ec) return;
      const TimeNs now = host_now_ns();
      std::vector<FilterStatus> filters;
      std::uint64_t isolated_mask_by_sensor = 0;
      {
        std::lock_guard lock(impl.latest_mutex);
        for (std::size_t f = 0; f < impl.filters.size(); ++f) {
          FilterStatus h{impl.filters[f]->name(), impl.filters[f]->states_out(), impl.filters[f]->failures(), {}, {}};
          if (f < impl.filter_health.size()) h.health = impl.filter_health[f];
          if (auto it = impl.latest_states.find(h.filter); it != impl.latest_states.end()) {
            h.latest = it->second;
            const auto& inputs = config_.filters[f].inputs;
            for (std::size_t i = 0; i < inputs.size() && i < 32; ++i) {
              if (!(it->second.faulty_inputs & (1u << i))) continue;
              for (std::size_t s = 0; s < impl.sensors.size() && s < 64; ++s)
                if (impl.sensors[s]->name() == inputs[i]) isolated_mask_by_sensor |= 1ull << s;
            }
          }
          filters.push_back(std::move(h));
        }
      }
      std::vector<SensorHealth> sensors;
      for (std::size_t s = 0; s < impl.sensors.size(); ++s) {
        const SensorCounters c = impl.sensors[s]->counters();
        sensors.push_back(assess_sensor(impl.sensors[s]->name(), c, diagnostics_before[d][s], writer.topic().period_s,
                                        now, writer.topic().stale_after_s,
                                        s < 64 && (isolated_mask_by_sensor >> s) & 1u,
                                        !impl.sensors[s]->transport().connected()));
        diagnostics_before[d][s] = c;
      }
      writer.write(sensors, filters, now);
      impl.health_wanted = true;  // fresh filter health for the next period
      diagnose(d);
    });
  };
  for (std::size_t d = 0; d < impl.diagnostics.size(); ++d) {
    diagnostics_timers.push_back(std::make_unique<asio::steady_timer>(io));
    diagnose(d);
  }

  {
    std::unique_lock lock(impl.mutex);
    impl.wake.wait(lock, [&] { return impl.stop_requested || (!any_live && impl.fusion_done); });
  }

  // Shut down in the order data flows: sources, then fusion, then outputs.
  replay_driver.stop();
  replay_driver.join();
  std::promise<void> live_stopped;
  asio::post(io, [&] {
    for (auto& channel : impl.sensors) {
      if (channel->transport().live()) {
        channel->stop();
        channel->finish();
      }
    }
    stats_timer.cancel();
    for (auto& t : diagnostics_timers) t->cancel();
    signals.cancel();
    live_stopped.set_value();
  });
  live_stopped.get_future().wait();
  fusion.join();
  work.reset();
  io_thread.join();
  for (auto& o : impl.outputs) o->close();

  RunSummary summary;
  summary.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  summary.measurements_in = impl.measurements_in;
  summary.states_out = impl.states_out;
  summary.fusion_busy_s = impl.fusion_busy_s;
  summary.samples = impl.samples;
  summary.soundings = impl.soundings;
  summary.quantities = impl.quantities;
  summary.queue = impl.queue.stats();
  for (const auto& c : impl.sensors) summary.sensors.push_back({c->name(), c->counters()});
  // Fusion has ended: reading the filters from this thread is safe.
  for (const auto& f : impl.filters)
    summary.filters.push_back({f->name(), f->states_out(), f->failures(), f->health()});
  if (impl.evaluator) {
    summary.filter_errors = impl.evaluator->filters();
    summary.sensor_errors = impl.evaluator->sensors();
  }
  impl.outputs.clear();
  impl.diagnostics.clear();
  impl.participants.clear();
  return summary;
}

void log_summary(const RunSummary& s) {
  spdlog::info(
      "summary: {} measurements in, {} states out in {:.2f} s ({:.0f} measurements/s); "
      "fusion busy {:.3f} s, capacity {:.0f} measurements/s",
      s.measurements_in, s.states_out, s.wall_s, s.measurements_per_s(), s.fusion_busy_s, s.fusion_capacity_per_s());
  spdlog::info("queue: {} late, {} overflowed, {} forced out of order, at most {} held", s.queue.late, s.queue.overflow,
               s.queue.forced, s.queue.max_size);
  for (const auto& sensor : s.sensors) {
    const SensorCounters& c = sensor.counters;
    std::string reasons;
    for (const auto& [why, n] : c.errors_by_reason)
      reasons += fmt::format("{}{}: {}", reasons.empty() ? " (" : "; ", why, n);
    if (!reasons.empty()) reasons += ")";
    spdlog::info("  sensor {}: {} bytes, {} measurements, {} parse errors{}, {} dropped, {} reconnects{}{}",
                 sensor.name, c.bytes, c.messages, c.parse_errors, reasons, c.dropped_late + c.dropped_overflow,
                 c.reconnects,
                 c.invalid_measurements
                     ? fmt::format(", {} measurements breaking the SDK contract (not fused)", c.invalid_measurements)
                     : "",
                 c.plugin_errors ? fmt::format(", {} plugin exceptions{}", c.plugin_errors,
                                               c.plugin_disabled ? " (plugin disabled: sensor faulty)" : "")
                                 : "");
  }
  for (const auto& f : s.filters) {
    std::string gates;
    for (const auto& a : f.health.aiding)
      gates += fmt::format("{}{} {} accepted/{} rejected", gates.empty() ? " (" : "; ", a.type, a.accepted, a.rejected);
    if (!gates.empty()) gates += ")";
    spdlog::info("  filter {}: {} states out, {} failures{}", f.name, f.states_out, f.failures, gates);
  }
  for (const auto& [count, what] :
       {std::pair{&s.samples, "water-quality samples"}, std::pair{&s.soundings, "depth soundings"},
        std::pair{&s.quantities, "other quantities"}}) {
    if (count->placed == 0) continue;
    spdlog::info("  survey: {} {} georeferenced ({} without a fix, {} extrapolated, {} while dead reckoning)",
                 count->placed, what, count->no_fix, count->extrapolated, count->dead_reckoning);
  }
  if (!s.filter_errors.empty() || !s.sensor_errors.empty()) {
    spdlog::info("accuracy against the truth:");
    for (const auto& line : accuracy_table(s.filter_errors, s.sensor_errors)) spdlog::info("  {}", line);
  }
}

}  // namespace sf
