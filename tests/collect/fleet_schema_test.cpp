// The fleet database's names and values, and the shore station's file.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "collect/fleet_schema.hpp"
#include "collect/row_buffer.hpp"
#include "collect/shore_config.hpp"
#include "config/vessel_config.hpp"
#include "sf/config_error.hpp"
#include "temp_dir.hpp"

namespace sf {
namespace {

TEST(FleetSchema, AParameterKeepsItsGeoPackageNameUnlessItCollidesOrIsTooLong) {
  EXPECT_EQ(parameter_column(FleetTable::samples, "temperature_degC"), "temperature_degC");
  // A parameter "height" in m would be the position's column: kept apart.
  EXPECT_EQ(parameter_column(FleetTable::samples, "height_m"), "param_height_m");
  EXPECT_EQ(parameter_column(FleetTable::samples, "geom"), "param_geom");
  const std::string a(70, 'a'), b = std::string(69, 'a') + "b";
  const std::string ca = parameter_column(FleetTable::samples, a), cb = parameter_column(FleetTable::samples, b);
  EXPECT_EQ(ca.size(), 63u);  // PostgreSQL's identifier limit
  EXPECT_NE(ca, cb);          // the hash of the whole name tells them apart
  EXPECT_EQ(ca, parameter_column(FleetTable::samples, a));
}

TEST(FleetSchema, ValuesAreLosslessTextAndNoValueIsNull) {
  EXPECT_FALSE(sql_double(std::nan("")).has_value());
  EXPECT_FALSE(sql_double(INFINITY).has_value());
  const double x = 0.1 + 0.2;
  EXPECT_EQ(std::stod(*sql_double(x)), x);
  EXPECT_EQ(*sql_integer(-9'000'000'000'000'000'000LL), "-9000000000000000000");
}

TEST(FleetSchema, EveryTableIsKeyedByVesselSourceAndTime) {
  for (const FleetTable t : all_fleet_tables()) {
    const FleetTableSpec& spec = table_spec(t);
    ASSERT_EQ(spec.key.size(), 3u) << spec.name;
    EXPECT_STREQ(spec.key[0], "vessel");
    EXPECT_STREQ(spec.key[2], "t_ns");
    EXPECT_STREQ(spec.columns[1].name, spec.key[1]) << spec.name;
  }
}

TEST(RowBuffer, BeyondItsCapacityTheOldestRowsAreGivenUpAndCounted) {
  RowBuffer buffer(3);
  for (int i = 0; i < 5; ++i) buffer.push(FleetRow{FleetTable::samples, {sql_integer(i)}, {}});
  const auto counts = buffer.counts();
  EXPECT_EQ(counts.received, 5u);
  EXPECT_EQ(counts.given_up, 2u);
  EXPECT_EQ(counts.held, 3u);
  const auto rows = buffer.take(10, std::chrono::milliseconds(0));
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0].values[0], PgValue("2"));
  EXPECT_EQ(rows[2].values[0], PgValue("4"));
}

class ShoreConfigTest : public ::testing::Test {
 protected:
  std::string error_of(const std::string& text) {
    try {
      load_shore_config(dir_.write("shore.yaml", text));
    } catch (const ConfigError& e) {
      return e.what();
    }
    return "";
  }
  test::TempDir dir_;
};

constexpr const char* kShore = R"(database: {connection: "dbname=fleet"}
dds: {profile: shore, domain: 1, peers: [127.0.0.1]}
vessels:
  - {id: boat-a}
  - {id: b2, soundings: "", state: seafuse/b2/shore/state}
)";

TEST_F(ShoreConfigTest, TopicsDefaultToTheVesselsDefaultNames) {
  const ShoreConfig c = load_shore_config(dir_.write("shore.yaml", kShore));
  EXPECT_EQ(c.connection, "dbname=fleet");
  EXPECT_EQ(c.schema, "seafuse");
  EXPECT_EQ(c.dds.domain, 1);
  EXPECT_FALSE(c.dds.shared_memory);  // the shore profile's
  ASSERT_EQ(c.vessels.size(), 2u);
  EXPECT_EQ(c.vessels[0].water_quality, "seafuse/boat_a/water_quality");  // '-' is no DDS topic character
  EXPECT_EQ(c.vessels[0].diagnostics, "seafuse/boat_a/diagnostics");
  EXPECT_EQ(c.vessels[1].soundings, "");
  EXPECT_EQ(c.vessels[1].state, "seafuse/b2/shore/state");
}

TEST_F(ShoreConfigTest, TheExampleShoreFileLoadsAndMatchesTheExampleVessel) {
  const ShoreConfig c = load_shore_config(std::filesystem::path(SF_TEST_SOURCE_DIR) / "config/example-shore.yaml");
  ASSERT_EQ(c.vessels.size(), 2u);
  EXPECT_EQ(c.vessels[0].id, "example-boat");
  EXPECT_EQ(c.vessels[0].soundings, "seafuse/example_boat/shore/soundings");
  EXPECT_EQ(c.vessels[1].state, "seafuse/survey_2/state");
  EXPECT_EQ(c.batch_rows, 1000u);
  // Every topic it collects from the example boat is one that boat's shore link publishes.
  const VesselConfig boat =
      load_vessel_config(std::filesystem::path(SF_TEST_SOURCE_DIR) / "config/example-vessel.yaml");
  const auto shore = std::find_if(boat.dds.begin(), boat.dds.end(), [](const auto& l) { return l.name == "shore"; });
  ASSERT_NE(shore, boat.dds.end());
  EXPECT_EQ(shore->participant.domain, c.dds.domain);
  const auto published = [&](const std::string& topic) {
    return std::any_of(shore->topics.begin(), shore->topics.end(), [&](const auto& t) { return t.name == topic; });
  };
  for (const std::string& topic :
       {c.vessels[0].water_quality, c.vessels[0].soundings, c.vessels[0].state, c.vessels[0].diagnostics})
    EXPECT_TRUE(published(topic)) << topic;
}

TEST_F(ShoreConfigTest, MistakesNameTheFileLineAndColumn) {
  const std::string file = (dir_.path() / "shore.yaml").string();
  EXPECT_EQ(error_of(std::string(kShore) + "retry: 3\n"),
            file +
                ":6:1: unknown key 'retry' (expected one of: database dds log station status_period_s "
                "vessels)");
  EXPECT_NE(error_of("dds: {peers: [127.0.0.1]}\nvessels: [{id: a}]\n").find("missing 'database'"), std::string::npos);
  EXPECT_NE(
      error_of(std::string(kShore) + "  - {id: boat-a}\n").find(":6:5: vessels[2]: vessel 'boat-a' is listed twice"),
      std::string::npos);
  EXPECT_NE(error_of(R"(database: {connection: x, schema: "a;drop"}
dds: {peers: [127.0.0.1]}
vessels: [{id: a}]
)")
                .find(":1:35: database.schema: must be a plain identifier"),
            std::string::npos);
}

}  // namespace
}  // namespace sf
