#include "run/runtime.hpp"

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

#include "dds/dds_outputs.hpp"
#include "dds/participant.hpp"
#include "evaluation/accuracy_table.hpp"
#include "evaluation/truth_tap.hpp"
#include "fusion/filter_factory.hpp"
#include "fusion/replay_driver.hpp"
#include "output/csv_state_output.hpp"
#include "output/state_selection.hpp"
#include "run/dds_input.hpp"
#include "run/diagnostics_publisher.hpp"
#include "run/host_clock_watch.hpp"
#include "run/sensor_rate_log.hpp"
#include "survey/survey_output.hpp"
#include "transport/replay_transport.hpp"
#include "transport/serial_transport.hpp"
#include "transport/tcp_transport.hpp"
#include "transport/udp_transport.hpp"

namespace sf {

namespace asio = boost::asio;

namespace {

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

// Replaying files as fast as they read, fusion is woken for a batch of pushes,
// not for each (MeasurementQueue::Options::replay_wake_batch).
constexpr std::size_t kUnpacedReplayWakeBatch = 1024;

MeasurementQueue::Options queue_options(const VesselConfig& config) {
  MeasurementQueue::Options o;
  o.reorder_window = std::chrono::nanoseconds(static_cast<std::int64_t>(config.queue.reorder_window_ms * 1e6));
  o.capacity = static_cast<std::size_t>(config.queue.capacity);
  const bool unpaced_replay =
      !config.sensors.empty() && std::all_of(config.sensors.begin(), config.sensors.end(), [](const SensorConfig& s) {
        return s.transport.type == TransportConfig::Type::replay && s.transport.speed <= 0;
      });
  if (unpaced_replay) o.replay_wake_batch = kUnpacedReplayWakeBatch;
  return o;
}

}  // namespace

struct Runtime::Impl {
  explicit Impl(const VesselConfig& config)
      : loader(plugin_search_path(config)),
        pipeline(queue_options(config)),
        // Replaying only: outputs make fusion wait rather than drop (nothing is live).
        outputs(std::all_of(config.sensors.begin(), config.sensors.end(),
                            [](const SensorConfig& s) { return s.transport.type == TransportConfig::Type::replay; })),
        diagnostics(sensors, pipeline, config.filters) {}

  PluginLoader loader;
  Pipeline pipeline;
  std::map<std::string, ParticipantPtr, std::less<>> participants;  // by link; outlives DDS readers and writers
  std::vector<std::unique_ptr<SensorChannel>> sensors;
  std::optional<TruthEvaluator> evaluator;
  std::optional<TruthTap> truth;
  OutputSet outputs;
  std::optional<SurveyPlacement> survey;
  DiagnosticsPublisher diagnostics;
  std::vector<FusionConsumer*> extra_consumers;

  std::mutex mutex;
  std::condition_variable wake;
  bool stop_requested = false;
  bool fusion_done = false;

  struct Sources {
    std::vector<ReplayDriver::Source> replays;
    bool any_live = false;
  };

