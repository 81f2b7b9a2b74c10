// The fleet database writer against a real PostgreSQL + PostGIS server (a
// throwaway cluster): what a batch inserts and skips, the columns it adds, the
// row the server refuses, and a server that goes away in the middle.

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>

#include "collect/fleet_database.hpp"
#include "collect/fleet_rows.hpp"
#include "dds/water_quality_topic.hpp"
#include "pg_server.hpp"
#include "sf/fused_state.hpp"

namespace sf {
namespace {

msg::WaterQualitySample sample_message(int i, std::vector<WaterQualityParameter> parameters = {}) {
  GeoreferencedSample s;
  s.sensor = "sonde";
  s.seq = static_cast<std::uint64_t>(i);
  s.t_ns = 1'781'514'000'000'000'000LL + i * 1'000'000'000LL;
  // Values with all 17 digits in use: the text round trip must keep every bit.
  s.lat_deg = 46.4912345678901234 + 1e-7 * i;
  s.lon_deg = 6.6212345678901234 + 1e-7 * i;
  s.height_m = 372.123456789;
  s.sigma_north_m = s.sigma_east_m = 0.1 / 3.0;
  s.sigma_down_m = 2.0 / 3.0;
  s.h95_m = 0.0816;
  s.v95_m = 1.3;
  s.filter = "ekf";
  s.parameters = parameters.empty() ? std::vector<WaterQualityParameter>{{"temperature", "degC", 18.0 + 0.01 * i}}
                                    : std::move(parameters);
  return to_message(s, "boat-a");
}

std::vector<FleetRow> samples(int first, int n) {
  std::vector<FleetRow> rows;
  for (int i = first; i < first + n; ++i) rows.push_back(placed_record_row(FleetTable::samples, sample_message(i)));
  return rows;
}

class FleetDatabaseTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { server_ = std::make_unique<test::PgServer>(); }
  static void TearDownTestSuite() { server_.reset(); }
  void SetUp() override {
    schema_ = std::string("t_") + ::testing::UnitTest::GetInstance()->current_test_info()->name();
    for (char& c : schema_) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  PgRows query(const std::string& sql) { return PgConnection(server_->conninfo()).query(sql); }

  static std::unique_ptr<test::PgServer> server_;
  std::string schema_;
};
std::unique_ptr<test::PgServer> FleetDatabaseTest::server_;

TEST_F(FleetDatabaseTest, ABatchIsWrittenOnceAndAgainIsSkippedByKey) {
  FleetDatabase db(server_->conninfo(), schema_);
  const FleetWriteCounts first = db.write(samples(0, 5));
  EXPECT_EQ(first.inserted, 5u);
  EXPECT_EQ(first.duplicates, 0u);
  // The same five and two more: a history received again after a restart.
  const FleetWriteCounts second = db.write(samples(0, 7));
  EXPECT_EQ(second.inserted, 2u);
  EXPECT_EQ(second.duplicates, 5u);
  EXPECT_EQ(query("SELECT count(*) FROM " + schema_ + ".samples").rows[0][0], "7");
  // A schema made once is found again: the statements are idempotent.
  FleetDatabase again(server_->conninfo(), schema_);
  EXPECT_EQ(again.write(samples(6, 1)).duplicates, 1u);
}

TEST_F(FleetDatabaseTest, ValuesTimeAndGeometryComeBackExactly) {
  FleetDatabase db(server_->conninfo(), schema_);
  db.write(samples(3, 1));
  const msg::WaterQualitySample m = sample_message(3);
  const PgRows r = query(
      "SELECT lat_deg, lon_deg, height_m, sigma_down_m, \"temperature_degC\", ST_X(geom), ST_Y(geom),"
      " ST_Z(geom), ST_SRID(geom), extract(epoch FROM t)::numeric(20,6), iho_s44_order, flags_text "
      "FROM " +
      schema_ + ".samples");
  ASSERT_EQ(r.rows.size(), 1u);
  const auto& v = r.rows[0];
  EXPECT_EQ(std::stod(*v[0]), m.lat_deg());  // bit for bit: %.17g is a lossless text form
  EXPECT_EQ(std::stod(*v[1]), m.lon_deg());
  EXPECT_EQ(std::stod(*v[2]), m.height_m());
  EXPECT_EQ(std::stod(*v[3]), m.sigma_down_m());
  EXPECT_EQ(std::stod(*v[4]), m.parameters()[0].value());
  EXPECT_EQ(std::stod(*v[5]), m.lon_deg());  // x is the longitude (EPSG:4326, GIS order)
  EXPECT_EQ(std::stod(*v[6]), m.lat_deg());
  EXPECT_EQ(std::stod(*v[7]), m.height_m());
  EXPECT_EQ(*v[8], "4326");
  // timestamptz keeps microseconds: the generated time is t_ns to the microsecond.
  EXPECT_NEAR(std::stod(*v[9]), static_cast<double>(m.t_ns()) * 1e-9, 1e-6);
  EXPECT_EQ(*v[10], m.iho_s44_order());
  EXPECT_EQ(*v[11], "");  // a clean sample: no flags
}

TEST_F(FleetDatabaseTest, ASampleWithoutAFixHasNoGeometryNorOrder) {
  FleetDatabase db(server_->conninfo(), schema_);
  msg::WaterQualitySample m = sample_message(0);
  m.lat_deg(std::nan(""));
  m.lon_deg(std::nan(""));
  m.height_m(std::nan(""));
  m.flags(kSampleNoFix);
  db.write({placed_record_row(FleetTable::samples, m)});
  const PgRows r =
      query("SELECT geom IS NULL, lat_deg IS NULL, iho_s44_order IS NULL, flags FROM " + schema_ + ".samples");
  ASSERT_EQ(r.rows.size(), 1u);
  EXPECT_EQ(r.rows[0], (std::vector<PgValue>{"t", "t", "t", "1"}));
}

TEST_F(FleetDatabaseTest, ANewParameterAddsAColumnAndEarlierRowsHaveNoValue) {
  FleetDatabase db(server_->conninfo(), schema_);
  db.write(samples(0, 2));
  db.write({placed_record_row(FleetTable::samples,
                              sample_message(2, {{"temperature", "degC", 17.5}, {"turbidity", "NTU", 4.25}}))});
  const PgRows r = query("SELECT seq, \"turbidity_NTU\" FROM " + schema_ + ".samples ORDER BY seq");
  ASSERT_EQ(r.rows.size(), 3u);
  EXPECT_FALSE(r.rows[0][1].has_value());
  EXPECT_FALSE(r.rows[1][1].has_value());
  EXPECT_EQ(r.rows[2][1], PgValue("4.25"));
}

TEST_F(FleetDatabaseTest, AParameterSentTwiceIsOneColumnWithTheLastValue) {
  FleetDatabase db(server_->conninfo(), schema_);
  const FleetWriteCounts c = db.write({placed_record_row(
      FleetTable::samples,
      sample_message(0, {{"depth", "m", 0.5}, {"temperature", "degC", 18.0}, {"depth", "m", 0.7}}))});
  EXPECT_EQ(c.inserted, 1u);
  EXPECT_EQ(query("SELECT depth_m FROM " + schema_ + ".samples").rows[0][0], PgValue("0.7"));
}

TEST_F(FleetDatabaseTest, ARowTheServerRefusesIsLeftOutAndTheOthersWritten) {
  FleetDatabase db(server_->conninfo(), schema_);
  std::vector<FleetRow> rows = samples(0, 3);
  rows[1].values[1] = std::string("sonde\xff");  // not UTF-8: the server refuses the text
  const FleetWriteCounts c = db.write(rows);
  EXPECT_EQ(c.inserted, 2u);
  EXPECT_EQ(c.rejected, 1u);
  EXPECT_EQ(query("SELECT string_agg(seq::text, ',' ORDER BY seq) FROM " + schema_ + ".samples").rows[0][0],
            PgValue("0,2"));
}

TEST_F(FleetDatabaseTest, AServerGoneIsALostConnectionAndTheBatchIsWrittenOnceAfter) {
  auto db = std::make_unique<FleetDatabase>(server_->conninfo(), schema_);
  db->write(samples(0, 3));
  server_->crash();
  try {
    db->write(samples(0, 6));
    ADD_FAILURE() << "a write to a stopped server succeeded";
  } catch (const PgError& e) {
    EXPECT_TRUE(e.connection_lost()) << e.what();
  }
  EXPECT_THROW(FleetDatabase(server_->conninfo(), schema_), PgError);
  server_->restart();
  db = std::make_unique<FleetDatabase>(server_->conninfo(), schema_);
  const FleetWriteCounts c = db->write(samples(0, 6));
  EXPECT_EQ(c.inserted, 3u);
  EXPECT_EQ(c.duplicates, 3u);  // committed before the crash: kept by the server's log
  EXPECT_EQ(query("SELECT count(*) FROM " + schema_ + ".samples").rows[0][0], PgValue("6"));
}

TEST_F(FleetDatabaseTest, TheTrackViewJoinsStatesIntoLinesCutAtGaps) {
  FleetDatabase db(server_->conninfo(), schema_);
  std::vector<FleetRow> rows;
  for (int i = 0; i < 10; ++i) {
    msg::FusedState s;
    s.vessel("boat-a");
    s.filter("ekf");
    // Two runs of five states a second apart, 60 s between them: two lines.
    s.t_ns(1'781'514'000'000'000'000LL + (i < 5 ? i : 60 + i) * 1'000'000'000LL);
    s.lat_deg(46.49 + 1e-5 * i);
    s.lon_deg(6.62);
    s.height_m(372);
    s.status(kPositionValid);
    rows.push_back(track_row(s));
  }
  db.write(rows);
  const PgRows r = query("SELECT ST_NPoints(geom) FROM " + schema_ + ".track_lines ORDER BY t_start");
  ASSERT_EQ(r.rows.size(), 2u);
  EXPECT_EQ(r.rows[0][0], PgValue("5"));
  EXPECT_EQ(r.rows[1][0], PgValue("5"));
}

}  // namespace
}  // namespace sf
