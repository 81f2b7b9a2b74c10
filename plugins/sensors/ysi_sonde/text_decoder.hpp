#pragma once
// Turns the bytes of a sonde stream or an exported file into UTF-8 text, whatever
// the encoding it arrives in (docs/ysi-sonde.md §4): KorEXO writes its CSV
// exports in UTF-16 little-endian with a byte-order mark, EcoWatch and the sondes
// themselves write ASCII (with Latin-1 µ and ° in some units), a spreadsheet re-save
// may add a UTF-8 byte-order mark.
//
// The encoding is decided once, from the first bytes after a start or a reset:
//   EF BB BF                 UTF-8 with a byte-order mark (the mark is dropped)
//   FF FE / FE FF            UTF-16 little- / big-endian with a byte-order mark
//   a 00 b 00 / 00 a 00 b    UTF-16 little- / big-endian without one (a, b printable)
//   anything else            bytes passed through unchanged (ASCII, Latin-1, UTF-8)
// Chunk boundaries do not matter: a mark, a code unit or a surrogate pair split
// between two calls decodes as if it came whole.

#include <cstdint>
#include <span>
#include <string>
#include <string_view>

namespace sf {

enum class TextEncoding { undecided, bytes, utf8_bom, utf16le, utf16be };

/// "UTF-16LE", …; for messages.
std::string_view to_string(TextEncoding encoding);

class TextDecoder {
 public:
  /// Appends the text of `bytes` to `out` (UTF-8, or the bytes themselves).
  void decode(std::span<const std::uint8_t> bytes, std::string& out);

  /// The encoding in use; undecided until enough bytes arrived to tell.
  TextEncoding encoding() const { return encoding_; }
  /// True when the encoding was announced by a byte-order mark.
  bool had_byte_order_mark() const { return bom_; }
  /// UTF-16 code units that were not valid (a lone surrogate): written as U+FFFD.
  std::uint64_t invalid_units() const { return invalid_units_; }

  /// At the end of a stream: bytes still held to decide the encoding are passed on
  /// as they are (fewer than four bytes in all).
  void flush(std::string& out);

  /// Forgets the encoding and any partial character (a new stream starts).
  void reset() { *this = TextDecoder{}; }

 private:
  void decide();
  void decode_utf16(std::string& out);
  void append_code_point(std::uint32_t cp, std::string& out);

  TextEncoding encoding_ = TextEncoding::undecided;
  bool bom_ = false;
  std::string head_;     ///< bytes held while the encoding is undecided
  std::string partial_;  ///< an incomplete UTF-16 code unit (one byte)
  std::uint32_t high_surrogate_ = 0;
  std::uint64_t invalid_units_ = 0;
};

}  // namespace sf
