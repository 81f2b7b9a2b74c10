// TextDecoder: every encoding YSI files come in, decided from the first bytes, and
// the same text whatever the chunking.

#include "text_decoder.hpp"

#include <gtest/gtest.h>

#include <string>

namespace sf {
namespace {

std::span<const std::uint8_t> bytes_of(std::string_view s) {
  return {reinterpret_cast<const std::uint8_t*>(s.data()), s.size()};
}

std::string decode_whole(std::string_view bytes, TextEncoding* encoding = nullptr) {
  TextDecoder d;
  std::string out;
  d.decode(bytes_of(bytes), out);
  d.flush(out);
  if (encoding) *encoding = d.encoding();
  return out;
}

std::string decode_bytewise(std::string_view bytes) {
  TextDecoder d;
  std::string out;
  for (std::size_t i = 0; i < bytes.size(); ++i) d.decode(bytes_of(bytes.substr(i, 1)), out);
  d.flush(out);
  return out;
}

// "T°µ😀" : T (ASCII), ° U+00B0, µ U+00B5, U+1F600 (a surrogate pair in UTF-16).
const std::string kUtf8 = "T\xC2\xB0\xC2\xB5\xF0\x9F\x98\x80";
const std::string kUtf16le = std::string("T\0\xB0\0\xB5\0\x3D\xD8\x00\xDE", 10);
const std::string kUtf16be = std::string("\0T\0\xB0\0\xB5\xD8\x3D\xDE\x00", 10);

TEST(TextDecoder, EveryEncodingGivesTheSameUtf8WholeOrByteByByte) {
  struct Case {
    std::string bytes;
    TextEncoding encoding;
  };
  const Case cases[] = {
      {kUtf8, TextEncoding::bytes},
      {"\xEF\xBB\xBF" + kUtf8, TextEncoding::utf8_bom},
      {"\xFF\xFE" + kUtf16le, TextEncoding::utf16le},
      {"\xFE\xFF" + kUtf16be, TextEncoding::utf16be},
      // Without a mark: two printable ASCII characters tell the byte order.
      {std::string("a\0", 2) + kUtf16le, TextEncoding::utf16le},
      {std::string("\0a", 2) + kUtf16be, TextEncoding::utf16be},
  };
  for (const auto& c : cases) {
    TextEncoding e{};
    const std::string expected = (c.bytes[0] == 'a' || c.bytes[1] == 'a' ? "a" : "") + kUtf8;
    EXPECT_EQ(decode_whole(c.bytes, &e), expected);
    EXPECT_EQ(e, c.encoding);
    EXPECT_EQ(decode_bytewise(c.bytes), expected);
  }
}

TEST(TextDecoder, LoneSurrogatesBecomeReplacementCharactersAndAreCounted) {
  TextDecoder d;
  std::string out;
  // A high surrogate followed by 'A', then a lone low surrogate.
  d.decode(bytes_of(std::string("\xFF\xFE\x3D\xD8"
                                "A\0\x00\xDE"
                                "B\0",
                                10)),
           out);
  EXPECT_EQ(out,
            "\xEF\xBF\xBD"
            "A"
            "\xEF\xBF\xBD"
            "B");
  EXPECT_EQ(d.invalid_units(), 2u);
}

TEST(TextDecoder, LatinOneAndSerialNoiseArePassedThrough) {
  // The sondes' Latin-1 µ (B5), and a break (00) in serial data: not UTF-16.
  EXPECT_EQ(decode_whole("uS\xB5"), "uS\xB5");
  EXPECT_EQ(decode_whole(std::string("\0\x01"
                                     "abc",
                                     5)),
            std::string("\0\x01"
                        "abc",
                        5));
  EXPECT_EQ(decode_whole(std::string("a\0\x01\0", 4)), std::string("a\0\x01\0", 4));
  // Fewer bytes than it takes to decide: passed on at the end.
  EXPECT_EQ(decode_whole("a"), "a");
}

TEST(TextDecoder, ResetStartsANewStream) {
  TextDecoder d;
  std::string out;
  d.decode(bytes_of(std::string("\xFF\xFE"
                                "a\0",
                                4)),
           out);
  d.reset();
  d.decode(bytes_of("abcd"), out);
  EXPECT_EQ(out, "aabcd");
  EXPECT_EQ(d.encoding(), TextEncoding::bytes);
}

}  // namespace
}  // namespace sf
