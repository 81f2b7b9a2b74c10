// libFuzzer target: `seafuse report` on a survey GeoPackage it did not write
// (read_survey() then write_report()). Random bytes would only exercise SQLite's
// file check, so the input describes a GeoPackage that GDAL then writes: which of
// the columns a seafuse survey has are there (a user's edited or another tool's
// file lacks some), extra parameter columns, and each sample's time, flags,
// position, uncertainty and values, drawn from a palette that holds NaN, ±inf,
// out-of-range and null as well as ordinary numbers, plus track segments the same
// way. The report must either be written or refuse the file with a
// std::runtime_error naming it; anything else (a crash, a sanitizer report,
// another exception) fails. And what is read must be what was written: no sample
// has a fix unless its layer has both position columns (GDAL itself does not
// check a missing column's index of -1, and is not instrumented here).

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <span>
#include <stdexcept>
#include <string>

#include <gdal_priv.h>
#include <ogrsf_frmts.h>
#include <unistd.h>

#include "fuzz_harness.hpp"
#include "report/survey_data.hpp"
#include "report/survey_report.hpp"

namespace {

using sf::fuzz::require;

/// Reads the input a byte at a time; zeros once it runs out.
class Bytes {
 public:
  explicit Bytes(std::span<const std::uint8_t> data) : data_(data) {}
  std::uint8_t next() { return at_ < data_.size() ? data_[at_++] : 0; }
  bool empty() const { return at_ >= data_.size(); }

