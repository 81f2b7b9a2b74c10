#include <gtest/gtest.h>

#include "recording_context.hpp"
#include "sf/nmea.hpp"

namespace sf {
namespace {

struct Framed {
  std::vector<std::string> sentences;
  std::vector<nmea::FrameError> errors;
};

Framed frame(std::string_view input, std::size_t chunk = 0, bool require_checksum = true) {
  Framed out;
  nmea::Framer framer(require_checksum);
  const auto bytes = test::bytes_of(input);
  const std::size_t step = chunk == 0 ? bytes.size() : chunk;
  for (std::size_t i = 0; i < bytes.size(); i += step) {
    framer.feed(
        bytes.subspan(i, std::min(step, bytes.size() - i)),
        [&](const nmea::Sentence& s) { out.sentences.emplace_back(s.body); },
        [&](nmea::FrameError e, std::string_view) { out.errors.push_back(e); });
  }
  return out;
}

TEST(Nmea, ChecksumOfPublishedExamples) {
  // Examples from docs/nmea-gps.md#framing-and-checksum, whose checksums were recomputed there.
  EXPECT_EQ(nmea::checksum("GNGGA,001043.00,4404.14036,N,12118.85961,W,1,12,0.98,1113.0,M,-21.3,M,,"), 0x47);
  EXPECT_EQ(nmea::checksum("GPGGA,,,,,,0,,,,M,,M,,"), 0x66);
  EXPECT_EQ(nmea::with_checksum("GPHDT,274.07,T"), "$GPHDT,274.07,T*03\r\n");
}

TEST(Nmea, SplitAnywhereGivesTheSameSentences) {
  const std::string input = "$GPHDT,274.07,T*03\r\n$GPGGA,,,,,,0,,,,M,,M,,*66\r\n";
  for (std::size_t chunk : {1, 2, 3, 7, 100}) {
    const Framed f = frame(input, chunk);
    ASSERT_EQ(f.sentences.size(), 2u) << "chunk " << chunk;
    EXPECT_EQ(f.sentences[0], "GPHDT,274.07,T");
    EXPECT_TRUE(f.errors.empty());
  }
}

TEST(Nmea, BadChecksumIsRejectedAndTheNextSentenceSurvives) {
  const Framed f = frame("$GPHDT,274.07,T*04\r\n$GPHDT,274.07,T*03\r\n");
  ASSERT_EQ(f.errors.size(), 1u);
  EXPECT_EQ(f.errors[0], nmea::FrameError::bad_checksum);
  EXPECT_EQ(f.sentences.size(), 1u);
}

TEST(Nmea, LowerCaseHexAndDoubleCarriageReturnAreAccepted) {
  const Framed f = frame("$SDHDG,234.6,,,1.3,E*34\r\r\n$HCHDG,271.1,10.7,E,12.2,W*52\n");
  EXPECT_EQ(f.sentences.size(), 2u);
  EXPECT_TRUE(f.errors.empty());
}

TEST(Nmea, SentenceCutOffBySplicedSentenceIsReportedTruncated) {
  const Framed f = frame("$GPGSV,3,1,11,03,03,111,00,04,15,2$GPHDT,274.07,T*03\r\n");
  ASSERT_EQ(f.errors.size(), 1u);
  EXPECT_EQ(f.errors[0], nmea::FrameError::truncated);
  ASSERT_EQ(f.sentences.size(), 1u);
  EXPECT_EQ(f.sentences[0], "GPHDT,274.07,T");
}

TEST(Nmea, BinaryGarbageAndOverlongLinesAreRejected) {
  std::string garbage = "\x01\xff\x80$GP\x01HDT,1,T*00\r\n";
  garbage += "$" + std::string(300, 'A') + "\r\n";
  garbage += "\xfe\xfe$GPHDT,274.07,T*03\r\n";
  const Framed f = frame(garbage);
  ASSERT_EQ(f.errors.size(), 2u);
  EXPECT_EQ(f.errors[0], nmea::FrameError::bad_character);
  EXPECT_EQ(f.errors[1], nmea::FrameError::too_long);
  EXPECT_EQ(f.sentences.size(), 1u);
}

TEST(Nmea, MissingChecksumIsAnErrorUnlessAllowed) {
  EXPECT_EQ(frame("$GPHDT,274.07,T\r\n").errors.at(0), nmea::FrameError::missing_checksum);
  EXPECT_EQ(frame("$GPHDT,274.07,T\r\n", 0, false).sentences.size(), 1u);
}

TEST(Nmea, SentenceTalkerAndType) {
  nmea::Framer framer;
  std::vector<std::pair<std::string, std::string>> seen;
  framer.feed(
      test::bytes_of("$GNGGA,,,,,,0,,,,M,,M,,*78\r\n$PTNTHPR,85.9,N,-0.9,N,0.8,N*2C\r\n"),
      [&](const nmea::Sentence& s) { seen.emplace_back(s.talker(), s.type()); },
      [](nmea::FrameError, std::string_view) { FAIL(); });
  ASSERT_EQ(seen.size(), 2u);
  EXPECT_EQ(seen[0], std::make_pair(std::string("GN"), std::string("GGA")));
  EXPECT_EQ(seen[1], std::make_pair(std::string(""), std::string("PTNTHPR")));
}

TEST(Nmea, FieldParsers) {
  EXPECT_NEAR(*nmea::parse_latitude("4404.14036", "N"), 44.0 + 4.14036 / 60.0, 1e-12);
  EXPECT_NEAR(*nmea::parse_longitude("12118.85961", "W"), -(121.0 + 18.85961 / 60.0), 1e-12);
  EXPECT_FALSE(nmea::parse_latitude("4404.14036", "E"));
  EXPECT_FALSE(nmea::parse_latitude("404.14036", "N"));  // degrees need two digits
  EXPECT_FALSE(nmea::parse_latitude("4460.0", "N"));     // 60 minutes
  EXPECT_FALSE(nmea::parse_latitude("", "N"));
  EXPECT_EQ(*nmea::parse_time_of_day("001043.00"), (10 * 60 + 43) * kNsPerSecond);
  EXPECT_EQ(*nmea::parse_time_of_day("235959.5"), 86399 * kNsPerSecond + kNsPerSecond / 2);
  EXPECT_FALSE(nmea::parse_time_of_day("246000"));
  EXPECT_EQ(*nmea::parse_date_ddmmyy("100117"), *days_from_civil(2017, 1, 10));
  EXPECT_FALSE(nmea::parse_date_ddmmyy("320117"));
  EXPECT_FALSE(nmea::parse_double("1.2.3"));
  EXPECT_EQ(*nmea::parse_double("-21.3"), -21.3);
}

}  // namespace
}  // namespace sf
