#include <set>
#include <stdexcept>

#include <gdal_priv.h>
#include <ogrsf_frmts.h>
#include <spdlog/spdlog.h>

#include "collect/fleet_collector.hpp"

namespace sf {

namespace {

// A second placement (`seafuse smooth`'s "smoothed_*" columns) is not a
// parameter: the fleet database keeps the placement made on board.
bool is_second_placement(const std::string& column) { return column.rfind("smoothed_", 0) == 0; }

PgValue field_value(OGRFeature& f, int field, const std::string& sql_type) {
  if (field < 0 || !f.IsFieldSetAndNotNull(field)) return std::nullopt;
  if (sql_type.rfind("double", 0) == 0) return sql_double(f.GetFieldAsDouble(field));
  if (sql_type.rfind("bigint", 0) == 0 || sql_type.rfind("integer", 0) == 0)
    return sql_integer(f.GetFieldAsInteger64(field));
  return sql_text(f.GetFieldAsString(field));
}

/// The rows of one point layer, in batches of `batch` rows, handed to `write`.
template <class Write>
void read_layer(OGRLayer& layer, FleetTable table, const std::string& vessel, const std::string& source,
                std::size_t batch, Write write) {
  const FleetTableSpec& spec = table_spec(table);
  OGRFeatureDefn* defn = layer.GetLayerDefn();
  std::set<std::string> fixed;
  std::vector<int> fields;  // per spec column: the layer's field, or -1
  for (const FleetColumn& c : spec.columns) {
    fixed.insert(c.name);
    fields.push_back(defn->GetFieldIndex(c.name));
  }
  std::vector<std::pair<int, std::string>> parameters;
  for (int i = 0; i < defn->GetFieldCount(); ++i) {
    const std::string name = defn->GetFieldDefn(i)->GetNameRef();
    if (defn->GetFieldDefn(i)->GetType() == OFTReal && !fixed.count(name) && !is_second_placement(name))
      parameters.emplace_back(i, parameter_column(table, name));
  }
  std::vector<FleetRow> rows;
  layer.ResetReading();
  for (auto& f : layer) {
    FleetRow row;
    row.table = table;
    for (std::size_t k = 0; k < spec.columns.size(); ++k) {
      const std::string column = spec.columns[k].name;
      if (column == "vessel")
        row.values.push_back(sql_text(vessel));
      else if (column == "source")
        row.values.push_back(sql_text(source));
      else
        row.values.push_back(field_value(*f, fields[k], spec.columns[k].sql_type));
    }
    for (const auto& [field, name] : parameters)
      if (f->IsFieldSetAndNotNull(field)) row.parameters.emplace_back(name, f->GetFieldAsDouble(field));
    rows.push_back(std::move(row));
    if (rows.size() >= batch) {
      write(rows);
      rows.clear();
    }
  }
  write(rows);
}

}  // namespace

CollectorStats backfill_survey(const ShoreConfig& config, const std::filesystem::path& gpkg,
                               const std::string& vessel) {
  GDALAllRegister();
  std::unique_ptr<GDALDataset> ds(static_cast<GDALDataset*>(
      GDALOpenEx(gpkg.c_str(), GDAL_OF_VECTOR | GDAL_OF_READONLY, nullptr, nullptr, nullptr)));
  if (!ds) throw std::runtime_error(gpkg.string() + ": cannot open: " + CPLGetLastErrorMsg());
  if (!ds->GetLayerByName("samples"))
    throw std::runtime_error(gpkg.string() + ": no 'samples' layer (not a seafuse survey?)");
  FleetDatabase db(config.connection, config.schema);
  CollectorStats stats;
  const std::string source = "backfill " + gpkg.filename().string();
  for (const auto& [layer_name, table] :
       {std::pair{"samples", FleetTable::samples}, std::pair{"soundings", FleetTable::soundings}}) {
    OGRLayer* layer = ds->GetLayerByName(layer_name);
    if (!layer) continue;
    read_layer(*layer, table, vessel, source, config.batch_rows, [&](const std::vector<FleetRow>& rows) {
      const FleetWriteCounts counts = db.write(rows);
      stats.received += rows.size();
      stats.inserted += counts.inserted;
      stats.duplicates += counts.duplicates;
      stats.rejected += counts.rejected;
    });
  }
  spdlog::info("backfill {} as vessel '{}': {} rows, {} new, {} already there, {} refused", gpkg.string(), vessel,
               stats.received, stats.inserted, stats.duplicates, stats.rejected);
  return stats;
}

}  // namespace sf
