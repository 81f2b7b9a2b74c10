#pragma once
/// @file
/// NMEA 0183 framing for any plugin that reads NMEA-style text (GPS, compass,
/// depth sounder): finds `$…*hh` sentences in a byte stream split anywhere,
/// verifies the XOR checksum, and splits fields. No I/O, no allocation per byte.
///
/// Resynchronisation rules (docs/nmea-gps.md#framing-and-checksum): a `$` or `!` always starts a
/// new sentence, abandoning a partial one (a sentence cut off mid-line with the next
/// spliced in); a line longer than kMaxSentence, or one holding a control or
/// non-ASCII byte, is rejected; `\r\r\n` and bare `\n` both end a line.

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "sf/time.hpp"

namespace sf::nmea {

inline constexpr std::size_t kMaxSentence = 256;

/// Why the framer rejected a line.
enum class FrameError {
  bad_checksum,
  missing_checksum,
  too_long,
  bad_character,
  truncated,  ///< a new `$` arrived before the line ended
};

std::string_view to_string(FrameError error);

/// One verified sentence: `body` is everything between `$` and `*` (e.g.
/// "GPGGA,…"); `tag` is its first field (e.g. "GPGGA").
struct Sentence {
  std::string_view body;
  std::string_view tag;
  std::string_view type() const;    ///< the last three letters of a talker tag ("GGA")
  std::string_view talker() const;  ///< the first two letters ("GP"); "" for `P…` tags
  bool proprietary() const { return !tag.empty() && tag.front() == 'P'; }
};

/// XOR of the characters of `body` (the part between `$` and `*`).
std::uint8_t checksum(std::string_view body);

/// "$" + body + "*" + two uppercase hex digits + "\r\n".
std::string with_checksum(std::string_view body);

/// Accumulates bytes and calls back once per complete line.
class Framer {
 public:
  /// When false, a sentence without `*hh` is accepted (some compasses omit it).
  explicit Framer(bool require_checksum = true) : require_checksum_(require_checksum) {}

  /// Feeds bytes; `on_sentence(const Sentence&)` for each good sentence and
  /// `on_error(FrameError, std::string_view raw_line)` for each rejected one.
  template <class OnSentence, class OnError>
  void feed(std::span<const std::uint8_t> bytes, OnSentence&& on_sentence, OnError&& on_error);

  /// Drops a partial line (after a reconnect).
  void reset() {
    length_ = 0;
    in_sentence_ = false;
    overflow_ = false;
  }

 private:
  template <class OnSentence, class OnError>
  void finish_line(OnSentence& on_sentence, OnError& on_error);
  void begin_sentence() {
    in_sentence_ = true;
    overflow_ = false;
    length_ = 0;
  }
  /// Keeps what fits of [from, to) and notes when a line outgrows kMaxSentence.
  void append(const char* from, const char* to) {
    const auto size = static_cast<std::size_t>(to - from);
    const std::size_t kept = std::min(size, kMaxSentence - length_);
    std::memcpy(line_ + length_, from, kept);
    length_ += kept;
    if (kept < size) overflow_ = true;
  }

  bool require_checksum_;
  char line_[kMaxSentence];
  std::size_t length_ = 0;
  bool in_sentence_ = false;
  bool overflow_ = false;
};

/// True when every character of `line` is printable ASCII (0x20–0x7e).
bool printable_ascii(std::string_view line);

namespace detail {
/// The next position of one byte in a buffer, remembered until the scan passes it, so
/// that looking for several delimiters costs one pass over the buffer per delimiter.
struct NextByte {
  char byte;
  const char* found = nullptr;  ///< nullptr: not searched yet
  const char* at_or_after(const char* from, const char* end) {
    if (found == nullptr || found < from) {
      const void* hit = std::memchr(from, byte, static_cast<std::size_t>(end - from));
      found = hit != nullptr ? static_cast<const char*>(hit) : end;
    }
    return found;
  }
};
}  // namespace detail

/// Splits a sentence body on commas: fields[0] is the tag. Reuses `out`'s storage.
void split_fields(std::string_view body, std::vector<std::string_view>& out);

/// Field parsers: nullopt for an empty or malformed field.
std::optional<double> parse_double(std::string_view field);
std::optional<int> parse_int(std::string_view field);
/// `ddmm.mmmm` / `dddmm.mmmm` plus hemisphere N/S/E/W → signed degrees.
std::optional<double> parse_latitude(std::string_view value, std::string_view hemisphere);
std::optional<double> parse_longitude(std::string_view value, std::string_view hemisphere);
/// `hhmmss[.ss]` → nanoseconds since midnight.
std::optional<TimeNs> parse_time_of_day(std::string_view field);
/// `ddmmyy` → days since the epoch (years 80–99 → 19xx, else 20xx).
std::optional<std::int64_t> parse_date_ddmmyy(std::string_view field);

// ---- template implementation ----

template <class OnSentence, class OnError>
void Framer::feed(std::span<const std::uint8_t> bytes, OnSentence&& on_sentence, OnError&& on_error) {
  // The delimiters are found with memchr and the text between them copied whole,
  // rather than deciding byte by byte: a few calls per sentence instead of several
  // comparisons per byte (the cost that dominated the fuzz targets' executions).
  const char* p = reinterpret_cast<const char*>(bytes.data());
  const char* const end = p + bytes.size();
  detail::NextByte dollar{'$'}, bang{'!'}, cr{'\r'}, lf{'\n'};
  while (p != end) {
    const char* start = std::min(dollar.at_or_after(p, end), bang.at_or_after(p, end));
    if (!in_sentence_) {  // noise between sentences: skipped silently
      if (start == end) return;
      begin_sentence();
      p = start + 1;
      continue;
    }
    const char* stop = std::min(start, std::min(cr.at_or_after(p, end), lf.at_or_after(p, end)));
    append(p, stop);
    if (stop == end) return;
    if (stop == start) {  // a `$` or `!` before the line ended abandons the partial sentence
      if (length_ > 0) on_error(FrameError::truncated, std::string_view(line_, length_));
      begin_sentence();
    } else {
      finish_line(on_sentence, on_error);
    }
    p = stop + 1;
  }
}

template <class OnSentence, class OnError>
void Framer::finish_line(OnSentence& on_sentence, OnError& on_error) {
  in_sentence_ = false;
  const std::string_view line(line_, length_);
  if (overflow_) return on_error(FrameError::too_long, line);
  if (!printable_ascii(line)) return on_error(FrameError::bad_character, line);
  std::string_view body = line;
  const std::size_t star = line.rfind('*');
  if (star == std::string_view::npos) {
    if (require_checksum_) return on_error(FrameError::missing_checksum, line);
  } else {
    body = line.substr(0, star);
    const std::string_view hex = line.substr(star + 1);
    auto nibble = [](char h) -> int {
      if (h >= '0' && h <= '9') return h - '0';
      if (h >= 'A' && h <= 'F') return h - 'A' + 10;
      if (h >= 'a' && h <= 'f') return h - 'a' + 10;
      return -1;
    };
    if (hex.size() != 2 || nibble(hex[0]) < 0 || nibble(hex[1]) < 0 ||
        ((nibble(hex[0]) << 4) | nibble(hex[1])) != checksum(body)) {
      return on_error(FrameError::bad_checksum, line);
    }
  }
  const std::size_t comma = body.find(',');
  Sentence sentence{body, body.substr(0, comma)};
  on_sentence(sentence);
}

}  // namespace sf::nmea
