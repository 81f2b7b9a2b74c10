#pragma once
/// @file
/// A geoid model: the height of the geoid (mean sea level) above the WGS-84
/// ellipsoid, for a GNSS receiver that reports heights above MSL without the
/// separation it used. Reads a grid in the GTX format (NOAA/PROJ: a
/// big-endian header of south-west latitude and longitude, their spacing in
/// degrees, rows and columns, then one float per node, row by row from the
/// south), such as Debian's proj-data EGM96 grid, and interpolates bilinearly.

#include <cstdint>
#include <filesystem>
#include <vector>

namespace sf {

class GeoidGrid {
 public:
  /// Debian's proj-data copy of EGM96 on a 15' grid.
  static constexpr const char* kEgm96Path = "/usr/share/proj/egm96_15.gtx";

  /// Throws std::runtime_error naming the file for one that cannot be read or
  /// is not a GTX grid.
  static GeoidGrid load_gtx(const std::filesystem::path& file);

  /// Geoid height above the ellipsoid (N, metres) at a latitude and longitude
  /// in degrees (any longitude; latitude clamped to the grid).
  double undulation_m(double lat_deg, double lon_deg) const;

 private:
  double south_deg_ = 0, west_deg_ = 0, step_lat_deg_ = 0, step_lon_deg_ = 0;
  std::int32_t rows_ = 0, columns_ = 0;
  bool wraps_ = false;  ///< the columns cover 360°: longitudes wrap around
  std::vector<float> heights_m_;
};

}  // namespace sf
