#include "sf/geoid.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <fstream>
#include <stdexcept>

namespace sf {

namespace {

// GTX is big-endian throughout.
template <class T>
T big_endian(const unsigned char* p) {
  unsigned char b[sizeof(T)];
  std::memcpy(b, p, sizeof(T));
  if constexpr (std::endian::native == std::endian::little) std::reverse(b, b + sizeof(T));
  T v;
  std::memcpy(&v, b, sizeof(T));
  return v;
}

}  // namespace

GeoidGrid GeoidGrid::load_gtx(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error(file.string() + ": cannot open the geoid grid");
  const std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  constexpr std::size_t kHeader = 40;
  const auto fail = [&](const std::string& why) {
    throw std::runtime_error(file.string() + ": not a GTX geoid grid (" + why + ")");
  };
  if (bytes.size() < kHeader) fail("shorter than its 40-byte header");
  GeoidGrid g;
  g.south_deg_ = big_endian<double>(&bytes[0]);
  g.west_deg_ = big_endian<double>(&bytes[8]);
  g.step_lat_deg_ = big_endian<double>(&bytes[16]);
  g.step_lon_deg_ = big_endian<double>(&bytes[24]);
  g.rows_ = big_endian<std::int32_t>(&bytes[32]);
  g.columns_ = big_endian<std::int32_t>(&bytes[36]);
  if (!(g.step_lat_deg_ > 0 && g.step_lon_deg_ > 0) || g.rows_ < 2 || g.columns_ < 2 || g.rows_ > 100000 ||
      g.columns_ > 100000 || std::abs(g.south_deg_) > 90)
    fail("implausible header");
  const std::size_t nodes = static_cast<std::size_t>(g.rows_) * static_cast<std::size_t>(g.columns_);
  if (bytes.size() != kHeader + 4 * nodes) fail("its size does not match its rows and columns");
  g.heights_m_.resize(nodes);
  for (std::size_t i = 0; i < nodes; ++i) g.heights_m_[i] = big_endian<float>(&bytes[kHeader + 4 * i]);
  // Columns spanning exactly 360° wrap (EGM96's: −180 … 179.75 in 0.25° steps).
  g.wraps_ = std::abs(g.columns_ * g.step_lon_deg_ - 360.0) < 1e-6;
  return g;
}

double GeoidGrid::undulation_m(double lat_deg, double lon_deg) const {
  const double y = std::clamp((lat_deg - south_deg_) / step_lat_deg_, 0.0, rows_ - 1.0);
  double x = (lon_deg - west_deg_) / step_lon_deg_;
  int c = 0, c1 = 1;
  if (wraps_) {  // the last column's east neighbour is the first
    x = std::fmod(std::fmod(x, static_cast<double>(columns_)) + columns_, static_cast<double>(columns_));
    c = std::min(static_cast<int>(x), columns_ - 1);
    c1 = (c + 1) % columns_;
  } else {
    x = std::clamp(x, 0.0, columns_ - 1.0);
    c = std::min(static_cast<int>(x), columns_ - 2);
    c1 = c + 1;
  }
  const int r = std::min(static_cast<int>(y), rows_ - 2);
  const double fy = y - r, fx = x - c;
  const auto at = [&](int row, int col) {
    return static_cast<double>(
        heights_m_[static_cast<std::size_t>(row) * static_cast<std::size_t>(columns_) + static_cast<std::size_t>(col)]);
  };
  return (1 - fy) * ((1 - fx) * at(r, c) + fx * at(r, c1)) + fy * ((1 - fx) * at(r + 1, c) + fx * at(r + 1, c1));
}

}  // namespace sf
