#pragma once
// What a YSI column is (docs/ysi-sonde.md §2 header lines, §5 units) and
// how its values are normalised. Pure functions, no state.
//
// Normalised parameters (sf::WaterQualityParameter name / unit), and what maps to
// them: every spelling the sondes, EcoWatch and KorEXO write (docs/ysi-sonde.md has
// the table with sources). Names match case-insensitively with blanks, '_' and '-'
// ignored; units with blanks and '_' ignored and µ, ° spelled u, nothing. The unit
// decides between parameters that share a name (DO, pH, Turbid, Chl, Press):
//
//   name                  unit     from columns (name / unit as sent)
//   temperature           degC     Temp / C, degC, °C; F → (F − 32)·5/9; K → K − 273.15
//   specific_conductance  uS/cm    SpCond / uS/cm, µS/cm, uS; mS/cm, mS ×1000
//   conductivity          uS/cm    Cond / (the same)
//   nlf_conductivity      uS/cm    nLF Cond / (the same)
//   resistivity           ohm*cm   Resist / Ohm*cm, ohm-cm; KOhm*cm ×1e3; MOhm*cm ×1e6
//   salinity              PSU      Sal / ppt, PSU
//   do_saturation         %        DO, DOsat, DO%, ODO, ODOsat / %, % sat, Sat
//   do_concentration      mg/L     DO, ODO / mg/L
//   do_local              %        DO, ODO / % local (EXO code 214; "%Lokal"), % CB
//   do_charge             —        DOchrg
//   ph                    pH       pH / "", units, pH
//   ph_mv                 mV       pH / mV, or "pH mV"
//   orp                   mV       Orp / mV
//   turbidity             NTU      Turbid, Turbid+, Turbidity / NTU
//   turbidity_fnu         FNU      Turbid, Turbidity / FNU (kept apart: not the same scale)
//   tss                   mg/L     TSS / mg/L
//   chlorophyll           ug/L     Chl, Chlorophyll / ug/L, µg/L
//   chlorophyll_rfu       RFU      Chl, Chlorophyll / RFU
//   phycocyanin[_rfu|_cells]       BGA-PC, TAL PC / ug/L, RFU, cells/mL
//   phycoerythrin[_rfu|_cells]     BGA-PE, TAL PE / ug/L, RFU, cells/mL
//   fdom_qsu, fdom_rfu    QSU, RFU fDOM / QSU, RFU
//   depth                 m        Depth / m, meters; ft, feet ×0.3048
//   vertical_position     m        Vertical Position / (the same)
//   pressure              psia     Press, Pressure / psia, "psi a"
//   pressure_relative     psi      Press, Pressure / psir, psig
//   barometric_pressure   mmHg     Barometer / mmHg
//   tds                   g/L      TDS / g/L; mg/L ×0.001
//   battery               V        Battery / V, volts
//   wiper                 V        Wiper, Wiper position / V, volts
//   cable_power           V        Cable Pwr / V, volts
//   rhodamine             ug/L     Rhodamine / ug/L
// The normalised names and units themselves are accepted too (for YAML column lists).
// Any other column — a known name with a unit not listed, or an unknown name — is
// kept under its own name (lower-cased, spaces to '_') with its unit as sent.
//
// Columns that are not parameters: Date (or Datum, or a unit naming a date order such
// as y/m/d or MM/DD/YYYY), Time (Zeit, or the unit hh:mm:ss), a single DateTime
// column (DateTime, Date Time, Timestamp), KorEXO's Time (Fract. Sec), and text
// columns (Site Name, Site, Station, Comment, Notes, User ID).

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace sf {

/// One column as the sonde (or the vessel file) names it.
struct ColumnSpec {
  std::string name;
  std::string unit;
  friend bool operator==(const ColumnSpec&, const ColumnSpec&) = default;
};

/// The sonde's date format, set in its menu (docs/ysi-sonde.md §2, §6).
enum class DateOrder { ymd, mdy, dmy };

/// "y/m/d", "m/d/y", "d/m/y".
std::string_view to_string(DateOrder order);
/// From a units-line token, a KorEXO header or a config value: three runs of one letter
/// between one separator ('/', '-' or '.'), case-insensitive: y/m/d, m/d/y, d/m/y,
/// MM/DD/YYYY, yyyy-mm-dd, the German t/m/j (Tag, Monat, Jahr). nullopt otherwise.
std::optional<DateOrder> date_order_from_text(std::string_view text);

enum class ColumnRole {
  date,
  time,
  datetime,       ///< date and time in one field
  time_fraction,  ///< seconds to add to the Time column's whole seconds
  text,           ///< not a number: skipped
  parameter,
};

/// A column after mapping: for parameters, value_out = value_in · scale + offset.
struct ColumnMapping {
  ColumnRole role = ColumnRole::parameter;
  std::string name;  ///< normalised name, or the column's own (lower-cased) name
  std::string unit;  ///< normalised unit, or the unit as sent
  double scale = 1.0;
  double offset = 0.0;
  bool known = false;                   ///< false: kept under its own name and unit
  std::optional<DateOrder> date_order;  ///< for a date column whose unit names it
};

ColumnMapping map_column(const ColumnSpec& column);
/// map_column() for a whole header: a column whose name is empty (",," or only
/// spaces) still holds values, and is named by its position ("column_3").
std::vector<ColumnMapping> map_columns(const std::vector<ColumnSpec>& columns);

/// True for a name the table above (or Date/Time) knows, whatever its unit: how a
/// header's names line is told from other text.
bool is_known_column_name(std::string_view name);

/// A header field that holds its unit after its name ("Cond µS/cm", "ODO % sat",
/// "Temp °C", "Date (MM/DD/YYYY)"), as KorEXO and processed sheets write them: the
/// split the table knows, else the whole field as a name without a unit.
ColumnSpec split_name_and_unit(std::string_view field);

/// The normalised parameter names of the table above.
const std::vector<std::string>& normalised_parameter_names();

}  // namespace sf
