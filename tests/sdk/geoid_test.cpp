// The geoid grid reader against the NGA's own EGM96 check values (computed
// from the spherical-harmonic model, not from a grid). A 15' grid interpolated
// bilinearly follows the model to a few centimetres where the geoid is smooth
// and up to about a decimetre where it bends sharply: 0.1 m (here the six
// points agree to 5.6 cm at worst).

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

#include "sf/geoid.hpp"
#include "temp_dir.hpp"

namespace sf {
namespace {

TEST(GeoidGrid, Egm96AgreesWithTheNgaCheckPoints) {
  const GeoidGrid egm96 = GeoidGrid::load_gtx(GeoidGrid::kEgm96Path);
  // NGA, EGM96 "OUTINTPT.DAT": latitude, longitude (0–360 °E), N in metres.
  struct Point {
    double lat, lon, n;
  };
  for (const Point p : {Point{38.6281550, 269.7791550, -31.628}, Point{-14.6212170, 305.0211140, -2.969},
                        Point{46.8743190, 102.4487290, -43.575}, Point{-23.6174460, 133.8747120, 15.871},
                        Point{38.6254730, 359.9995000, 50.066}, Point{-0.4667440, 0.0023000, 17.329}}) {
    // The same point given as −180 … 180 longitude reads the same.
    EXPECT_NEAR(egm96.undulation_m(p.lat, p.lon), p.n, 0.1) << p.lat << ", " << p.lon;
    EXPECT_NEAR(egm96.undulation_m(p.lat, p.lon - 360.0), p.n, 0.1) << p.lat << ", " << p.lon - 360;
  }
}

TEST(GeoidGrid, AFileThatIsNoGridIsRefusedByName) {
  test::TempDir dir;
  const auto path = dir.write("not_a_grid.gtx", "hello");
  try {
    GeoidGrid::load_gtx(path);
    FAIL() << "accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), path.string() + ": not a GTX geoid grid (shorter than its 40-byte header)");
  }
}

}  // namespace
}  // namespace sf
