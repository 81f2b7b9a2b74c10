// The report's survey lines: found from the records' own positions and times,
// cut at turns, stops and gaps, each with the share of its records within
// each IHO S-44 order.

#include <gtest/gtest.h>

#include <cmath>

#include "report/survey_lines.hpp"
#include "sf/geodesy.hpp"

namespace sf {
namespace {

// A boat surveying at 2 m/s with a 1 Hz sonde: positions from metres north and
// east of a start point on Lake Geneva.
struct Track {
  double t_s = 1781514000, north_m = 0, east_m = 0;
  std::vector<SurveyData::Sample> records;

  void add(const std::string& order) {
    SurveyData::Sample s;
    s.t_s = t_s;
    s.lat_deg = 46.49 + rad_to_deg(north_m / wgs84::meridian_radius_m(deg_to_rad(46.49)));
    s.lon_deg =
        6.62 + rad_to_deg(east_m / (wgs84::prime_vertical_radius_m(deg_to_rad(46.49)) * std::cos(deg_to_rad(46.49))));
    s.has_fix = true;
    s.iho_s44_order = order;
    records.push_back(s);
  }
  // `seconds` of records on a course (degrees true) at `speed`.
  void run(double seconds, double course_deg, double speed, const std::string& order) {
    for (int i = 0; i < seconds; ++i) {
      add(order);
      t_s += 1;
      north_m += speed * std::cos(deg_to_rad(course_deg));
      east_m += speed * std::sin(deg_to_rad(course_deg));
    }
  }
  // A half turn to starboard over `seconds`, from `course_deg`.
  void turn(double seconds, double course_deg) {
    for (int i = 0; i < seconds; ++i) run(1, course_deg + 180.0 * (i + 0.5) / seconds, 2.0, "special");
  }
};

TEST(SurveyLines, TurnsStopsAndShortRunsSeparateTheLines) {
  // Given a line north for two minutes (every record exclusive), a 20 s turn,
  // a line south for two minutes (its first half exclusive, its second 1a/1b),
  // a 30 s stop and 40 s north again,
  Track t;
  t.run(120, 0, 2.0, "exclusive");
  t.turn(20, 0);
  t.run(60, 180, 2.0, "exclusive");
  t.run(60, 180, 2.0, "1a/1b");
  t.run(30, 180, 0.0, "exclusive");
  t.run(40, 0, 2.0, "exclusive");
  const SurveyLines found = survey_lines(t.records);
  // then there are two lines: the 40 s run is too short to be one.
  ASSERT_EQ(found.lines.size(), 2u);
  const SurveyLine &north = found.lines[0], &south = found.lines[1];
  // Each on its course. A line takes in the first and last records of a turn
  // while their course (the chord over ±5 s) is still within 20° of the
  // line's: the turn swings 9° a second, so a few at each end, and likewise
  // the first records of the stop, whose chord still reaches back 5 s.
  EXPECT_NEAR(north.course_deg, 0.0, 1.0);
  EXPECT_NEAR(south.course_deg, 180.0, 1.0);
  EXPECT_GE(north.records, 120u - 5u);
  EXPECT_LE(north.records, 120u + 5u);
  EXPECT_GE(south.records, 120u - 5u);
  EXPECT_LE(south.records, 120u + 10u);
  // Records 2 m apart, along a chord of the turn at its ends.
  EXPECT_NEAR(north.length_m, 2.0 * (north.records - 1), 0.01 * north.length_m);
  // Their shares of each order are their own records': the turn's (special)
  // at the ends, the rest the line's.
  EXPECT_GE(north.by_order[0], 120u - 5u);
  EXPECT_EQ(north.by_order[0] + north.by_order[1], north.records);
  EXPECT_EQ(south.by_order[2], 60u);  // the second half of the southbound run, all of it
  EXPECT_GE(south.by_order[0], 60u - 5u);
  EXPECT_EQ(south.by_order[0] + south.by_order[1] + south.by_order[2], south.records);
  // Every record is on a line or counted outside them.
  EXPECT_EQ(north.records + south.records + found.outside, t.records.size());
  // The report's table has a row per line.
  const std::string md = survey_lines_summary(found, "samples");
  EXPECT_NE(md.find("| 1 | 2026-06-15T"), std::string::npos) << md;
  EXPECT_NE(md.find("| 2 | "), std::string::npos) << md;
  EXPECT_EQ(md.find("| 3 | "), std::string::npos) << md;
}

TEST(SurveyLines, AGapInTheRecordsEndsALine) {
  // Given two minutes north, 30 s without records (the sonde out of the
  // water), two minutes north again: two lines, not one.
  Track t;
  t.run(120, 0, 2.0, "exclusive");
  t.t_s += 30;
  t.north_m += 60;
  t.run(120, 0, 2.0, "special");
  const SurveyLines found = survey_lines(t.records);
  ASSERT_EQ(found.lines.size(), 2u);
  EXPECT_EQ(found.lines[0].by_order[0], found.lines[0].records);
  EXPECT_EQ(found.lines[1].by_order[1], found.lines[1].records);
}

}  // namespace
}  // namespace sf
