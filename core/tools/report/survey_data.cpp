#include "report/survey_data.hpp"

#include <cmath>
#include <optional>
#include <set>
#include <stdexcept>

#include <gdal_priv.h>
#include <ogrsf_frmts.h>

#include "sf/time.hpp"

namespace sf {

namespace {

// A point layer's own columns; every other real column is a value (a parameter).
const std::set<std::string> kFixedColumns{
    "time_utc",      "t_ns",         "sensor",       "seq",   "filter", "lat_deg", "lon_deg",    "height_m",
    "sigma_north_m", "sigma_east_m", "sigma_down_m", "h95_m", "v95_m",  "flags",   "flags_text", "iho_s44_order"};

// A point layer's features: times, positions, flags and every value column. A file
// another tool wrote (or a user edited) may lack columns: without a time the layer
// cannot be reported; without a position a sample has no fix; a missing flags or
// h95 column reads as 0. (GDAL does not check a field index of -1: it reads before
// the feature's fields.)
}  // namespace

void read_survey_points(const std::string& source, OGRLayer* layer, std::vector<SurveyData::Sample>& out,
                        std::vector<std::string>& columns) {
  OGRFeatureDefn* defn = layer->GetLayerDefn();
  std::vector<int> value_fields;
  for (int i = 0; i < defn->GetFieldCount(); ++i) {
    const std::string name = defn->GetFieldDefn(i)->GetNameRef();
    if (!kFixedColumns.count(name) && defn->GetFieldDefn(i)->GetType() == OFTReal) {
      columns.push_back(name);
      value_fields.push_back(i);
    }
  }
  const int t_field = defn->GetFieldIndex("t_ns"), flags_field = defn->GetFieldIndex("flags");
  const int lat_field = defn->GetFieldIndex("lat_deg"), lon_field = defn->GetFieldIndex("lon_deg");
  const int h95_field = defn->GetFieldIndex("h95_m"), iho_field = defn->GetFieldIndex("iho_s44_order");
  if (t_field < 0) throw std::runtime_error(source + ": layer '" + layer->GetName() + "' has no 't_ns' column");
  auto is_set = [](OGRFeature& f, int field) { return field >= 0 && f.IsFieldSetAndNotNull(field); };
  layer->ResetReading();
  for (auto& f : *layer) {
    SurveyData::Sample s;
    s.t_s = ns_to_seconds(f->GetFieldAsInteger64(t_field));
    if (is_set(*f, flags_field)) s.flags = static_cast<std::uint32_t>(f->GetFieldAsInteger(flags_field));
    // NaN or infinity in a column is no value; a position off the globe is no fix.
    const auto finite = [&](int field) -> std::optional<double> {
      if (!is_set(*f, field)) return std::nullopt;
      const double v = f->GetFieldAsDouble(field);
      return std::isfinite(v) ? std::optional<double>(v) : std::nullopt;
    };
    const auto lat = finite(lat_field), lon = finite(lon_field);
    s.has_fix = lat && lon && std::abs(*lat) <= 90.0 && std::abs(*lon) <= 180.0;
    if (s.has_fix) {
      s.lat_deg = *lat;
      s.lon_deg = *lon;
      s.h95_m = finite(h95_field).value_or(0.0);
      if (is_set(*f, iho_field)) s.iho_s44_order = f->GetFieldAsString(iho_field);
    }
    for (std::size_t k = 0; k < value_fields.size(); ++k)
      if (const auto v = finite(value_fields[k])) s.values[columns[k]] = *v;
    out.push_back(std::move(s));
  }
}

SurveyData read_survey(const std::filesystem::path& gpkg) {
  GDALAllRegister();
  std::unique_ptr<GDALDataset> ds(static_cast<GDALDataset*>(
      GDALOpenEx(gpkg.c_str(), GDAL_OF_VECTOR | GDAL_OF_READONLY, nullptr, nullptr, nullptr)));
  if (!ds) throw std::runtime_error(gpkg.string() + ": cannot open: " + CPLGetLastErrorMsg());
  OGRLayer* samples = ds->GetLayerByName("samples");
  if (!samples) throw std::runtime_error(gpkg.string() + ": no 'samples' layer (not a seafuse survey?)");
  SurveyData data;
  read_survey_points(gpkg.string(), samples, data.samples, data.parameters);
  if (OGRLayer* soundings = ds->GetLayerByName("soundings"))
    read_survey_points(gpkg.string(), soundings, data.soundings, data.sounding_columns);
  if (OGRLayer* track = ds->GetLayerByName("track")) {
    track->ResetReading();
    for (auto& f : *track) {
      const OGRGeometry* g = f->GetGeometryRef();
      if (!g || wkbFlatten(g->getGeometryType()) != wkbLineString) continue;
      const auto* line = g->toLineString();
      std::vector<std::pair<double, double>> segment;
      for (int i = 0; i < line->getNumPoints(); ++i) segment.emplace_back(line->getX(i), line->getY(i));
      data.track.push_back(std::move(segment));
    }
  }
  return data;
}

}  // namespace sf
