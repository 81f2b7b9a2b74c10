// libFuzzer target: the SDK's NMEA 0183 framing and field parsers (sf/nmea.hpp),
// which every NMEA plugin uses. Checks, for each sentence the framer accepts, that
// it survives a round trip through with_checksum() unchanged, and that the field
// parsers' results stay in their documented ranges.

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

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  run({data, size}, true);
  run({data, size}, false);
  return 0;
}
