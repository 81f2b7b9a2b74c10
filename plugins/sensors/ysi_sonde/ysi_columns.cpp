#include "ysi_columns.hpp"

#include <initializer_list>
#include <unordered_map>
#include <unordered_set>

#include "ysi_text.hpp"

namespace sf {

namespace {

// One row of the table in the header: a column name (in key form) with a unit (in
// key form) becomes `out_name`/`out_unit` through value·scale + offset.
struct Row {
  std::string_view name;
  std::string_view unit;
  std::string_view out_name;
  std::string_view out_unit;
  double scale = 1.0;
  double offset = 0.0;
};

constexpr double kFahrenheitScale = 5.0 / 9.0;
constexpr double kFahrenheitOffset = -32.0 * 5.0 / 9.0;
constexpr double kKelvinOffset = -273.15;
constexpr double kMilliToMicro = 1000.0;
constexpr double kMilliToUnit = 0.001;
constexpr double kKiloToUnit = 1000.0;
constexpr double kMegaToUnit = 1.0e6;
constexpr double kFeetToMetres = 0.3048;  // international foot

// Adds one row per (name, unit row) pair: the parameter families whose columns have
// several spellings (docs/ysi-sonde.md §2, §5).
// `out_name`, when given, names the parameter of every unit row.
void add_family(std::vector<Row>& out, std::initializer_list<std::string_view> names, std::initializer_list<Row> units,
                std::string_view out_name = {}) {
  for (const auto name : names) {
    for (Row r : units) {
      r.name = name;
      if (!out_name.empty()) r.out_name = out_name;
      out.push_back(r);
    }
  }
}

const std::vector<Row>& rows() {
  static const std::vector<Row> table = [] {
    std::vector<Row> out = {
        {"ph", "", "ph", "pH"},
        {"ph", "units", "ph", "pH"},
        {"ph", "ph", "ph", "pH"},
        {"ph", "mv", "ph_mv", "mV"},
        {"phmv", "mv", "ph_mv", "mV"},
        {"phmv", "", "ph_mv", "mV"},
        {"orp", "mv", "orp", "mV"},
        {"orp", "", "orp", "mV"},
        {"tds", "g/l", "tds", "g/L"},
        {"tds", "mg/l", "tds", "g/L", kMilliToUnit},
        {"tss", "mg/l", "tss", "mg/L"},
        {"rhodamine", "ug/l", "rhodamine", "ug/L"},
        {"rhod", "ug/l", "rhodamine", "ug/L"},
        {"dochrg", "", "do_charge", ""},
        {"fdom", "qsu", "fdom_qsu", "QSU"},
        {"fdom", "rfu", "fdom_rfu", "RFU"},
        {"barometer", "mmhg", "barometric_pressure", "mmHg"},
        {"baro", "mmhg", "barometric_pressure", "mmHg"},
    };
    add_family(out, {"temp", "temperature"},
               {{"", "c", "temperature", "degC"},
                {"", "degc", "temperature", "degC"},
                {"", "f", "temperature", "degC", kFahrenheitScale, kFahrenheitOffset},
                {"", "degf", "temperature", "degC", kFahrenheitScale, kFahrenheitOffset},
                {"", "k", "temperature", "degC", 1.0, kKelvinOffset}});
    // EcoWatch writes conductivity units without the "/cm" ("uS", "mS").
    const std::initializer_list<Row> conductivity_units = {{"", "ms/cm", "", "uS/cm", kMilliToMicro},
                                                           {"", "ms", "", "uS/cm", kMilliToMicro},
                                                           {"", "us/cm", "", "uS/cm"},
                                                           {"", "us", "", "uS/cm"}};
    add_family(out, {"spcond", "spc", "specificconductance"}, conductivity_units, "specific_conductance");
    add_family(out, {"cond", "conductivity"}, conductivity_units, "conductivity");
    // EXO's non-linear-function conductivity (temperature-compensated another way).
    add_family(out, {"nlfcond", "nlfconductivity"}, conductivity_units, "nlf_conductivity");
    add_family(out, {"resist", "resistivity"},
               {{"", "ohm*cm", "resistivity", "ohm*cm"},
                {"", "ohm-cm", "resistivity", "ohm*cm"},
                {"", "ohms-cm", "resistivity", "ohm*cm"},
                {"", "kohm*cm", "resistivity", "ohm*cm", kKiloToUnit},
                {"", "kohm-cm", "resistivity", "ohm*cm", kKiloToUnit},
                {"", "mohm*cm", "resistivity", "ohm*cm", kMegaToUnit}});
    add_family(out, {"sal", "salinity"},
               {{"", "ppt", "salinity", "PSU"}, {"", "psu", "salinity", "PSU"}, {"", "ppt(psu)", "salinity", "PSU"}});
    // psia: absolute (the sonde's own depth reference); psir / psig: relative to the
    // air (a vented sensor, or corrected with the barometer). Not the same quantity.
    add_family(out, {"press", "pressure"},
               {{"", "psia", "pressure", "psia"},
                {"", "psir", "pressure_relative", "psi"},
                {"", "psig", "pressure_relative", "psi"}});
    // DO and ODO (optical) share their units; the unit tells saturation from
    // concentration from local saturation (KorEXO's "% CB": saturation at the
    // barometric pressure of calibration, what EcoWatch calls "% local").
    add_family(out, {"do", "odo", "dosat", "odosat", "do%", "odo%"},
               {{"", "%", "do_saturation", "%"},
                {"", "%sat", "do_saturation", "%"},
                {"", "sat", "do_saturation", "%"},
                {"", "mg/l", "do_concentration", "mg/L"},
                {"", "%local", "do_local", "%"},
                {"", "%lokal", "do_local", "%"},
                {"", "%cb", "do_local", "%"}});
    add_family(out, {"turbid", "turbid+", "turbidity", "turb"},
               {{"", "ntu", "turbidity", "NTU"}, {"", "fnu", "turbidity_fnu", "FNU"}});
    add_family(out, {"chl", "chlorophyll", "chla"},
               {{"", "ug/l", "chlorophyll", "ug/L"}, {"", "rfu", "chlorophyll_rfu", "RFU"}});
    // Blue-green algae pigments: KorEXO 2 calls the sensor "Total Algae" (TAL).
    add_family(out, {"bgapc", "talpc", "phycocyanin"},
               {{"", "ug/l", "phycocyanin", "ug/L"},
                {"", "rfu", "phycocyanin_rfu", "RFU"},
                {"", "cells/ml", "phycocyanin_cells", "cells/mL"}});
    add_family(out, {"bgape", "talpe", "phycoerythrin"},
               {{"", "ug/l", "phycoerythrin", "ug/L"},
                {"", "rfu", "phycoerythrin_rfu", "RFU"},
                {"", "cells/ml", "phycoerythrin_cells", "cells/mL"}});
    const std::initializer_list<Row> length_units = {{"", "m", "", "m"},
                                                     {"", "meters", "", "m"},
                                                     {"", "meter", "", "m"},
                                                     {"", "metres", "", "m"},
                                                     {"", "ft", "", "m", kFeetToMetres},
                                                     {"", "feet", "", "m", kFeetToMetres}};
    add_family(out, {"depth"}, length_units, "depth");
    // EXO profiling systems: the sonde's height in the water column.
    add_family(out, {"verticalposition", "vpos"}, length_units, "vertical_position");
    const std::initializer_list<Row> volt_units = {{"", "v", "", "V"}, {"", "volt", "", "V"}, {"", "volts", "", "V"}};
    add_family(out, {"battery", "batt", "bat"}, volt_units, "battery");
    add_family(out, {"wiper", "wiperposition", "wiperpos"}, volt_units, "wiper");
    add_family(out, {"cablepwr", "cablepower", "externalpower", "extpwr"}, volt_units, "cable_power");
    return out;
  }();
  return table;
}

std::string name_key(std::string_view name);
std::string unit_key(std::string_view unit);

// The table keyed for lookups: a header is matched field by field, cut by cut
// (split_name_and_unit), and a fuzzed or garbled stream sends many such lines.
struct Index {
  std::unordered_map<std::string, const Row*> by_name_unit;  // "name\x1Funit"
  std::unordered_map<std::string, const Row*> by_output;     // normalised name and unit
  std::unordered_set<std::string> names;                     // every name key, either form
};

std::string pair_key(std::string_view name, std::string_view unit) {
  std::string key(name);
  key += '\x1F';
  key += unit;
  return key;
}

const Index& index() {
  static const Index idx = [] {
    Index i;
    for (const Row& r : rows()) {
      i.by_name_unit.emplace(pair_key(r.name, r.unit), &r);
      i.by_output.emplace(pair_key(name_key(r.out_name), unit_key(r.out_unit)), &r);
      i.names.insert(std::string(r.name));
      i.names.insert(name_key(r.out_name));
    }
    return i;
  }();
  return idx;
}

// Lower case without blanks and '_', so that "ODO sat", "odosat" and "ODO_sat" meet.
std::string folded(std::string_view text, std::string_view also_dropped) {
  std::string key;
  for (char c : ysi::to_lower(ysi::trim(text)))
    if (c != ' ' && c != '_' && also_dropped.find(c) == std::string_view::npos) key += c;
  return key;
}

// Names also without '-': "BGA-PC", "BGA PC" and "bgapc" meet.
std::string name_key(std::string_view name) { return folded(name, "-"); }

// Units the same way (their '-' kept: "ohm-cm"), with the micro and degree signs
// spelled out as the sondes' ASCII output does ("uS/cm", "C"), in UTF-8 or Latin-1.
std::string unit_key(std::string_view unit) {
  std::string key = folded(unit, "");
  std::string out;
  for (std::size_t i = 0; i < key.size(); ++i) {
    const auto c = static_cast<unsigned char>(key[i]);
    const bool utf8_lead = (c == 0xC2 || c == 0xCE) && i + 1 < key.size();
    const auto next = utf8_lead ? static_cast<unsigned char>(key[i + 1]) : 0;
    // The micro sign (U+00B5), or the Greek mu (U+03BC) some exports write for it.
    if (c == 0xB5 || (c == 0xC2 && next == 0xB5) || (c == 0xCE && next == 0xBC)) {
      out += 'u';
    } else if (c == 0xB0 || (c == 0xC2 && next == 0xB0)) {
      // degree sign: dropped ("°C" → "c")
    } else {
      out += key[i];
      continue;
    }
    if (utf8_lead) ++i;
  }
  return out;
}

bool is_date_name(const std::string& key) { return key == "date" || key == "datum"; }
bool is_time_name(const std::string& key) { return key == "time" || key == "zeit"; }
// One column holding both (a spreadsheet's re-save, a processed sheet).
bool is_datetime_name(const std::string& key) {
  return key == "datetime" || key == "date/time" || key == "date&time" || key == "timestamp" || key == "dateandtime";
}
// KorEXO's "Time (Fract. Sec)": the fraction of the second its Time column truncates.
bool is_time_fraction(const std::string& name, const std::string& unit) {
  return is_time_name(name) && (unit == "fract.sec" || unit == "fractsec" || unit == "fraction");
}
// Text columns of exported files (KorEXO's "Site Name"): no number, not a parameter.
bool is_text_name(const std::string& key) {
  return key == "sitename" || key == "site" || key == "station" || key == "comment" || key == "comments" ||
         key == "notes" || key == "userid";
}

}  // namespace

std::string_view to_string(DateOrder order) {
  switch (order) {
    case DateOrder::ymd: return "y/m/d";
    case DateOrder::mdy: return "m/d/y";
    case DateOrder::dmy: return "d/m/y";
  }
  return "?";
}

std::optional<DateOrder> date_order_from_text(std::string_view text) {
  // Three runs of one letter each, between one separator: y/m/d, MM/DD/YYYY,
  // yyyy-mm-dd, TT.MM.JJJJ (German Tag, Monat, Jahr).
  const std::string key = ysi::to_lower(ysi::trim(text));
  const std::size_t first = key.find_first_of("/-.");
  if (first == std::string::npos || first == 0) return std::nullopt;
  const char sep = key[first];
  std::string letters;
  std::size_t begin = 0;
  for (int part = 0; part < 3; ++part) {
    const std::size_t end = part < 2 ? key.find(sep, begin) : key.size();
    if (end == std::string::npos || end == begin) return std::nullopt;
    const std::string_view run(key.data() + begin, end - begin);
    if (run.find_first_not_of(run.front()) != std::string_view::npos) return std::nullopt;
    char c = run.front();
    if (c == 't') c = 'd';
    if (c == 'j') c = 'y';
    letters += c;
    begin = end + 1;
  }
  if (letters == "ymd") return DateOrder::ymd;
  if (letters == "mdy") return DateOrder::mdy;
  if (letters == "dmy") return DateOrder::dmy;
  return std::nullopt;
}

ColumnMapping map_column(const ColumnSpec& column) {
  const std::string name = name_key(column.name);
  const std::string unit = unit_key(column.unit);
  ColumnMapping m;
  // A DateTime column's unit may name its date order first ("m/d/y hh:mm:ss").
  const std::string_view unit_text = ysi::trim(column.unit);
  const auto order = date_order_from_text(unit_text.substr(0, unit_text.find(' ')));
  const auto special = [&](ColumnRole role, std::string_view out_name) {
    m.role = role;
    m.name = out_name;
    m.unit = std::string(ysi::trim(column.unit));
    m.date_order = order;
    m.known = true;
    return m;
  };
  if (is_datetime_name(name)) return special(ColumnRole::datetime, "datetime");
  if (is_time_fraction(name, unit)) return special(ColumnRole::time_fraction, "time_fraction");
  if (is_text_name(name)) return special(ColumnRole::text, name);
  if (is_date_name(name) || order) return special(ColumnRole::date, "date");
  if (is_time_name(name) || unit == "hh:mm:ss") return special(ColumnRole::time, "time");
  const std::string key = pair_key(name, unit);
  if (const auto it = index().by_name_unit.find(key); it != index().by_name_unit.end()) {
    const Row& r = *it->second;
    m.name = r.out_name;
    m.unit = r.out_unit;
    m.scale = r.scale;
    m.offset = r.offset;
    m.known = true;
    return m;
  }
  // A normalised name with its normalised unit ("do_local", "%") is taken as it is.
  if (const auto it = index().by_output.find(key); it != index().by_output.end()) {
    m.name = it->second->out_name;
    m.unit = it->second->out_unit;
    m.known = true;
    return m;
  }
  for (char c : ysi::to_lower(ysi::trim(column.name))) m.name += c == ' ' ? '_' : c;
  m.unit = std::string(ysi::trim(column.unit));
  return m;
}

std::vector<ColumnMapping> map_columns(const std::vector<ColumnSpec>& columns) {
  std::vector<ColumnMapping> out;
  out.reserve(columns.size());
  for (const auto& c : columns) {
    out.push_back(map_column(c));
    if (out.back().name.empty()) out.back().name = "column_" + std::to_string(out.size());
  }
  return out;
}

bool is_known_column_name(std::string_view name) {
  const std::string key = name_key(name);
  if (is_date_name(key) || is_time_name(key) || is_datetime_name(key) || is_text_name(key)) return true;
  return index().names.count(key) > 0;
}

const std::vector<std::string>& normalised_parameter_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const auto& r : rows()) {
      bool seen = false;
      for (const auto& n : out) seen = seen || n == r.out_name;
      if (!seen) out.emplace_back(r.out_name);
    }
    return out;
  }();
  return names;
}

}  // namespace sf

namespace sf {

ColumnSpec split_name_and_unit(std::string_view field) {
  field = ysi::trim(field);
  // "Name (unit)": processed sheets and KorEXO's date and time columns.
  const std::size_t open = field.rfind('(');
  if (field.ends_with(')') && open != std::string_view::npos && open > 0) {
    return {std::string(ysi::trim(field.substr(0, open))),
            std::string(ysi::trim(field.substr(open + 1, field.size() - open - 2)))};
  }
  // "Name unit", where either may hold blanks ("ODO % sat", "nLF Cond µS/cm",
  // "Pressure psi a"): the whole field if the table knows it as a name ("pH mV"),
  // else the first cut from the left that it knows, so the unit takes all it can
  // ("ODO" / "% sat", not "ODO %" / "sat").
  ColumnSpec whole{std::string(field), ""};
  if (map_column(whole).known) return whole;
  for (std::size_t cut = field.find(' '); cut != std::string_view::npos; cut = field.find(' ', cut + 1)) {
    ColumnSpec c{std::string(ysi::trim(field.substr(0, cut))), std::string(ysi::trim(field.substr(cut + 1)))};
    if (map_column(c).known) return c;
  }
  return whole;
}

}  // namespace sf
