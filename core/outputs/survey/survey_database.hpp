#pragma once
// The survey database: a GeoPackage (OGC; SQLite inside) that QGIS opens
// directly, written through GDAL/OGR. Layer "samples": one point per
// water-quality sample (WGS-84 longitude/latitude), with its time, every
// parameter (a column "<name>_<unit>" each, added as new parameters appear), its
// position uncertainty and quality flags. Layers "soundings" (the sounded bottom
// points) and "quantities" (sf::Quantity records) the same way, created with their
// first record. Layer "track": the vessel's fused
// track as line segments, one per batch. Everything between two commit() calls
// is one transaction, so a power cut loses at most the last batch.

#include <array>
#include <cmath>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "output/georeferenced_sample.hpp"
#include "sf/fused_state.hpp"

class GDALDataset;
class OGRLayer;

namespace sf {

/// A record already in the database: what placing it again needs.
struct SurveyRow {
  std::int64_t fid = 0;
  TimeNs t_ns = 0;
  std::string sensor;
  double depth_m = std::nan("");  ///< its "depth_m" column, which the IHO S-44 limits grow with
  /// A sounding's own columns (NaN elsewhere): what the sounder measured along
  /// its beam, that depth's 1σ, and the transducer's draft.
  double depth_below_transducer_m = std::nan(""), sounder_sigma_m = std::nan(""), draft_m = std::nan("");
};

/// Where the track goes: the layer, the filter its segments are marked with,
/// and whether a layer of that name already there is replaced.
struct TrackLayerOptions {
  std::string layer = "track";
  std::string filter;
  bool replace = false;
};

class SurveyDatabase {
 public:
  /// Opens (appending) or creates the file; with `overwrite` an existing file is replaced.
  /// Throws std::runtime_error naming the file on failure.
  SurveyDatabase(const std::filesystem::path& file, bool overwrite, TrackLayerOptions track = {});
  ~SurveyDatabase();
  SurveyDatabase(const SurveyDatabase&) = delete;
  SurveyDatabase& operator=(const SurveyDatabase&) = delete;

  void add_sample(const GeoreferencedSample& sample);
  /// A point of the track; points between commits become one segment.
  void add_track_point(TimeNs t_ns, double lat_deg, double lon_deg);
  /// Ends the current transaction (and starts the next one). Throws
  /// std::runtime_error naming the file when it fails (a full disk): call
  /// rollback() then, and nothing of the transaction is in the file.
  void commit();
  /// Gives up the current transaction and the track points not yet written.
  void rollback();

  /// The records of a layer, by time.
  std::vector<SurveyRow> rows(SurveyRecord record);
  /// A second placement of record `fid` (seafuse smooth's): into the columns
  /// "<prefix>lat_deg" … "<prefix>flags", made on first use; the record's
  /// own placement is kept.
  void set_second_placement(SurveyRecord record, std::int64_t fid, const GeoreferencedSample& placed,
                            const std::string& prefix);

  /// Writes the samples layer to GeoJSON and CSV (longitude/latitude columns).
  void export_to(const std::filesystem::path& geojson, const std::filesystem::path& csv);

  /// Water-quality samples written (soundings_written(), quantities_written() for the others).
  std::uint64_t samples_written() const { return points_[0].written; }
  std::uint64_t soundings_written() const { return points_[1].written; }
  std::uint64_t quantities_written() const { return points_[2].written; }
  const std::filesystem::path& file() const { return file_; }

  /// The column name of a parameter: "<name>_<unit>", the unit's "%" written
  /// "pct" and "/" "_per_", any other character outside [A-Za-z0-9_] replaced by
  /// '_' (e.g. "specific_conductance_uS_per_cm", "do_saturation_pct").
  static std::string column_name(const WaterQualityParameter& p);

 private:
  /// A point layer and the columns it has so far.
  struct PointLayer {
    OGRLayer* layer = nullptr;
    std::map<std::string, int> fields;
    std::uint64_t written = 0;
  };
  OGRLayer* layer(const char* name, int geometry_type);
  PointLayer& point_layer(SurveyRecord record);
  int parameter_field(PointLayer& layer, const WaterQualityParameter& p);

  std::filesystem::path file_;
  GDALDataset* dataset_ = nullptr;
  std::array<PointLayer, 3> points_;  ///< by SurveyRecord
  OGRLayer* track_layer_ = nullptr;
  std::string track_filter_;
  struct TrackPoint {
    TimeNs t_ns;
    double lat, lon;
  };
  std::vector<TrackPoint> segment_;
  bool in_transaction_ = false;
};

}  // namespace sf
