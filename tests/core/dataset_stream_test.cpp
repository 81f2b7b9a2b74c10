// The dataset layout read as streams: CsvReader row by row, DatasetReader's
// time-ordered merge of the files, TruthTrajectory's window over truth.csv.

#include <array>
#include <fstream>
#include <functional>

#include <gtest/gtest.h>

#include "dataset/dataset_reader.hpp"
#include "evaluation/csv_reader.hpp"
#include "evaluation/truth_trajectory.hpp"
#include "temp_dir.hpp"

namespace sf {
namespace {

void write(const std::filesystem::path& file, const std::string& text) { std::ofstream(file) << text; }

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

TEST(CsvReader, ReadsRowsByColumnNameWithCommentsEmptyFieldsAndItsOwnLineNumbers) {
  test::TempDir dir;
  write(dir.path() / "a.csv", "\xEF\xBB\xBF# a comment\n t_s , x,y\r\n\n1.5,2,\n# another\n3, -4e2 ,5\n");
  CsvReader r(dir.path() / "a.csv", {"t_s", "y"});
  ASSERT_EQ(r.columns(), 3u);
  const int t = r.column("t_s"), x = r.column("x"), y = r.column("y");
  EXPECT_EQ(r.column("z"), -1);
  ASSERT_TRUE(r.next());
  EXPECT_EQ(r.line(), 4);
  EXPECT_DOUBLE_EQ(r.at(t), 1.5);
  EXPECT_DOUBLE_EQ(r.at(x), 2);
  EXPECT_TRUE(CsvReader::empty(r.at(y)));
  EXPECT_TRUE(CsvReader::empty(r.at(-1)));
  EXPECT_EQ(error_of([&] {
              r.require({t, y}, "y is needed");
            }),
            (dir.path() / "a.csv").string() + ":4: column 'y' (3) is empty: y is needed");
  ASSERT_TRUE(r.next());
  EXPECT_EQ(r.line(), 6);
  EXPECT_DOUBLE_EQ(r.at(x), -400);
  EXPECT_FALSE(r.next());
}

TEST(CsvReader, NamesFileAndLineOfEveryMalformedInput) {
  test::TempDir dir;
  const auto f = dir.path() / "b.csv";
  const std::string name = f.string();
  write(f, "t_s,x\n1,2\n3\n");
  CsvReader narrow(f, {});
  ASSERT_TRUE(narrow.next());
  EXPECT_EQ(error_of([&] { narrow.next(); }), name + ":3: expected 2 fields, got 1");
  write(f, "t_s,x\n1,2x\n");
  CsvReader word(f, {});
  EXPECT_EQ(error_of([&] { word.next(); }), name + ":2: column 'x': '2x' is not a number");
  write(f, "t_s,x\n1,inf\n");
  CsvReader infinite(f, {});
  EXPECT_EQ(error_of([&] { infinite.next(); }), name + ":2: column 'x': 'inf' is not a number");
  write(f, "# only a comment\n");
  EXPECT_EQ(error_of([&] { CsvReader(f, {}); }), name + ": empty (no header row)");
  write(f, "t_s,x\n");
  EXPECT_EQ(error_of([&] { CsvReader(f, {"y"}); }), name + ":1: missing column 'y'");
  EXPECT_EQ(error_of([&] { CsvReader(dir.path() / "none.csv", {}); }),
            (dir.path() / "none.csv").string() + ": cannot open");
}

class DatasetStreams : public ::testing::Test {
 protected:
  void SetUp() override {
    write(dir.path() / "imu.csv",
          "t_s,ax,ay,az,gx,gy,gz\n10.00,0,0,-9.8,0,0,0.1\n10.01,0,0,-9.8,0,0,0.2\n"
          "10.02,0,0,-9.8,0,0,0.3\n");
    write(dir.path() / "gps.csv",
          "t_s,lat_deg,lon_deg,h_m,vn,ve,vd,sigma_h_m,sigma_v_m\n"
          "10.01,46.5,6.6,400,1,2,,1.5,3\n10.02,46.5,6.6,400,,,,1.5,3\n");
    write(dir.path() / "mag.csv", "t_s,mx,my,mz\n10.00,20,1,-40\n10.015,20,1,-40\n");
  }
  std::vector<Measurement> read_all(const DatasetOptions& options = {}) {
    DatasetReader reader(dir.path(), mapping, options);
    std::vector<Measurement> out;
    while (auto m = reader.next()) out.push_back(std::move(*m));
    rows = {reader.imu_rows(), reader.gps_rows(), reader.mag_rows(), reader.heading_rows()};
    return out;
  }
  test::TempDir dir;
  DatasetMapping mapping{"imu", "gps", "mag", "compass"};
  std::array<std::size_t, 4> rows{};
};

// What a measurement is, in a word, for comparing orders.
std::string kind_of(const Measurement& m) {
  if (m.get_if<GnssFix>()) return "fix";
  if (m.get_if<GnssVelocity>()) return "vel";
  const auto& s = std::get<ImuSample>(m.data);
  return s.has_angular_rate ? "imu" : "mag";
}

TEST_F(DatasetStreams, AreMergedByTimeWithTiesInTheDocumentedOrder) {
  const auto all = read_all();
  std::vector<std::pair<TimeNs, std::string>> got;
  for (const auto& m : all) got.emplace_back(m.header.t_valid_ns, kind_of(m));
  const TimeNs t0 = seconds_to_ns(10.0), ms = kNsPerSecond / 1000;
  const std::vector<std::pair<TimeNs, std::string>> expected{
      {t0, "imu"},           {t0, "mag"},           {t0 + 10 * ms, "imu"}, {t0 + 10 * ms, "fix"},
      {t0 + 10 * ms, "vel"}, {t0 + 15 * ms, "mag"}, {t0 + 20 * ms, "imu"}, {t0 + 20 * ms, "fix"}};
  EXPECT_EQ(got, expected);
  EXPECT_EQ(rows, (std::array<std::size_t, 4>{3, 2, 2, 0}));  // no heading.csv: not read
  EXPECT_EQ(all[0].header.sensor, "imu");
  EXPECT_EQ(all[1].header.sensor, "mag");
  EXPECT_NEAR(std::get<ImuSample>(all[1].data).mag_b_gauss->x(), 0.2, 1e-12);  // µT → Gauss
  EXPECT_FALSE(std::get<GnssVelocity>(all[4].data).has_vertical);
}

TEST_F(DatasetStreams, ImuStampedAtItsStartIsDatedAtTheNextRowAndTheLastOneIntervalOn) {
  DatasetOptions options;
  options.imu_stamp = DatasetOptions::ImuStamp::start;
  mapping.gps = mapping.mag = "";
  const auto all = read_all(options);
  ASSERT_EQ(all.size(), 3u);
  const TimeNs t0 = seconds_to_ns(10.0), ms = kNsPerSecond / 1000;
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(all[i].header.t_valid_ns, t0 + (i + 1) * 10 * ms);
    EXPECT_NEAR(std::get<ImuSample>(all[i].data).omega_b_rps.z(), 0.1 * (i + 1), 1e-12);  // each row's own values
  }
}

TEST_F(DatasetStreams, ARowDatedBeforeTheOneAboveStopsTheReadAtItsLine) {
  write(dir.path() / "mag.csv", "t_s,mx,my,mz\n10.00,20,1,-40\n9.5,20,1,-40\n");
  EXPECT_EQ(error_of([&] { read_all(); }),
            (dir.path() / "mag.csv").string() +
                ":3: column 't_s' (1): 9.5 s is before the row above (10 s): the rows of a dataset file go "
                "forward in time");
}

TEST_F(DatasetStreams, ARowThatBreaksTheSdkContractStopsTheReadAtItsLine) {
  write(dir.path() / "gps.csv", "t_s,lat_deg,lon_deg,h_m,vn,ve,vd,sigma_h_m,sigma_v_m\n10.01,95,6.6,400,,,,1.5,3\n");
  const std::string e = error_of([&] { read_all(); });
  EXPECT_EQ(e.rfind((dir.path() / "gps.csv").string() + ":2: ", 0), 0u) << e;
  EXPECT_NE(e.find("lat"), std::string::npos) << e;
}

TEST_F(DatasetStreams, ATimeBeyondTheLayoutsRangeStopsTheReadAtItsLine) {
  // ±4e9 s keeps every difference of two times inside a 64-bit nanosecond count.
  write(dir.path() / "mag.csv", "t_s,mx,my,mz\n10.00,20,1,-40\n5e9,20,1,-40\n");
  const std::string e = error_of([&] { read_all(); });
  EXPECT_EQ(e.rfind((dir.path() / "mag.csv").string() + ":3: column 't_s' (1): ", 0), 0u) << e;
  EXPECT_NE(e.find("outside ±4e9 s"), std::string::npos) << e;
}

// A truth file at 10 Hz for `seconds`, moving north at 1 m/s.
void write_truth(const std::filesystem::path& file, int seconds) {
  std::ofstream out(file);
  out << "t_s,lat_deg,lon_deg,h_m,vn,ve,vd\n";
  out.precision(12);
  for (int i = 0; i <= seconds * 10; ++i)
    out << 100 + i * 0.1 << "," << 46.5 + i * 0.1 / 111'000.0 << ",6.6,400,1,0,0\n";
}

TEST(TruthWindow, LooksUpAndInterpolatesWhileHoldingOnlyWhatTheWindowKeeps) {
  test::TempDir dir;
  write_truth(dir.path() / "truth.csv", 600);  // 6001 rows
  TruthTrajectory truth = TruthTrajectory::open(dir.path() / "truth.csv", 5 * kNsPerSecond);
  EXPECT_EQ(truth.first_ns(), seconds_to_ns(100.0));
  EXPECT_EQ(truth.last_ns(), seconds_to_ns(700.0));
  EXPECT_EQ(truth.max_interpolation_ns(), seconds_to_ns(0.25));
  std::size_t most_held = 0;
  for (double t = 100; t <= 700; t += 0.37) {
    const auto pose = truth.at(seconds_to_ns(t));
    ASSERT_TRUE(pose) << t;
    // 1 m/s north from the first sample; the 1e-5° per 1.11 m approximation of a degree is within 1 %.
    EXPECT_NEAR(pose->p_ned_m.x(), t - 100, 0.01 * (t - 100) + 1e-6) << t;
    most_held = std::max(most_held, truth.held());
  }
  // 5 s at 10 Hz, the sample before and the one read ahead: about 52, never the file.
  EXPECT_LE(most_held, 53u);
  EXPECT_EQ(truth.forgotten_lookups(), 0u);
  EXPECT_FALSE(truth.at(seconds_to_ns(100.0)));  // forgotten: counted
  EXPECT_EQ(truth.forgotten_lookups(), 1u);
  EXPECT_FALSE(truth.at(seconds_to_ns(700.1)));  // after the last row
}

TEST(TruthWindow, GivesItsOwnInstantsInOrder) {
  test::TempDir dir;
  write_truth(dir.path() / "truth.csv", 2);
  TruthTrajectory truth = TruthTrajectory::open(dir.path() / "truth.csv");
  std::vector<TimeNs> instants;
  for (auto t = std::optional<TimeNs>(truth.first_ns()); t; t = truth.sample_after(*t)) instants.push_back(*t);
  ASSERT_EQ(instants.size(), 21u);
  for (std::size_t i = 0; i < instants.size(); ++i) EXPECT_EQ(instants[i], seconds_to_ns(100 + 0.1 * i)) << i;
}

TEST(TruthWindow, AMalformedRowAnywhereStopsItBeforeAnyLookup) {
  test::TempDir dir;
  write_truth(dir.path() / "truth.csv", 60);
  std::ofstream(dir.path() / "truth.csv", std::ios::app) << "99,46.5,6.6,400,1,0,0\n";  // back in time, line 603
  EXPECT_EQ(error_of([&] { TruthTrajectory::open(dir.path() / "truth.csv"); }),
            (dir.path() / "truth.csv").string() +
                ":603: column 't_s' (1): not after the previous row (truth rows go forward in time)");
}

}  // namespace
}  // namespace sf
