// libFuzzer target: the SDK's NMEA 0183 framing and field parsers (sf/nmea.hpp),
// which every NMEA plugin uses. Checks, for each sentence the framer accepts, that
// it survives a round trip through with_checksum() unchanged, and that the field
// parsers' results stay in their documented ranges; and that the same bytes cut into
// chunks of 1–64 (drawn from the input's hash), one byte at a time at the worst, give
// the same sentences and errors in the same order as fed whole.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "fuzz_harness.hpp"
#include "sf/nmea.hpp"

namespace {

using sf::fuzz::require;

std::span<const std::uint8_t> bytes_of(std::string_view s) {
  return {reinterpret_cast<const std::uint8_t*>(s.data()), s.size()};
}

void check_fields(const sf::nmea::Sentence& s, std::vector<std::string_view>& fields) {
  require(s.type().size() <= s.tag.size() && s.talker().size() <= 2, "tag split wrongly");
  sf::nmea::split_fields(s.body, fields);
  require(!fields.empty() && fields.front() == s.tag, "first field is not the tag");
  for (std::size_t i = 0; i < fields.size(); ++i) {
    const std::string_view f = fields[i];
    const std::string_view next = i + 1 < fields.size() ? fields[i + 1] : std::string_view{};
    if (auto v = sf::nmea::parse_double(f)) require(std::isfinite(*v), "parse_double not finite");
    (void)sf::nmea::parse_int(f);
    if (auto lat = sf::nmea::parse_latitude(f, next))
      require(*lat >= -90.0 && *lat <= 90.0, "latitude out of range: " + std::string(f));
    if (auto lon = sf::nmea::parse_longitude(f, next))
      require(*lon >= -180.0 && *lon <= 180.0, "longitude out of range: " + std::string(f));
    if (auto t = sf::nmea::parse_time_of_day(f))
      require(*t >= 0 && *t < 86'401 * sf::kNsPerSecond, "time of day out of range");
    (void)sf::nmea::parse_date_ddmmyy(f);
  }
}

void run(std::span<const std::uint8_t> data, bool require_checksum) {
  sf::nmea::Framer framer(require_checksum);
  std::vector<std::string_view> fields;
  framer.feed(
      data,
      [&](const sf::nmea::Sentence& s) {
        check_fields(s, fields);
        // The body of an accepted sentence, framed again, must come back unchanged
        // (when `*hh` still fits: a sentence accepted without one may fill the buffer).
        const std::string body(s.body);
        if (body.size() + 3 > sf::nmea::kMaxSentence) return;
        const std::string line = sf::nmea::with_checksum(body);
        sf::nmea::Framer again;
        int seen = 0;
        again.feed(
            bytes_of(line),
            [&](const sf::nmea::Sentence& t) {
              ++seen;
              require(t.body == body, "round trip changed the body: " + body);
            },
            [&](sf::nmea::FrameError e, std::string_view) {
              sf::fuzz::fail("round trip rejected (" + std::string(sf::nmea::to_string(e)) + "): " + line);
            });
        require(seen == 1, "round trip gave no sentence: " + line);
      },
      [](sf::nmea::FrameError e, std::string_view raw) {
        require(!sf::nmea::to_string(e).empty(), "frame error without a name");
        require(raw.size() <= sf::nmea::kMaxSentence, "raw line longer than the buffer");
      });
}

/// What the framer reported, in order: each sentence's body, or an error and its line.
std::vector<std::string> events_of(std::span<const std::uint8_t> data, bool require_checksum, bool chunked) {
  sf::nmea::Framer framer(require_checksum);
  std::vector<std::string> events;
  auto on_sentence = [&](const sf::nmea::Sentence& s) { events.emplace_back(s.body); };
  auto on_error = [&](sf::nmea::FrameError e, std::string_view raw) {
    events.push_back(std::string(sf::nmea::to_string(e)) + ": " + std::string(raw));
  };
  if (!chunked) {
    framer.feed(data, on_sentence, on_error);
    return events;
  }
  std::uint64_t state = sf::fuzz::input_hash(data);
  for (std::size_t at = 0; at < data.size();) {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    const std::size_t size = std::min<std::size_t>(1 + (state >> 58), data.size() - at);
    framer.feed(data.subspan(at, size), on_sentence, on_error);
    at += size;
  }
  return events;
}

void require_chunking_changes_nothing(std::span<const std::uint8_t> data, bool require_checksum) {
  const auto whole = events_of(data, require_checksum, false);
  const auto chunked = events_of(data, require_checksum, true);
  require(whole == chunked, "chunking changed what the framer reported (" + std::to_string(whole.size()) + " vs " +
                                std::to_string(chunked.size()) + " events)");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  run({data, size}, true);
  run({data, size}, false);
  require_chunking_changes_nothing({data, size}, true);
  return 0;
}
