#pragma once
// Cuts a byte stream, split anywhere, into text lines. `\r\n`, `\n` and `\r` each end
// a line (docs/ysi-sonde.md §2: the 6-series ends samples with `\r\n`; SDI-12 responses
// end with `<CR><LF>`; a countdown may rewrite its line with a bare `\r`). Empty lines
// are dropped, so `\r\n` split between two chunks gives the same lines as whole.

#include <cstdint>
#include <span>
#include <string>
#include <string_view>

namespace sf {

class LineFramer {
 public:
  /// Longer than any header: about 10 characters per column on a 6-series, up to 20
  /// in a KorEXO export ("Chlorophyll µg/L"), 32 columns at most on an EXO, with room
  /// to spare; a longer line is garbage.
  static constexpr std::size_t kMaxLineChars = 2048;

  /// `on_line(std::string_view line)` per complete non-empty line (without its end);
  /// `on_too_long(std::string_view start)` once per line over kMaxLineChars, at its end.
  template <class OnLine, class OnTooLong>
  void feed(std::span<const std::uint8_t> bytes, OnLine&& on_line, OnTooLong&& on_too_long) {
    for (const std::uint8_t b : bytes) {
      if (b == '\r' || b == '\n') {
        if (overflow_) {
          on_too_long(std::string_view(line_));
        } else if (!line_.empty()) {
          on_line(std::string_view(line_));
        }
        line_.clear();
        overflow_ = false;
      } else if (line_.size() < kMaxLineChars) {
        line_ += static_cast<char>(b);
      } else {
        overflow_ = true;
      }
    }
  }

  /// Drops a partial line (after a reconnect).
  void reset() {
    line_.clear();
    overflow_ = false;
  }

 private:
  std::string line_;
  bool overflow_ = false;
};

}  // namespace sf