  void make_sensors(const VesselConfig& config);
  void make_filters(const VesselConfig& config);
  void open_dds_links(const VesselConfig& config);
  void open_survey(const SurveyOutputConfig& survey, const std::vector<SensorConfig>& sensor_configs);
  void open_files(const std::vector<FileOutputConfig>& files);
  Sources attach_sources(const VesselConfig& config, asio::io_context& io);
  void connect_consumers();
  void fuse();
  void wait_until_done(bool any_live);
  /// On the Asio thread: stops the live sensors (their plugins hand over what
  /// they hold), then runs `cancel_timers`; returns when done.
  void stop_live_sensors(asio::io_context& io, const std::function<void()>& cancel_timers);
  RunSummary summarize(std::chrono::steady_clock::time_point wall_start) const;
};

void Runtime::Impl::make_sensors(const VesselConfig& config) {
  const auto max_time_ahead_ns = static_cast<TimeNs>(config.queue.max_time_ahead_s * 1e9);
  for (const SensorConfig& s : config.sensors) {
    if (s.transport.type == TransportConfig::Type::dds) {
      // The participant exists once run() has made the links.
      auto lookup = [this](const std::string& link) -> eprosima::fastdds::dds::DomainParticipant& {
        return *participants.at(link);
      };
      sensors.push_back(std::make_unique<SensorChannel>(s.name, nullptr, make_dds_input(s.transport, lookup),
                                                        pipeline.queue(), max_time_ahead_ns));
      continue;
    }
    std::shared_ptr<PluginLibrary> library;
    try {
      library = loader.load(s.plugin, PluginKind::sensor);
    } catch (const PluginLoadError& e) {
      throw ConfigError(s.plugin_mark, e.what());
    }
    SensorSetup setup{s.name, s.mounting, s.params};
    auto plugin = create_plugin_instance(s.plugin_mark, s.plugin, s.name,
                                         [&] { return library->descriptor().make_sensor(setup); });
    sensors.push_back(
        std::make_unique<SensorChannel>(s.name, library, std::move(plugin), pipeline.queue(), max_time_ahead_ns));
  }
}

void Runtime::Impl::make_filters(const VesselConfig& config) {
  for (const FilterConfig& f : config.filters)
    pipeline.add_filter(make_filter_channel(loader, f, config.sensors, pipeline.state_handler()), f.inputs);
  if (config.truth) {
    std::map<std::string, Mounting, std::less<>> mountings;
    for (const auto& s : config.sensors) mountings.emplace(s.name, s.mounting);
    evaluator.emplace(TruthTrajectory::open(config.truth->file), std::move(mountings));
    truth.emplace(*evaluator);
  }
}

void Runtime::Impl::open_dds_links(const VesselConfig& config) {
  for (const DdsLinkConfig& link : config.dds) {
    auto participant = make_participant(link.participant);
    spdlog::info("DDS link '{}': domain {}{}", link.name, link.participant.domain,
                 link.participant.max_bytes_per_s > 0
                     ? fmt::format(", capped at {} bytes/s", link.participant.max_bytes_per_s)
                     : std::string());
    for (const auto& topic : link.topics) {
      if (topic.type != DdsTopicType::diagnostics) continue;
      diagnostics.add_writer(std::make_unique<DiagnosticsWriter>(*participant, topic, config.vessel));
      spdlog::info("publishing diagnostics on '{0}/sensors', '{0}/filters' and '{0}/outputs' every {1} s", topic.name,
                   topic.period_s);
    }
    for (auto& output : make_dds_outputs(link, *participant, config.vessel)) {
      spdlog::info("publishing {}", output->describe());
      outputs.add(std::move(output));
    }
    participants.emplace(link.name, std::move(participant));
  }
}

void Runtime::Impl::open_survey(const SurveyOutputConfig& sc, const std::vector<SensorConfig>& sensor_configs) {
  outputs.add(std::make_unique<SurveyOutput>(sc));
  const auto& filters = pipeline.filters();
  // load_vessel_config checked that outputs.survey.filter names a filter.
  auto chosen = std::find_if(filters.begin(), filters.end(), [&](const auto& f) { return f->name() == sc.filter; });
  std::map<std::string, Eigen::Vector3d, std::less<>> arms;
  for (const auto& s : sensor_configs) arms.emplace(s.name, s.mounting.lever_arm_b_m);
  survey.emplace(**chosen, sc.max_wait_s, sc.history_s, std::move(arms),
                 [this](const GeoreferencedSample& g) { outputs.on_sample(g); });
  spdlog::info("survey: samples placed by filter '{}' into {}", sc.filter, sc.geopackage.string());
}

void Runtime::Impl::open_files(const std::vector<FileOutputConfig>& files) {
  for (const FileOutputConfig& f : files) {
    std::unique_ptr<Output> output;
    if (f.format == FileOutputConfig::Format::csv) {
      output = std::make_unique<CsvStateOutput>(f.path);
    } else {
      output = std::make_unique<JsonLinesOutput>(f.path, f.content == FileOutputConfig::Content::measurements);
    }
    if (!f.filter.empty() || f.rate_hz > 0)
      output = std::make_unique<StateSelection>(std::move(output), f.filter, f.rate_hz);
    spdlog::info("writing {}", output->describe());
    outputs.add(std::move(output));
  }
}

Runtime::Impl::Sources Runtime::Impl::attach_sources(const VesselConfig& config, asio::io_context& io) {
  // Every source registers with the queue before any starts.
  Sources sources;
  for (std::size_t i = 0; i < sensors.size(); ++i) {
    SensorChannel& channel = *sensors[i];
    channel.attach(make_transport(config.sensors[i].transport, io));
    spdlog::info("{}: {} via {}", channel.name(),
                 config.sensors[i].plugin.empty() ? "typed samples" : config.sensors[i].plugin,
                 channel.transport().describe());
    if (auto* replay = dynamic_cast<ReplayTransport*>(&channel.transport())) {
      sources.replays.push_back({&channel, replay});
    } else {
      sources.any_live = true;
    }
  }
  return sources;
}

void Runtime::Impl::connect_consumers() {
  diagnostics.set_outputs(outputs);
  if (!diagnostics.empty()) pipeline.add_consumer(diagnostics);
  if (truth) pipeline.add_consumer(*truth);
  if (survey) pipeline.add_consumer(*survey);
  for (FusionConsumer* c : extra_consumers) pipeline.add_consumer(*c);
  pipeline.add_consumer(outputs);
}

void Runtime::Impl::fuse() {
  pipeline.fuse();
  std::lock_guard lock(mutex);
  fusion_done = true;
  wake.notify_all();
}

void Runtime::Impl::wait_until_done(bool any_live) {
  std::unique_lock lock(mutex);
  wake.wait(lock, [&] { return stop_requested || (!any_live && fusion_done); });
}

void Runtime::Impl::stop_live_sensors(asio::io_context& io, const std::function<void()>& cancel_timers) {
  std::promise<void> stopped;
  asio::post(io, [&] {
    for (auto& channel : sensors) {
      if (channel->transport().live()) {
        channel->stop();
        channel->finish();
      }
    }
    cancel_timers();
    stopped.set_value();
  });
  stopped.get_future().wait();
}

RunSummary Runtime::Impl::summarize(std::chrono::steady_clock::time_point wall_start) const {
  RunSummary summary;
  summary.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  const Pipeline::Stats stats = pipeline.stats();
  summary.measurements_in = stats.measurements_in;
  summary.states_out = stats.states_out;
  summary.fusion_busy_s = stats.busy_s;
  if (survey) {
    summary.samples = survey->counts(SurveyRecord::water_quality);
    summary.soundings = survey->counts(SurveyRecord::sounding);
    summary.quantities = survey->counts(SurveyRecord::quantity);
  }
  summary.queue = pipeline.queue().stats();
  for (const auto& c : sensors) summary.sensors.push_back({c->name(), c->counters()});
  // Fusion has ended: reading the filters from this thread is safe.
  for (const auto& f : pipeline.filters())
    summary.filters.push_back({f->name(), f->states_out(), f->failures(), f->health()});
  summary.outputs = outputs.tallies();
  if (evaluator) {
    summary.filter_errors = evaluator->filters();
    summary.sensor_errors = evaluator->sensors();
  }
  return summary;
}

Runtime::Runtime(VesselConfig config) : config_(std::move(config)), impl_(std::make_unique<Impl>(config_)) {
  spdlog::debug("plugin search path: {}", [&] {
    std::string s;
    for (const auto& p : impl_->loader.search_path()) s += " " + p.string();
    return s;
  }());
  impl_->make_sensors(config_);
  impl_->make_filters(config_);
}

Runtime::~Runtime() = default;

void Runtime::add_consumer(FusionConsumer& consumer) { impl_->extra_consumers.push_back(&consumer); }

void Runtime::stop() {
  std::lock_guard lock(impl_->mutex);
  impl_->stop_requested = true;
  impl_->wake.notify_all();
}

RunSummary Runtime::run(bool handle_signals) {
  Impl& impl = *impl_;
  const auto wall_start = std::chrono::steady_clock::now();
  asio::io_context io;
  // Live transports and the diagnostics timers hold Asio objects of `io`: they
  // must be destroyed before it, however run() ends (AddressSanitizer caught
  // them outliving it).
  struct AsioObjectsBeforeIo {
    Impl& impl;
    ~AsioObjectsBeforeIo() {
      for (auto& c : impl.sensors) c->release_transport();
      impl.diagnostics.close();
    }
  } asio_objects_before_io{impl};
  auto work = asio::make_work_guard(io);

  // Outputs first: a path that cannot be written fails before any sensor opens.
  impl.open_dds_links(config_);
  if (config_.survey) impl.open_survey(*config_.survey, config_.sensors);
  impl.open_files(config_.files);
  Impl::Sources sources = impl.attach_sources(config_, io);
  impl.connect_consumers();

  std::thread fusion([&impl] { impl.fuse(); });
  for (auto& channel : impl.sensors) channel->start();
  std::thread io_thread([&io] { io.run(); });
  ReplayDriver replay_driver(std::move(sources.replays), impl.pipeline.queue());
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
  SensorRateLog rate_log(io, impl.sensors, config_.stats_interval_s);
  rate_log.start();
  HostClockWatch clock_watch(io);
  clock_watch.start();
  impl.diagnostics.start(io);

  impl.wait_until_done(sources.any_live);

  // Shut down in the order data flows: sources, then fusion, then outputs.
  replay_driver.stop();
  replay_driver.join();
  impl.stop_live_sensors(io, [&] {
    rate_log.cancel();
    clock_watch.cancel();
    impl.diagnostics.cancel();
    signals.cancel();
  });
  fusion.join();
  work.reset();
  io_thread.join();
  impl.outputs.close();
  RunSummary summary = impl.summarize(wall_start);
  impl.outputs.clear();
  impl.diagnostics.close();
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
  for (const auto& o : s.outputs) {
    if (o.dropped > 0) {
      spdlog::warn("  output {}: {} written, {} dropped (it fell behind a live run)", o.output, o.written, o.dropped);
    } else {
      spdlog::info("  output {}: {} written", o.output, o.written);
    }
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
