#include "survey/survey_database.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <mutex>
#include <stdexcept>

#include <gdal_priv.h>
#include <gdal_utils.h>
#include <ogrsf_frmts.h>
#include <spdlog/spdlog.h>

#include "sf/iho_s44.hpp"

namespace sf {

namespace {

void register_drivers() {
  static std::once_flag once;
  std::call_once(once, [] {
    GDALAllRegister();
    // GDAL prints its errors on stderr; ours name the file and carry GDAL's
    // message (CPLGetLastErrorMsg), so GDAL's own go to the debug log.
    CPLSetErrorHandler(
        [](CPLErr, CPLErrorNum number, const char* message) { spdlog::debug("GDAL error {}: {}", number, message); });
  });
}

[[noreturn]] void fail(const std::filesystem::path& file, const std::string& what) {
  throw std::runtime_error(file.string() + ": " + what + ": " + CPLGetLastErrorMsg());
}

// Fixed columns of the samples layer, in order.
struct Column {
  const char* name;
  OGRFieldType type;
};
constexpr Column kSampleColumns[] = {
    {"time_utc", OFTString},    {"t_ns", OFTInteger64},       {"sensor", OFTString},     {"seq", OFTInteger64},
    {"filter", OFTString},      {"lat_deg", OFTReal},         {"lon_deg", OFTReal},      {"height_m", OFTReal},
    {"sigma_north_m", OFTReal}, {"sigma_east_m", OFTReal},    {"sigma_down_m", OFTReal}, {"h95_m", OFTReal},
    {"v95_m", OFTReal},         {"iho_s44_order", OFTString}, {"flags", OFTInteger},     {"flags_text", OFTString},
};

}  // namespace

std::string SurveyDatabase::column_name(const WaterQualityParameter& p) {
  // A unit becomes a safe suffix: "%" → "pct", "mg/L" → "mg_per_L", "uS/cm" → "uS_per_cm".
  std::string unit;
  for (const char c : p.unit) {
    if (c == '%')
      unit += "pct";
    else if (c == '/')
      unit += "_per_";
    else
      unit += c;
  }
  std::string name = p.name + (unit.empty() ? "" : "_" + unit);
  std::string out;
  for (char c : name) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_') c = '_';
    if (c == '_' && !out.empty() && out.back() == '_') continue;
    out += c;
  }
  return out;
}

SurveyDatabase::SurveyDatabase(const std::filesystem::path& file, bool overwrite, TrackLayerOptions track)
    : file_(file), track_filter_(std::move(track.filter)) {
  register_drivers();
  if (file.has_parent_path()) std::filesystem::create_directories(file.parent_path());
  if (overwrite) std::filesystem::remove(file);
  if (std::filesystem::exists(file)) {
    dataset_ =
        static_cast<GDALDataset*>(GDALOpenEx(file.c_str(), GDAL_OF_VECTOR | GDAL_OF_UPDATE, nullptr, nullptr, nullptr));
    if (!dataset_) fail(file, "cannot open the survey database to append");
  } else {
    GDALDriver* driver = GetGDALDriverManager()->GetDriverByName("GPKG");
    if (!driver) throw std::runtime_error("GDAL has no GPKG driver");
    dataset_ = driver->Create(file.c_str(), 0, 0, 0, GDT_Unknown, nullptr);
    if (!dataset_) fail(file, "cannot create the survey database");
  }
  // SQLite caches up to 2 MiB of pages per connection by default, filled as the file
  // grows: over a survey's first hour and more that is the runtime's heap growing by
  // ~1.5 MiB/h (measured by the soak). Appending touches few pages; 256 KiB is plenty.
  if (OGRLayer* result = dataset_->ExecuteSQL("PRAGMA cache_size = -256", nullptr, nullptr))
    dataset_->ReleaseResultSet(result);
  point_layer(SurveyRecord::water_quality);  // always there, for QGIS and the exports
  if (track.replace) {
    for (int i = 0; i < dataset_->GetLayerCount(); ++i)
      if (track.layer == dataset_->GetLayer(i)->GetName() && dataset_->DeleteLayer(i) != OGRERR_NONE)
        fail(file, "cannot replace layer " + track.layer);
  }
  track_layer_ = layer(track.layer.c_str(), wkbLineString);
  if (dataset_->StartTransaction() != OGRERR_NONE) fail(file, "cannot start a transaction");
  in_transaction_ = true;
}

OGRLayer* SurveyDatabase::layer(const char* name, int geometry_type) {
  if (OGRLayer* existing = dataset_->GetLayerByName(name)) return existing;
  OGRSpatialReference wgs84;
  wgs84.importFromEPSG(4326);
  wgs84.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);  // x = longitude
  OGRLayer* l = dataset_->CreateLayer(name, &wgs84, static_cast<OGRwkbGeometryType>(geometry_type), nullptr);
  if (!l) fail(file_, std::string("cannot create layer ") + name);
  if (geometry_type == wkbPoint) {
    for (const Column& c : kSampleColumns) {
      OGRFieldDefn field(c.name, c.type);
      if (l->CreateField(&field) != OGRERR_NONE) fail(file_, std::string("cannot create field ") + c.name);
    }
  } else {
    for (const char* f : {"time_start_utc", "time_end_utc", "filter"}) {
      OGRFieldDefn field(f, OFTString);
      l->CreateField(&field);
    }
  }
  return l;
}

