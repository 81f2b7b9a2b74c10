#pragma once
// The survey's lines, found from its records: runs of records on a steady
// course, cut at turns, stops and gaps. For each, the share of its records
// within each IHO S-44 horizontal order, as a hydrographer reads a survey's
// quality line by line.

#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "report/survey_data.hpp"

namespace sf {

struct LineOptions {
  double course_window_s = 5;        ///< a record's course: from the record this long before it to this long after
  double min_baseline_m = 5;         ///< shorter (stopped, drifting): no course, and no line through it
  double course_tolerance_deg = 20;  ///< off the line's mean course by more: the line ends (a turn)
  double max_gap_s = 10;             ///< records further apart: the line ends
  double min_duration_s = 60;        ///< shorter runs are turns and manoeuvres, not lines
};

/// The orders in the order the report lists them.
inline constexpr std::array<const char*, 5> kIhoOrderNames = {"exclusive", "special", "1a/1b", "2", "none"};

struct SurveyLine {
  double start_s = 0, end_s = 0;  ///< seconds since the UTC epoch
  double course_deg = 0;          ///< mean course over ground, true, [0, 360)
  double length_m = 0;            ///< along the records
  std::size_t records = 0;
  std::array<std::size_t, kIhoOrderNames.size()> by_order{};  ///< records within each order, kIhoOrderNames'
};

struct SurveyLines {
  std::vector<SurveyLine> lines;
  std::size_t outside = 0;  ///< placed records in turns, stops and short runs
};

/// Lines of the records that have a fix and an IHO order, in time order.
SurveyLines survey_lines(const std::vector<SurveyData::Sample>& records, const LineOptions& options = {});

/// The report's section: a table of the lines; empty when there is none.
std::string survey_lines_summary(const SurveyLines& lines, const char* what);

}  // namespace sf
