// Parser throughput (Google Benchmark), MB/s of wire bytes, on a realistic
// capture: a 10-minute survey written in-process by the simulator (the same
// files `seafuse sim` writes) — NMEA GPS (GGA, GST, RMC at 5 Hz), NMEA compass
// (HDG at 10 Hz), MicroStrain GX2 binary (0xCB frames at 100 Hz) and YSI 6-series
// lines (1 Hz). Each parser is fed two ways:
//  - /records: chunk by chunk as the capture recorded them (a .sfcap record each;
//    one NMEA sentence each for the GPS file), with their receive times: what a
//    serial line delivers, per-call overhead included;
//  - /4KiB: 4096-byte chunks, the replay transport's default read.
// The context only counts what it is handed, so the figure is the parser's own
// (framing, checksums, decoding, building measurements). `scripts/bench` runs it.

#include <benchmark/benchmark.h>
#include <fmt/format.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <stdexcept>
#include <vector>

#include "compass_config.hpp"
#include "gx2_parser.hpp"
#include "nmea_compass_parser.hpp"
#include "nmea_gps_parser.hpp"
#include "sf/measurement_sink.hpp"
#include "sf/sensor_plugin.hpp"
#include "sim/survey_simulator.hpp"
#include "transport/capture_file.hpp"
#include "ysi_sonde_plugin.hpp"

namespace sf {
namespace {

class CountingContext : public SensorContext, public PluginLog {
 public:
  void emit(Measurement m) override {
    benchmark::DoNotOptimize(m.header.t_valid_ns);
    ++measurements;
  }
  void write(std::span<const std::uint8_t>) override {}
  void parse_error(std::string_view, std::string_view) override { ++errors; }
  PluginLog& log() override { return *this; }
  void log(LogLevel, std::string_view) override {}

  std::uint64_t measurements = 0, errors = 0;
};

struct Chunk {
  std::size_t offset, size;
  TimeNs t_receive_ns;
};

struct Capture {
  std::vector<std::uint8_t> bytes;
  std::vector<Chunk> records, blocks;  // as recorded; 4 KiB
};

// 4 KiB blocks, each with the receive time of the record that completes it.
void cut_blocks(Capture& c) {
  std::size_t r = 0;
  for (std::size_t at = 0; at < c.bytes.size(); at += 4096) {
    const std::size_t size = std::min<std::size_t>(4096, c.bytes.size() - at);
    while (r + 1 < c.records.size() && c.records[r].offset + c.records[r].size < at + size) ++r;
    c.blocks.push_back({at, size, c.records[r].t_receive_ns});
  }
}

Capture read_sfcap(const std::filesystem::path& file) {
  Capture c;
  CaptureReader reader(file);
  while (auto record = reader.next()) {
    c.records.push_back({c.bytes.size(), record->bytes.size(), record->t_receive_ns});
    c.bytes.insert(c.bytes.end(), record->bytes.begin(), record->bytes.end());
  }
  cut_blocks(c);
  return c;
}

// The GPS file has no receive times: each sentence arrives as its epoch (3 a fix)
// would at 5 Hz, from the survey's start.
Capture read_nmea(const std::filesystem::path& file, TimeNs start_ns) {
  Capture c;
  std::ifstream in(file, std::ios::binary);
  c.bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  std::size_t start = 0, line = 0;
  for (std::size_t i = 0; i < c.bytes.size(); ++i)
    if (c.bytes[i] == '\n') {
      const TimeNs t = start_ns + static_cast<TimeNs>(line / 3 + 1) * (kNsPerSecond / 5);
      c.records.push_back({start, i + 1 - start, t});
      start = i + 1;
      ++line;
    }
  cut_blocks(c);
  return c;
}

struct Captures {
  Capture gps, compass, gx2, sonde;
};

const Captures& captures() {
  static const Captures all = [] {
    sim::SurveyConfig config;
    config.scenario.path.duration_s = 600;
    config.write_dataset = false;
    const auto dir = std::filesystem::temp_directory_path() / ("seafuse-parser-bench-" + std::to_string(::getpid()));
    const sim::SurveyFiles files = sim::write_survey(config, dir);
    Captures c;
    c.gx2 = read_sfcap(files.imu);
    c.compass = read_sfcap(files.compass);
    c.sonde = read_sfcap(files.sonde);
    c.gps = read_nmea(files.gps, c.gx2.records.front().t_receive_ns);
    std::filesystem::remove_all(dir);
    return c;
  }();
  return all;
}

// Feeds the whole capture to a fresh parser each iteration; `feed(parser, bytes, t, ctx)`.
template <class Make, class Feed>
void run(benchmark::State& state, const Capture& capture, Make make, Feed feed) {
  const std::vector<Chunk>& chunks = state.range(0) == 0 ? capture.records : capture.blocks;
  CountingContext context;
  for (auto _ : state) {
    auto parser = make();
    for (const Chunk& c : chunks)
      feed(*parser, std::span<const std::uint8_t>(capture.bytes.data() + c.offset, c.size), c.t_receive_ns, context);
  }
  const auto iterations = static_cast<double>(state.iterations());
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * capture.bytes.size()));
  state.counters["measurements"] = static_cast<double>(context.measurements) / iterations;
  state.counters["errors"] = static_cast<double>(context.errors) / iterations;
  state.counters["chunk_B"] = static_cast<double>(capture.bytes.size()) / static_cast<double>(chunks.size());
  state.SetLabel(state.range(0) == 0 ? "records" : "4KiB");
}

