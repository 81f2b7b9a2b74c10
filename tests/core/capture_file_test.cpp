// The .sfcap capture format read back: records as written, and files that end
// badly (cut short, a corrupt length) keep every record before the bad one and
// say at which byte.

#include <gtest/gtest.h>

#include <fstream>

#include "temp_dir.hpp"
#include "transport/capture_file.hpp"

namespace sf {
namespace {

std::string capture_bytes(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

class CaptureFile : public ::testing::Test {
 protected:
  // Three records of 3, 0 and 5 bytes.
  std::filesystem::path write_three() {
    const auto file = dir_ / "three.sfcap";
    CaptureWriter w(file);
    const std::vector<std::uint8_t> a{1, 2, 3}, b{}, c{9, 8, 7, 6, 5};
    w.write(1'000, a);
    w.write(2'000, b);
    w.write(-3'000, c);  // any time is stored as given: a clock may have been stepped
    w.flush();
    return file;
  }
  test::TempDir dir_;
};

TEST_F(CaptureFile, RecordsComeBackAsWritten) {
  CaptureReader r(write_three());
  CaptureReader::Record rec;
  ASSERT_TRUE(r.next(rec));
  EXPECT_EQ(rec.t_receive_ns, 1'000);
  EXPECT_EQ(rec.bytes, (std::vector<std::uint8_t>{1, 2, 3}));
  ASSERT_TRUE(r.next(rec));
  EXPECT_EQ(rec.t_receive_ns, 2'000);
  EXPECT_TRUE(rec.bytes.empty());
  ASSERT_TRUE(r.next(rec));
  EXPECT_EQ(rec.t_receive_ns, -3'000);
  EXPECT_EQ(rec.bytes, (std::vector<std::uint8_t>{9, 8, 7, 6, 5}));
  EXPECT_FALSE(r.next(rec));
  EXPECT_EQ(r.error(), "");
  EXPECT_EQ(r.bytes_read(), 8u);
}

TEST_F(CaptureFile, AFileCutShortKeepsTheRecordsBeforeAndSaysWhere) {
  std::string bytes = capture_bytes(write_three());
  bytes.resize(bytes.size() - 2);  // the last record's payload, 2 bytes short
  CaptureReader r(bytes, "cut.sfcap");
  int records = 0;
  while (r.next()) ++records;
  EXPECT_EQ(records, 2);
  // The third record starts after the magic (8) and two records (12 + 3, 12 + 0).
  EXPECT_EQ(r.error(), "cut.sfcap: byte 35: a record of 5 bytes, but only 3 follow: cut short, or a corrupt header");
}

TEST_F(CaptureFile, ACorruptLengthIsRefusedBeforeAnythingIsAllocated) {
  std::string bytes = capture_bytes(write_three());
  // The first record's length field (after the magic and its 8-byte time): 4 GiB − 1.
  for (int i = 0; i < 4; ++i) bytes[16 + i] = '\xff';
  CaptureReader r(bytes, "corrupt.sfcap");
  EXPECT_FALSE(r.next());
  EXPECT_NE(r.error().find("corrupt.sfcap: byte 8: a record of 4294967295 bytes"), std::string::npos) << r.error();
}

TEST_F(CaptureFile, AHeaderCutShort) {
  std::string bytes = capture_bytes(write_three()) + std::string(5, '\0');
  // After the magic (8) and the three records (12 + 3, 12 + 0, 12 + 5): byte 52.
  CaptureReader r(bytes, "x.sfcap");
  int records = 0;
  while (r.next()) ++records;
  EXPECT_EQ(records, 3);
  EXPECT_EQ(r.error(), "x.sfcap: byte 52: a record header cut short (5 bytes left): the recorder stopped mid-write?");
}

TEST_F(CaptureFile, AFileWithoutTheMagicIsNotACapture) {
  EXPECT_THROW(CaptureReader(std::string("SFCAP2\n\0", 8), "other.sfcap"), std::runtime_error);
  EXPECT_THROW(CaptureReader(std::string(), "empty.sfcap"), std::runtime_error);
}

}  // namespace
}  // namespace sf