SurveyDatabase::PointLayer& SurveyDatabase::point_layer(SurveyRecord record) {
  PointLayer& p = points_.at(static_cast<std::size_t>(record));
  if (p.layer) return p;
  p.layer = layer(std::string(layer_name(record)).c_str(), wkbPoint);
  // Columns already present (appending to an existing survey).
  OGRFeatureDefn* defn = p.layer->GetLayerDefn();
  for (int i = 0; i < defn->GetFieldCount(); ++i) p.fields[defn->GetFieldDefn(i)->GetNameRef()] = i;
  return p;
}

int SurveyDatabase::parameter_field(PointLayer& layer, const WaterQualityParameter& p) {
  const std::string name = column_name(p);
  if (auto it = layer.fields.find(name); it != layer.fields.end()) return it->second;
  OGRFieldDefn field(name.c_str(), OFTReal);
  if (layer.layer->CreateField(&field) != OGRERR_NONE) fail(file_, "cannot add column " + name);
  const int index = layer.layer->GetLayerDefn()->GetFieldIndex(name.c_str());
  layer.fields[name] = index;
  return index;
}

void SurveyDatabase::add_sample(const GeoreferencedSample& s) {
  PointLayer& layer = point_layer(s.record);
  std::vector<std::pair<int, double>> values;
  for (const auto& p : s.parameters) values.emplace_back(parameter_field(layer, p), p.value);
  OGRFeature* f = OGRFeature::CreateFeature(layer.layer->GetLayerDefn());
  f->SetField("time_utc", format_iso8601(s.t_ns).c_str());
  f->SetField("t_ns", static_cast<GIntBig>(s.t_ns));
  f->SetField("sensor", s.sensor.c_str());
  f->SetField("seq", static_cast<GIntBig>(s.seq));
  f->SetField("filter", s.filter.c_str());
  f->SetField("flags", static_cast<int>(s.flags));
  f->SetField("flags_text", sample_flags_text(s.flags).c_str());
  if (!std::isnan(s.lat_deg)) {
    f->SetField("lat_deg", s.lat_deg);
    f->SetField("lon_deg", s.lon_deg);
    f->SetField("height_m", s.height_m);
    f->SetField("sigma_north_m", s.sigma_north_m);
    f->SetField("sigma_east_m", s.sigma_east_m);
    f->SetField("sigma_down_m", s.sigma_down_m);
    f->SetField("h95_m", s.h95_m);
    f->SetField("v95_m", s.v95_m);
    f->SetField("iho_s44_order", std::string(iho_s44_name(iho_s44_order_of(s))).c_str());
    OGRPoint point(s.lon_deg, s.lat_deg);
    f->SetGeometry(&point);
  }  // no fix: the sample is kept, with no geometry and null position fields
  for (const auto& [index, value] : values) f->SetField(index, value);
  const OGRErr err = layer.layer->CreateFeature(f);
  OGRFeature::DestroyFeature(f);
  if (err != OGRERR_NONE) fail(file_, "cannot write a sample");
  ++layer.written;
}

void SurveyDatabase::add_track_point(TimeNs t_ns, double lat_deg, double lon_deg) {
  segment_.push_back({t_ns, lat_deg, lon_deg});
}

void SurveyDatabase::commit() {
  if (segment_.size() >= 2) {
    OGRLineString line;
    for (const auto& p : segment_) line.addPoint(p.lon, p.lat);
    OGRFeature* f = OGRFeature::CreateFeature(track_layer_->GetLayerDefn());
    f->SetField("time_start_utc", format_iso8601(segment_.front().t_ns).c_str());
    f->SetField("time_end_utc", format_iso8601(segment_.back().t_ns).c_str());
    if (!track_filter_.empty()) f->SetField("filter", track_filter_.c_str());
    f->SetGeometry(&line);
    const OGRErr err = track_layer_->CreateFeature(f);
    OGRFeature::DestroyFeature(f);
    if (err != OGRERR_NONE) fail(file_, "cannot write the track");
    // The next segment starts where this one ended, so the track is continuous.
    segment_.erase(segment_.begin(), segment_.end() - 1);
  }
  if (in_transaction_ && dataset_->CommitTransaction() != OGRERR_NONE) fail(file_, "commit failed");
  in_transaction_ = dataset_->StartTransaction() == OGRERR_NONE;
}

void SurveyDatabase::rollback() {
  segment_.clear();
  if (in_transaction_) dataset_->RollbackTransaction();
  in_transaction_ = dataset_->StartTransaction() == OGRERR_NONE;
}

