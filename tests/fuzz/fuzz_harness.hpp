#pragma once
// What every parser fuzz target shares: a SensorContext that counts what a parser
// hands over and checks each measurement's contract, and a driver that feeds one
// input whole and, for one input in kChunkedSampleEvery (chosen by the input's
// hash, so a crash replays exactly), twice more — cut into pseudo-random chunks
// at the same receive time, and cut the same way with receive times advancing
// like a serial line's — and requires the whole and the chunked feeds to give
// the same counts (sensor_plugin.hpp: "chunks split sentences and frames
// anywhere"). Sampling keeps the chunk checks on tens of thousands of inputs a
// minute while every input gets the whole feed's checks at 2–3 times the rate. The third is not compared: a parser may
// rightly decide by receive time (a sentence source silent for 5 s gives way), so
// its counts may differ from the all-at-once feed; it still has every measurement
// checked. A broken check prints what it saw and aborts, which libFuzzer and the
// replay runner both report as a failure.

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <span>
#include <string>
#include <string_view>

#include "sf/sensor_plugin.hpp"
#include "sf/validate.hpp"

namespace sf::fuzz {

[[noreturn]] inline void fail(const std::string& what) {
  std::fprintf(stderr, "fuzz check failed: %s\n", what.c_str());
  std::fflush(stderr);
  std::abort();
}

inline void require(bool ok, const std::string& what) {
  if (!ok) fail(what);
}

/// What one pass over an input produced.
struct Tally {
  std::array<int, kMeasurementKindCount> emits{};  ///< per MeasurementKind
  std::map<std::string, int, std::less<>> errors;  ///< parse_error() per reason
  std::size_t written_bytes = 0;
  friend bool operator==(const Tally&, const Tally&) = default;
};

inline std::string describe(const Tally& t) {
  std::string s = "emits";
  for (int n : t.emits) s += " " + std::to_string(n);
  s += "; errors";
  for (const auto& [what, n] : t.errors) s += " [" + what + "]=" + std::to_string(n);
  s += "; written " + std::to_string(t.written_bytes);
  return s;
}

class CountingContext : public SensorContext, public PluginLog {
 public:
  void emit(Measurement m) override {
    check(m);
    ++tally.emits.at(static_cast<std::size_t>(m.kind()));
  }
  void write(std::span<const std::uint8_t> bytes) override { tally.written_bytes += bytes.size(); }
  void parse_error(std::string_view what, std::string_view detail) override {
    require(!what.empty(), "parse_error() without a reason");
    touch(detail);  // a view into freed or unowned memory shows up under ASan here
    const auto seen = tally.errors.find(what);
    if (seen != tally.errors.end()) {
      ++seen->second;
    } else {
      tally.errors.emplace(std::string(what), 1);
    }
  }
  PluginLog& log() override { return *this; }
  void log(LogLevel, std::string_view message) override { touch(message); }

  Tally tally;

 private:
  static void touch(std::string_view s) {
    volatile unsigned sum = 0;
    for (char c : s) sum = sum + static_cast<unsigned char>(c);
  }

  // The SDK's contract (sf/validate.hpp): the one definition the runtime applies too.
  static void check(const Measurement& m) {
    const auto why = contract_violation(m);
    require(!why, why.value_or(""));
  }
};

/// FNV-1a of the input: what the sampling below draws from, so a crash replays exactly.
/// (Not coverage-traced: coverage-ignorelist.txt.)
inline std::uint64_t input_hash(std::span<const std::uint8_t> data) {
  std::uint64_t hash = 0xcbf29ce484222325ull;
  for (std::size_t i = 0; i < data.size(); ++i) hash = (hash ^ data[i]) * 0x100000001b3ull;
  return hash;
}

/// One input in this many also goes through the two chunked passes.
inline constexpr std::uint64_t kChunkedSampleEvery = 4;

/// 2026-06-15T09:00:00Z: any realistic receive time.
inline constexpr TimeNs kStartNs = 1'781'514'000'000'000'000;

/// Set by the regression runner (replay_main.cpp): every input is also fed chunked,
/// and to every configuration.
inline bool feed_every_way = false;

/// For a target with `count` parser configurations: whether this input goes to
/// configuration `index`. Under libFuzzer each input goes to one, drawn from its hash
/// (a mutation moves it between them, so all are fuzzed, at the cost of one);
/// the regression runner feeds every input to every configuration.
inline bool runs_configuration(std::span<const std::uint8_t> data, std::uint64_t index, std::uint64_t count) {
  return feed_every_way || (input_hash(data) >> 8) % count == index;
}

/// Feeds `data` whole at one receive time, then in chunks of 1–64 bytes (sizes drawn
/// from a generator seeded by the input, so a crash replays exactly) at that same
/// time, then in the same chunks each arriving `ns_per_byte` per byte after the
/// start, like a serial line; each pass to a fresh parser from `make()`.
/// `feed(parser, bytes, t_receive_ns, context)` hands a chunk over;
/// `finish(parser, context)` ends the input (a plugin's stop()). Returns what the
/// whole feed produced.
template <class Make, class Feed, class Finish>
Tally feed_both_ways(std::span<const std::uint8_t> data, TimeNs ns_per_byte, Make make, Feed feed, Finish finish) {
  const TimeNs end_ns = kStartNs + static_cast<TimeNs>(data.size()) * ns_per_byte;
  CountingContext whole;
  {
    auto parser = make(whole);
    feed(parser, data, end_ns, whole);
    finish(parser, whole);
  }
  const std::uint64_t hash = input_hash(data);
  static const bool verbose = std::getenv("SEAFUSE_FUZZ_VERBOSE") != nullptr;
  // The regression runner (replay_main.cpp) checks every input chunked.
  if (!feed_every_way && (hash >> 32) % kChunkedSampleEvery != 0) {
    if (verbose) std::fprintf(stderr, "  %s (not chunked)\n", describe(whole.tally).c_str());
    return whole.tally;
  }
  // The chunked passes: `timed` false, every chunk at end_ns; true, at its arrival.
  auto chunked_pass = [&](CountingContext& context, bool timed) {
    auto parser = make(context);
    std::uint64_t state = hash;
    std::size_t at = 0;
    while (at < data.size()) {
      state = state * 6364136223846793005ull + 1442695040888963407ull;
      const std::size_t size = std::min<std::size_t>(1 + (state >> 58), data.size() - at);
      at += size;
      const TimeNs t = timed ? kStartNs + static_cast<TimeNs>(at) * ns_per_byte : end_ns;
      feed(parser, data.subspan(at - size, size), t, context);
    }
    finish(parser, context);
  };
  CountingContext chunked, timed;
  chunked_pass(chunked, false);
  chunked_pass(timed, true);
  // SEAFUSE_FUZZ_VERBOSE=1: what each input gave, to check that a seed parses.
  if (verbose) std::fprintf(stderr, "  %s\n", describe(whole.tally).c_str());
  if (!(whole.tally == chunked.tally)) {
    fail("chunking changed the result: whole: " + describe(whole.tally) + " / chunked: " + describe(chunked.tally));
  }
  return whole.tally;
}

}  // namespace sf::fuzz