 private:
  std::span<const std::uint8_t> data_;
  std::size_t at_ = 0;
};

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

/// A value for a column: ordinary ones scaled by `scale` around `centre`, or a hostile one.
double value(Bytes& in, double centre, double scale) {
  static constexpr std::array<double, 8> kHostile{kNaN, kInf, -kInf, 1e308, -1e308, 0.0, -0.0, 4e-320};
  const std::uint8_t b = in.next();
  if (b >= 0xf8) return kHostile[b & 7];
  return centre + scale * (static_cast<double>(b) - 124.0) / 124.0;
}

void add_feature(OGRLayer& layer, OGRFeature& feature) {
  if (layer.CreateFeature(&feature) != OGRERR_NONE) {
    // a row GDAL refuses is one row fewer: the report reads what the file holds
  }
}

constexpr std::array<const char*, 5> kParameters{"temperature_degC", "ph", "do_concentration_mg_per_L", "depth_m",
                                                 "odd name with spaces"};

/// The samples (or soundings) layer: the columns chosen by two bytes, then the rows.
/// Returns whether it has both position columns.
bool add_points(GDALDataset& ds, const char* name, Bytes& in) {
  OGRSpatialReference wgs84;
  wgs84.importFromEPSG(4326);
  OGRLayer* layer = ds.CreateLayer(name, &wgs84, wkbPoint, nullptr);
  if (layer == nullptr) return false;
  const std::uint8_t fixed = in.next(), extra = in.next();
  struct Column {
    const char* name;
    OGRFieldType type;
    bool present;
  };
  const std::array<Column, 5> columns{{{"t_ns", OFTInteger64, (fixed & 1) != 0},
                                       {"flags", OFTInteger, (fixed & 2) != 0},
                                       {"lat_deg", OFTReal, (fixed & 4) != 0},
                                       {"lon_deg", OFTReal, (fixed & 8) != 0},
                                       {"h95_m", OFTReal, (fixed & 16) != 0}}};
  for (const Column& c : columns) {
    OGRFieldDefn field(c.name, c.type);
    if (c.present) layer->CreateField(&field);
  }
  for (std::size_t k = 0; k < kParameters.size(); ++k) {
    OGRFieldDefn field(kParameters[k], (extra >> 5) == k ? OFTString : OFTReal);
    if ((extra >> k) & 1) layer->CreateField(&field);
  }
  const int rows = in.next() % 40;
  std::int64_t t_ns = 1'781'514'000'000'000'000;
  for (int r = 0; r < rows && !in.empty(); ++r) {
    OGRFeature feature(layer->GetLayerDefn());
    const std::uint8_t step = in.next();
    t_ns = step >= 0xf0 ? static_cast<std::int64_t>(in.next()) << 56 : t_ns + step * 1'000'000'000LL;
    const std::uint8_t nulls = in.next();
    if (columns[0].present) feature.SetField("t_ns", static_cast<GIntBig>(t_ns));
    if (columns[1].present) feature.SetField("flags", static_cast<int>(in.next()) << (in.next() % 24));
    const double lat = value(in, 45.0, 60.0), lon = value(in, 0.0, 200.0), h95 = value(in, 2.0, 5.0);
    if (columns[2].present && !(nulls & 1)) feature.SetField("lat_deg", lat);
    if (columns[3].present && !(nulls & 2)) feature.SetField("lon_deg", lon);
    if (columns[4].present && !(nulls & 4)) feature.SetField("h95_m", h95);
    for (std::size_t k = 0; k < kParameters.size(); ++k)
      if (((extra >> k) & 1) && !((nulls >> 3) & (1u << (k % 5))))
        feature.SetField(kParameters[k], value(in, 10.0, 30.0));
    if (!(nulls & 0x80)) {
      OGRPoint point(lon, lat);
      feature.SetGeometry(&point);
    }
    add_feature(*layer, feature);
  }
  return columns[2].present && columns[3].present;
}

void add_track(GDALDataset& ds, Bytes& in) {
  OGRSpatialReference wgs84;
  wgs84.importFromEPSG(4326);
  OGRLayer* layer = ds.CreateLayer("track", &wgs84, wkbLineString, nullptr);
  if (layer == nullptr) return;
  const int segments = in.next() % 4;
  for (int s = 0; s < segments; ++s) {
    OGRFeature feature(layer->GetLayerDefn());
    OGRLineString line;
    const int points = in.next() % 20;
    for (int p = 0; p < points; ++p) line.addPoint(value(in, 0.0, 200.0), value(in, 45.0, 60.0));
    feature.SetGeometry(&line);
    add_feature(*layer, feature);
  }
}

/// A GeoPackage as the input describes it; the layers chosen by the first byte.
/// Returns whether its samples layer has both position columns.
bool write_geopackage(const std::filesystem::path& file, Bytes& in) {
  GDALDriver* driver = GetGDALDriverManager()->GetDriverByName("GPKG");
  require(driver != nullptr, "GDAL has no GPKG driver");
  std::filesystem::remove(file);
  std::unique_ptr<GDALDataset> ds(driver->Create(file.c_str(), 0, 0, 0, GDT_Unknown, nullptr));
  require(ds != nullptr, "cannot create " + file.string());
  const std::uint8_t layers = in.next();
  const bool has_positions = (layers & 1) && add_points(*ds, "samples", in);
  if (layers & 2) add_points(*ds, "soundings", in);
  if (layers & 4) add_track(*ds, in);
  return has_positions;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const bool registered = [] {
    GDALAllRegister();
    CPLSetErrorHandler(CPLQuietErrorHandler);  // GDAL's warnings about odd values are not failures
    return true;
  }();
  (void)registered;
  // A real file: the report opens it again by name. One folder per process (libFuzzer
  // -fork and ctest may run several).
  static const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("seafuse-fuzz-report-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir / "report");
  const auto file = dir / "survey.gpkg";
  Bytes in({data, size});
  const bool has_positions = write_geopackage(file, in);
  try {
    const sf::SurveyData survey = sf::read_survey(file);
    for (const auto& s : survey.samples)
      require(has_positions || !s.has_fix, "a sample with a fix from a layer without lat_deg and lon_deg");
    sf::write_report({.survey = file, .output_dir = dir / "report", .title = "fuzz"});
  } catch (const std::runtime_error& e) {
    require(std::string(e.what()).find(file.string()) != std::string::npos,
            std::string("an error that does not name the file: ") + e.what());
  }
  return 0;
}
