#include "collect/fleet_rows.hpp"

#include <algorithm>
#include <cmath>

#include "output/georeferenced_sample.hpp"
#include "sf/fused_state.hpp"
#include "survey/survey_database.hpp"

namespace sf {

namespace {

PgValue sql_count(std::uint64_t n) { return sql_integer(static_cast<std::int64_t>(n)); }

}  // namespace

FleetRow placed_record_row(FleetTable table, const msg::WaterQualitySample& m) {
  FleetRow row;
  row.table = table;
  // Without a position there is no order to meet (the GeoPackage leaves it empty too).
  const PgValue iho_order = std::isfinite(m.lat_deg()) ? sql_text(m.iho_s44_order()) : std::nullopt;
  row.values = {sql_text(m.vessel()),
                sql_text(m.sensor()),
                sql_integer(m.t_ns()),
                sql_count(m.seq()),
                sql_text(m.filter()),
                sql_double(m.lat_deg()),
                sql_double(m.lon_deg()),
                sql_double(m.height_m()),
                sql_double(m.sigma_north_m()),
                sql_double(m.sigma_east_m()),
                sql_double(m.sigma_down_m()),
                sql_double(m.h95_m()),
                sql_double(m.v95_m()),
                iho_order,
                sql_integer(m.flags()),
                sql_text(sample_flags_text(m.flags())),
                sql_text("dds")};
  // The GeoPackage's column names, so that a backfilled row and a received one agree.
  for (const auto& p : m.parameters()) {
    const std::string column = parameter_column(table, SurveyDatabase::column_name({p.name(), p.unit(), p.value()}));
    // Two values for one column (a parameter sent twice): the last counts, as in the GeoPackage.
    const auto same = std::find_if(row.parameters.begin(), row.parameters.end(),
                                   [&](const auto& existing) { return existing.first == column; });
    if (same != row.parameters.end())
      same->second = p.value();
    else
      row.parameters.emplace_back(column, p.value());
  }
  return row;
}

FleetRow track_row(const msg::FusedState& m) {
  FleetRow row;
  row.table = FleetTable::track;
  const bool position = (m.status() & kPositionValid) != 0;
  const double nan = std::nan("");
  row.values = {sql_text(m.vessel()),
                sql_text(m.filter()),
                sql_integer(m.t_ns()),
                sql_double(position ? m.lat_deg() : nan),
                sql_double(position ? m.lon_deg() : nan),
                sql_double(position ? m.height_m() : nan),
                sql_double(m.v_ned_mps()[0]),
                sql_double(m.v_ned_mps()[1]),
                sql_double(m.v_ned_mps()[2]),
                sql_double(m.rpy_deg()[2]),
                sql_double(m.h95_m()),
                sql_double(m.v95_m()),
                sql_integer(m.status()),
                sql_text("dds")};
  return row;
}

FleetRow health_row(const msg::SensorDiagnostics& m) {
  return {FleetTable::sensor_health,
          {sql_text(m.vessel()), sql_text(m.sensor()), sql_integer(m.t_ns()), sql_text(m.state()),
           sql_double(m.rate_hz()), sql_double(m.age_s()), sql_count(m.messages()), sql_count(m.bytes()),
           sql_count(m.parse_errors()), sql_count(m.dropped()), sql_count(m.reconnects())},
          {}};
}

FleetRow health_row(const msg::FilterDiagnostics& m) {
  return {FleetTable::filter_health,
          {sql_text(m.vessel()), sql_text(m.filter()), sql_integer(m.t_ns()), sql_integer(m.last_state_t_ns()),
           sql_count(m.states_out()), sql_count(m.failures()), sql_integer(m.status()), sql_bool(m.dead_reckoning()),
           sql_integer(m.faulty_inputs()), sql_double(m.position_cov_trace_m2()), sql_double(m.h95_m()),
           sql_integer(m.resets()), sql_text(m.last_reset_reason())},
          {}};
}

FleetRow health_row(const msg::OutputDiagnostics& m) {
  return {FleetTable::output_health,
          {sql_text(m.vessel()), sql_text(m.output()), sql_integer(m.t_ns()), sql_text(m.state()),
           sql_count(m.written()), sql_count(m.held()), sql_count(m.lost()), sql_count(m.dropped()),
           sql_count(m.errors()), sql_text(m.last_error())},
          {}};
}

}  // namespace sf