std::vector<SurveyRow> SurveyDatabase::rows(SurveyRecord record) {
  PointLayer& p = point_layer(record);
  std::vector<SurveyRow> out;
  p.layer->ResetReading();
  while (OGRFeature* f = p.layer->GetNextFeature()) {
    SurveyRow row{f->GetFID(), f->GetFieldAsInteger64("t_ns"), f->GetFieldAsString("sensor")};
    for (auto [name, value] :
         {std::pair{"depth_m", &row.depth_m}, std::pair{"depth_below_transducer_m", &row.depth_below_transducer_m},
          std::pair{"sounder_sigma_m", &row.sounder_sigma_m}, std::pair{"draft_m", &row.draft_m}})
      if (const int i = f->GetFieldIndex(name); i >= 0 && f->IsFieldSetAndNotNull(i)) *value = f->GetFieldAsDouble(i);
    out.push_back(std::move(row));
    OGRFeature::DestroyFeature(f);
  }
  std::stable_sort(out.begin(), out.end(), [](const SurveyRow& a, const SurveyRow& b) { return a.t_ns < b.t_ns; });
  return out;
}

void SurveyDatabase::set_second_placement(SurveyRecord record, std::int64_t fid, const GeoreferencedSample& s,
                                          const std::string& prefix) {
  PointLayer& p = point_layer(record);
  const auto field = [&](const char* name, OGRFieldType type) {
    const std::string full = prefix + name;
    if (auto it = p.fields.find(full); it != p.fields.end()) return it->second;
    OGRFieldDefn defn(full.c_str(), type);
    if (p.layer->CreateField(&defn) != OGRERR_NONE) fail(file_, "cannot add column " + full);
    return p.fields[full] = p.layer->GetLayerDefn()->GetFieldIndex(full.c_str());
  };
  // Every column first: a feature read before its layer gained a column does
  // not know of it.
  const int filter_field = field("filter", OFTString), flags_field = field("flags", OFTInteger);
  const int position_fields[] = {field("lat_deg", OFTReal),      field("lon_deg", OFTReal),
                                 field("height_m", OFTReal),     field("sigma_north_m", OFTReal),
                                 field("sigma_east_m", OFTReal), field("sigma_down_m", OFTReal),
                                 field("h95_m", OFTReal),        field("v95_m", OFTReal)};
  const int order = field("iho_s44_order", OFTString);
  OGRFeature* f = p.layer->GetFeature(fid);
  if (!f) fail(file_, "no record " + std::to_string(fid) + " in layer " + std::string(layer_name(record)));
  f->SetField(filter_field, s.filter.c_str());
  f->SetField(flags_field, static_cast<int>(s.flags));
  if (!std::isnan(s.lat_deg)) {
    const double values[] = {s.lat_deg,      s.lon_deg,      s.height_m, s.sigma_north_m,
                             s.sigma_east_m, s.sigma_down_m, s.h95_m,    s.v95_m};
    for (std::size_t i = 0; i < std::size(values); ++i) f->SetField(position_fields[i], values[i]);
    f->SetField(order, std::string(iho_s44_name(iho_s44_order_of(s))).c_str());
  }
  const OGRErr err = p.layer->SetFeature(f);
  OGRFeature::DestroyFeature(f);
  if (err != OGRERR_NONE) fail(file_, "cannot update record " + std::to_string(fid));
}

void SurveyDatabase::export_to(const std::filesystem::path& geojson, const std::filesystem::path& csv) {
  commit();
  for (const auto& [target, format] : {std::pair{geojson, "GeoJSON"}, std::pair{csv, "CSV"}}) {
    if (target.empty()) continue;
    if (target.has_parent_path()) std::filesystem::create_directories(target.parent_path());
    std::filesystem::remove(target);
    std::vector<const char*> args{"-f", format, "samples"};
    if (std::string(format) == "CSV") {
      args.insert(args.end() - 1, {"-lco", "GEOMETRY=AS_XY"});
    }
    std::vector<char*> argv;
    for (const char* a : args) argv.push_back(const_cast<char*>(a));
    argv.push_back(nullptr);
    GDALVectorTranslateOptions* options = GDALVectorTranslateOptionsNew(argv.data(), nullptr);
    GDALDatasetH source = dataset_;
    int error = 0;
    GDALDatasetH out = GDALVectorTranslate(target.c_str(), nullptr, 1, &source, options, &error);
    GDALVectorTranslateOptionsFree(options);
    if (!out || error) fail(target, std::string("cannot export to ") + format);
    GDALClose(out);
  }
}

SurveyDatabase::~SurveyDatabase() {
  if (!dataset_) return;
  try {
    commit();
  } catch (...) {
    // A failing commit at shutdown is reported by the last commit() the owner made.
  }
  if (in_transaction_) dataset_->CommitTransaction();
  GDALClose(dataset_);
}

}  // namespace sf
