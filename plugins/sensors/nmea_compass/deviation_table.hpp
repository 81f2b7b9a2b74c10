#pragma once
// A compass swing's deviation card: corrections tabulated against heading,
// interpolated linearly around the circle (the segment after the last entry runs
// on to the first one + 360°).

#include <vector>

namespace sf {

/// `deg` wrapped into [0, 360).
double wrap_360_deg(double deg);

class DeviationTable {
 public:
  struct Entry {
    double magnetic_heading_deg;  ///< [0, 360)
    /// Added to the compass's heading to get the magnetic heading (east positive,
    /// the sign of HDG's deviation field, docs/compass.md §3.1).
    double correction_deg;
  };

  DeviationTable() = default;
  /// Headings must be distinct and in [0, 360) (the config reader checks this);
  /// the entries may come in any order.
  explicit DeviationTable(std::vector<Entry> entries);

  bool empty() const { return entries_.empty(); }
  const std::vector<Entry>& entries() const { return entries_; }

  /// The interpolated correction at `heading_deg` (any value; wrapped first). 0 when
  /// the table is empty, the one correction when it holds a single entry.
  double correction_deg(double heading_deg) const;

 private:
  std::vector<Entry> entries_;  ///< sorted by heading
};

}  // namespace sf
