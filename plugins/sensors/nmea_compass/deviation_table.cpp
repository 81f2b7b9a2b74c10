#include "deviation_table.hpp"

#include <algorithm>
#include <cmath>

namespace sf {

double wrap_360_deg(double deg) {
  double wrapped = std::fmod(deg, 360.0);
  if (wrapped < 0) wrapped += 360.0;
  // -1e-15 + 360 rounds to 360.0, which is outside [0, 360).
  return wrapped >= 360.0 ? 0.0 : wrapped;
}

DeviationTable::DeviationTable(std::vector<Entry> entries) : entries_(std::move(entries)) {
  std::sort(entries_.begin(), entries_.end(),
            [](const Entry& a, const Entry& b) { return a.magnetic_heading_deg < b.magnetic_heading_deg; });
}

double DeviationTable::correction_deg(double heading_deg) const {
  if (entries_.empty()) return 0.0;
  if (entries_.size() == 1) return entries_.front().correction_deg;
  const double x = wrap_360_deg(heading_deg);
  const auto upper = std::upper_bound(entries_.begin(), entries_.end(), x,
                                      [](double value, const Entry& e) { return value < e.magnetic_heading_deg; });
  Entry a, b;
  double x_unwrapped = x;
  if (upper == entries_.begin() || upper == entries_.end()) {
    // Before the first or after the last entry: the segment that crosses 360°.
    a = entries_.back();
    b = entries_.front();
    b.magnetic_heading_deg += 360.0;
    if (x < a.magnetic_heading_deg) x_unwrapped += 360.0;
  } else {
    a = *(upper - 1);
    b = *upper;
  }
  const double t = (x_unwrapped - a.magnetic_heading_deg) / (b.magnetic_heading_deg - a.magnetic_heading_deg);
  return a.correction_deg + t * (b.correction_deg - a.correction_deg);
}

}  // namespace sf