void BM_ParseNmeaGps(benchmark::State& state) {
  run(
      state, captures().gps, [] { return std::make_unique<NmeaGpsParser>(NmeaGpsConfig{}); },
      [](NmeaGpsParser& p, auto bytes, TimeNs t, SensorContext& c) {
        SensorContextSink sink(c);
        p.feed(bytes, t, sink);
      });
}

void BM_ParseNmeaCompass(benchmark::State& state) {
  CompassConfig config;
  config.declination_deg = 2.5;
  config.latency_ns = 20'000'000;
  run(
      state, captures().compass, [&] { return std::make_unique<NmeaCompassParser>(config); },
      [](NmeaCompassParser& p, auto bytes, TimeNs t, SensorContext& c) {
        SensorContextSink sink(c);
        p.feed(bytes, t, sink);
      });
}

void BM_ParseGx2(benchmark::State& state) {
  run(
      state, captures().gx2, [] { return std::make_unique<Gx2Parser>(Gx2Config{}); },
      [](Gx2Parser& p, auto bytes, TimeNs t, SensorContext& c) {
        SensorContextSink sink(c);
        p.feed(bytes, t, sink);
      });
}

void BM_ParseYsi(benchmark::State& state) {
  YsiConfig config;
  config.latency_ns = 100'000'000;
  config.lag_ns = {{"do_saturation", 8 * kNsPerSecond}, {"do_concentration", 8 * kNsPerSecond}};
  run(
      state, captures().sonde, [&] { return std::make_unique<YsiSondePlugin>(config); },
      [](YsiSondePlugin& p, auto bytes, TimeNs t, SensorContext& c) { p.on_bytes(bytes, t, c); });
}

// A KorEXO export as `seafuse import-sonde` reads it: an hour of 2 Hz logging with
// 12 parameters, UTF-16LE with a byte-order mark, in 64 KiB blocks.
Capture korexo_export() {
  std::string text =
      "sep=,\r\nKorEXO MEASUREMENT DATA FILE EXPORT\r\n\r\n"
      "Date (MM/DD/YYYY),Time (HH:mm:ss),Time (Fract. Sec),Site Name,Chlorophyll \xB5g/L,"
      "Cond \xB5S/cm,Depth m,fDOM QSU,ODO % sat,ODO mg/L,Pressure psi a,Sal psu,"
      "SpCond \xB5S/cm,Turbidity FNU,pH,Temp \xB0"
      "C\r\n";
  for (int i = 0; i < 2 * 3600; ++i) {
    const int s = i / 2;
    text += fmt::format(
        "06/14/2021,{:02}:{:02}:{:02},0.{},,4.25,{:.1f},{:.3f},11.5,97.3,9.17,"
        "0.412,0.19,417.2,2.42,7.81,{:.3f}\r\n",
        9 + s / 3600, s / 60 % 60, s % 60, (i % 2) * 5, 401.0 + 0.1 * (i % 50), 0.29 + 0.001 * (i % 900),
        18.0 + 0.001 * (i % 700));
  }
  Capture c;
  c.bytes = {0xFF, 0xFE};
  for (const char ch : text) {  // ASCII and Latin-1 (µ, °): one UTF-16 unit each
    c.bytes.push_back(static_cast<std::uint8_t>(ch));
    c.bytes.push_back(0);
  }
  for (std::size_t at = 0; at < c.bytes.size(); at += 65536)
    c.blocks.push_back({at, std::min<std::size_t>(65536, c.bytes.size() - at), 0});
  c.records = c.blocks;
  return c;
}

void BM_ReadKorExoExport(benchmark::State& state) {
  static const Capture file = korexo_export();
  YsiConfig config;
  config.time_source = TimeSource::sonde;
  CountingContext context;
  for (auto _ : state) {
    YsiSondePlugin plugin(config);
    for (const Chunk& c : file.blocks)
      plugin.on_bytes(std::span<const std::uint8_t>(file.bytes.data() + c.offset, c.size), 0, context);
    plugin.stop(context);
  }
  const auto iterations = static_cast<double>(state.iterations());
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * file.bytes.size()));
  state.counters["samples"] = static_cast<double>(context.measurements) / iterations;
  state.counters["errors"] = static_cast<double>(context.errors) / iterations;
}

BENCHMARK(BM_ParseNmeaGps)->Arg(0)->Arg(1);
BENCHMARK(BM_ParseNmeaCompass)->Arg(0)->Arg(1);
BENCHMARK(BM_ParseGx2)->Arg(0)->Arg(1);
BENCHMARK(BM_ParseYsi)->Arg(0)->Arg(1);
BENCHMARK(BM_ReadKorExoExport)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace sf

BENCHMARK_MAIN();
