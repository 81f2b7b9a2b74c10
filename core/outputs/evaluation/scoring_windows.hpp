#pragma once
// The spans `seafuse evaluate` scores: --window t0:t1 and the GPS outages of
// --outages N:S.

#include <string>
#include <vector>

#include "evaluation/truth_evaluator.hpp"

namespace sf {

/// "t0:t1", seconds from `start_ns` (the dataset's first measurement); either
/// side may be empty (open). Throws std::invalid_argument saying what is wrong.
TimeSpan parse_window(const std::string& text, TimeNs start_ns);

struct OutagePlan {
  int count = 0;
  double seconds = 0;
};

/// "N:S": N outages of S seconds. Throws std::invalid_argument.
OutagePlan parse_outages(const std::string& text);

/// N outages of S seconds inside `span`, with equal stretches of GPS before,
/// between and after them (the filter needs fixes to align before the first
/// and to recover between two). Throws std::invalid_argument when they do not
/// fit (N·S ≥ the span).
std::vector<TimeSpan> spread_outages(const OutagePlan& plan, TimeSpan span);

}  // namespace sf
