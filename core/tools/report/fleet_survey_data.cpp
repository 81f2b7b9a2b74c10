#include "report/fleet_survey_data.hpp"

#include <memory>
#include <stdexcept>

#include <fmt/format.h>
#include <gdal_priv.h>
#include <ogrsf_frmts.h>

namespace sf {

namespace {

constexpr std::int64_t kTrackGapNs = 30'000'000'000;

/// A literal for SQL: the vessel id and schema are checked names (letters,
/// digits, '_', '-'), so quoting cannot be escaped; any quote is doubled anyway.
std::string sql_literal(const std::string& s) {
  std::string out = "'";
  for (const char c : s) out += (c == '\'') ? std::string("''") : std::string(1, c);
  return out + "'";
}

struct ResultSet {
  GDALDataset* ds;
  OGRLayer* layer;
  ~ResultSet() {
    if (layer) ds->ReleaseResultSet(layer);
  }
};

/// GDAL's messages silenced for a scope.
struct QuietGdal {
  QuietGdal() { CPLPushErrorHandler(CPLQuietErrorHandler); }
  ~QuietGdal() { CPLPopErrorHandler(); }
  QuietGdal(const QuietGdal&) = delete;
  QuietGdal& operator=(const QuietGdal&) = delete;
};

std::string where(const FleetSelection& s) {
  return fmt::format("vessel = {} AND t_ns >= {} AND t_ns < {}", sql_literal(s.vessel), s.from_ns, s.to_ns);
}

}  // namespace

SurveyData read_fleet_survey(const FleetSelection& s) {
  GDALAllRegister();
  // The driver warns about every table with a key of several columns (all of
  // ours), which it need not understand for a query; its errors still reach
  // CPLGetLastErrorMsg below.
  const QuietGdal quiet;
  const std::string source = "PostgreSQL '" + s.connection + "'";
  std::unique_ptr<GDALDataset> ds(static_cast<GDALDataset*>(
      GDALOpenEx(("PG:" + s.connection).c_str(), GDAL_OF_VECTOR | GDAL_OF_READONLY, nullptr, nullptr, nullptr)));
  if (!ds) throw std::runtime_error(source + ": cannot open: " + CPLGetLastErrorMsg());
  const std::string schema = "\"" + s.schema + "\"";
  auto select = [&](const std::string& sql) {
    OGRLayer* layer = ds->ExecuteSQL(sql.c_str(), nullptr, nullptr);
    if (!layer) throw std::runtime_error(source + ": " + sql + ": " + CPLGetLastErrorMsg());
    return ResultSet{ds.get(), layer};
  };

  SurveyData data;
  {
    const ResultSet r = select(fmt::format("SELECT * FROM {}.samples WHERE {} ORDER BY t_ns", schema, where(s)));
    read_survey_points(source, r.layer, data.samples, data.parameters);
  }
  {
    const ResultSet r = select(fmt::format("SELECT * FROM {}.soundings WHERE {} ORDER BY t_ns", schema, where(s)));
    read_survey_points(source, r.layer, data.soundings, data.sounding_columns);
  }
  const ResultSet r = select(fmt::format(
      "SELECT filter, t_ns, lon_deg, lat_deg FROM {}.track WHERE {} AND lat_deg IS NOT NULL ORDER BY filter, t_ns",
      schema, where(s)));
  std::string filter;
  std::int64_t last_ns = 0;
  for (auto& f : *r.layer) {
    const std::int64_t t_ns = f->GetFieldAsInteger64(1);
    if (data.track.empty() || f->GetFieldAsString(0) != filter || t_ns - last_ns > kTrackGapNs)
      data.track.emplace_back();
    filter = f->GetFieldAsString(0);
    last_ns = t_ns;
    data.track.back().emplace_back(f->GetFieldAsDouble(2), f->GetFieldAsDouble(3));
  }
  return data;
}

}  // namespace sf
