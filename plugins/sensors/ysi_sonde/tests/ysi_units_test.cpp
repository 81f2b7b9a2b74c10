// The unit-spelling table (ysi_columns.hpp, docs/ysi-sonde.md §5): one test per
// spelling YSI software writes, with the exact conversion to the canonical unit.
// Written from the table's sources, not from the code: a row missing there, or a
// wrong factor, fails here.

#include <gtest/gtest.h>

#include <set>
#include <string>
#include <vector>

#include "ysi_columns.hpp"

namespace sf {
namespace {

struct Spelling {
  const char* name;  // column name as the software writes it
  const char* unit;  // unit as it writes it (UTF-8)
  double in;         // a value in that unit
  const char* out_name;
  const char* out_unit;
  double out;  // the same quantity in the canonical unit
};

constexpr double kFeet = 0.3048;

// µ is written as U+00B5 (UTF-8 C2 B5) by KorEXO; EcoWatch and the sondes write "u".
const std::vector<Spelling> kSpellings = {
    {"Temp", "C", 18.5, "temperature", "degC", 18.5},
    {"Temp",
     "\xC2\xB0"
     "C",
     18.5, "temperature", "degC", 18.5},
    {"Temp", "degC", 18.5, "temperature", "degC", 18.5},
    {"Temperature", "C", 18.5, "temperature", "degC", 18.5},
    {"Temp", "F", 65.3, "temperature", "degC", (65.3 - 32.0) * 5.0 / 9.0},
    {"Temp",
     "\xC2\xB0"
     "F",
     65.3, "temperature", "degC", (65.3 - 32.0) * 5.0 / 9.0},
    {"Temp", "K", 291.65, "temperature", "degC", 291.65 - 273.15},
    {"SpCond", "uS/cm", 417.2, "specific_conductance", "uS/cm", 417.2},
    {"SpCond", "\xC2\xB5S/cm", 417.2, "specific_conductance", "uS/cm", 417.2},
    {"SpCond", "\xCE\xBCS/cm", 417.2, "specific_conductance", "uS/cm", 417.2},
    {"SpCond", "uS", 417.2, "specific_conductance", "uS/cm", 417.2},
    {"SpCond", "mS/cm", 0.4172, "specific_conductance", "uS/cm", 417.2},
    {"SpCond", "mS", 0.4172, "specific_conductance", "uS/cm", 417.2},
    {"Cond", "uS/cm", 401.1, "conductivity", "uS/cm", 401.1},
    {"Cond", "\xC2\xB5S/cm", 401.1, "conductivity", "uS/cm", 401.1},
    {"Cond", "uS", 401.1, "conductivity", "uS/cm", 401.1},
    {"Cond", "mS/cm", 0.4011, "conductivity", "uS/cm", 401.1},
    {"Cond", "mS", 0.4011, "conductivity", "uS/cm", 401.1},
    {"nLF Cond", "\xC2\xB5S/cm", 394.5, "nlf_conductivity", "uS/cm", 394.5},
    {"nLF Cond", "mS/cm", 0.3945, "nlf_conductivity", "uS/cm", 394.5},
    {"Resist", "Ohm*cm", 2688.2, "resistivity", "ohm*cm", 2688.2},
    {"Resist", "ohm-cm", 2688.2, "resistivity", "ohm*cm", 2688.2},
    {"Resist", "ohms-cm", 2688.2, "resistivity", "ohm*cm", 2688.2},
    {"Resist", "KOhm*cm", 2.6882, "resistivity", "ohm*cm", 2688.2},
    {"Resist", "kOhm-cm", 2.6882, "resistivity", "ohm*cm", 2688.2},
    {"Resist", "MOhm*cm", 0.0026882, "resistivity", "ohm*cm", 2688.2},
    {"Sal", "ppt", 0.19, "salinity", "PSU", 0.19},
    {"Sal", "psu", 0.19, "salinity", "PSU", 0.19},
    {"Salinity", "PSU", 0.19, "salinity", "PSU", 0.19},
    {"TDS", "g/L", 0.271, "tds", "g/L", 0.271},
    {"TDS", "mg/L", 271.0, "tds", "g/L", 0.271},
    {"TSS", "mg/L", 2.9, "tss", "mg/L", 2.9},
    {"Press", "psia", 14.912, "pressure", "psia", 14.912},
    {"Pressure", "psi a", 0.412, "pressure", "psia", 0.412},
    {"Press", "psir", 0.412, "pressure_relative", "psi", 0.412},
    {"Press", "psig", 0.412, "pressure_relative", "psi", 0.412},
    {"Depth", "m", 1.057, "depth", "m", 1.057},
    {"Depth", "meters", 1.057, "depth", "m", 1.057},
    {"Depth", "ft", 3.468, "depth", "m", 3.468 * kFeet},
    {"Depth", "feet", 3.468, "depth", "m", 3.468 * kFeet},
    {"Vertical Position", "m", 1.057, "vertical_position", "m", 1.057},
    {"Vertical Position", "ft", 3.468, "vertical_position", "m", 3.468 * kFeet},
    {"DO", "%", 97.3, "do_saturation", "%", 97.3},
    {"ODOsat", "%", 97.3, "do_saturation", "%", 97.3},
    {"ODOSat", "%", 97.3, "do_saturation", "%", 97.3},
    {"DOsat", "%", 97.3, "do_saturation", "%", 97.3},
    {"ODO", "% sat", 97.3, "do_saturation", "%", 97.3},
    {"DO", "mg/L", 9.17, "do_concentration", "mg/L", 9.17},
    {"ODO", "mg/L", 9.17, "do_concentration", "mg/L", 9.17},
    {"ODO", "% local", 97.8, "do_local", "%", 97.8},
    {"DO", "%Lokal", 97.8, "do_local", "%", 97.8},
    {"ODO", "% CB", 97.8, "do_local", "%", 97.8},
    {"DOchrg", "", 51.0, "do_charge", "", 51.0},
    {"pH", "", 7.81, "ph", "pH", 7.81},
    {"pH", "units", 7.81, "ph", "pH", 7.81},
    {"pH", "mV", -52.4, "ph_mv", "mV", -52.4},
    {"pH mV", "", -52.4, "ph_mv", "mV", -52.4},
    {"ORP", "mV", 11.8, "orp", "mV", 11.8},
    {"Orp", "", 11.8, "orp", "mV", 11.8},
    {"Turbid", "NTU", 2.4, "turbidity", "NTU", 2.4},
    {"Turbid+", "NTU", 2.4, "turbidity", "NTU", 2.4},
    {"Turbidity", "FNU", 2.42, "turbidity_fnu", "FNU", 2.42},
    {"Chl", "ug/L", 3.1, "chlorophyll", "ug/L", 3.1},
    {"Chlorophyll", "\xC2\xB5g/L", 4.25, "chlorophyll", "ug/L", 4.25},
    {"Chl", "RFU", 0.7, "chlorophyll_rfu", "RFU", 0.7},
    {"Chlorophyll", "RFU", 1.01, "chlorophyll_rfu", "RFU", 1.01},
    {"BGA-PC", "cells/mL", 1250.0, "phycocyanin_cells", "cells/mL", 1250.0},
    {"BGA PC", "RFU", 0.36, "phycocyanin_rfu", "RFU", 0.36},
    {"BGA PC", "\xC2\xB5g/L", 0.46, "phycocyanin", "ug/L", 0.46},
    {"TAL PC", "RFU", 0.36, "phycocyanin_rfu", "RFU", 0.36},
    {"BGA-PE", "cells/mL", 830.0, "phycoerythrin_cells", "cells/mL", 830.0},
    {"BGA PE", "RFU", 0.21, "phycoerythrin_rfu", "RFU", 0.21},
    {"TAL PE", "\xC2\xB5g/L", 0.33, "phycoerythrin", "ug/L", 0.33},
    {"fDOM", "QSU", 11.5, "fdom_qsu", "QSU", 11.5},
    {"fDOM", "RFU", 3.72, "fdom_rfu", "RFU", 3.72},
    {"Rhodamine", "ug/L", 0.8, "rhodamine", "ug/L", 0.8},
    {"Barometer", "mmHg", 762.1, "barometric_pressure", "mmHg", 762.1},
    {"Battery", "volts", 12.2, "battery", "V", 12.2},
    {"Battery", "V", 3.04, "battery", "V", 3.04},
    {"Wiper", "volts", 1.207, "wiper", "V", 1.207},
    {"Wiper Position", "volt", 1.207, "wiper", "V", 1.207},
    {"Cable Pwr", "V", 11.9, "cable_power", "V", 11.9},
};

class YsiUnitSpelling : public ::testing::TestWithParam<Spelling> {};

TEST_P(YsiUnitSpelling, MapsToTheCanonicalNameUnitAndValue) {
  const Spelling& s = GetParam();
  const ColumnMapping m = map_column({s.name, s.unit});
  EXPECT_TRUE(m.known);
  EXPECT_EQ(m.role, ColumnRole::parameter);
  EXPECT_EQ(m.name, s.out_name);
  EXPECT_EQ(m.unit, s.out_unit);
  // One multiplication and one addition in doubles: a few ulps of the result.
  EXPECT_NEAR(s.in * m.scale + m.offset, s.out, 4e-15 * std::max(1.0, std::abs(s.out)));
}

std::string test_name(const ::testing::TestParamInfo<Spelling>& info) {
  std::string out = std::to_string(info.index) + "_";
  for (const char* p : {info.param.name, info.param.unit})
    for (const char* c = p; *c; ++c) out += std::isalnum(static_cast<unsigned char>(*c)) ? *c : '_';
  return out;
}

INSTANTIATE_TEST_SUITE_P(EveryYsiSpelling, YsiUnitSpelling, ::testing::ValuesIn(kSpellings), test_name);

TEST(YsiUnits, EveryCanonicalParameterHasASpellingTested) {
  std::set<std::string> tested;
  for (const auto& s : kSpellings) tested.insert(s.out_name);
  for (const auto& name : normalised_parameter_names())
    EXPECT_TRUE(tested.count(name)) << name << " has no spelling in this test";
}

TEST(YsiUnits, AKnownNameWithAnUnknownUnitIsKeptAsSent) {
  const ColumnMapping m = map_column({"SpCond", "S/m"});
  EXPECT_FALSE(m.known);
  EXPECT_EQ(m.name, "spcond");
  EXPECT_EQ(m.unit, "S/m");
  EXPECT_EQ(m.scale, 1.0);
}

TEST(YsiUnits, HeaderFieldsWithTheirUnitInsideSplitWhereTheTableKnows) {
  const auto split = [](std::string_view f) {
    const ColumnSpec c = split_name_and_unit(f);
    return c.name + "|" + c.unit;
  };
  EXPECT_EQ(split("Cond \xC2\xB5S/cm"), "Cond|\xC2\xB5S/cm");
  EXPECT_EQ(split("ODO % local"), "ODO|% local");
  EXPECT_EQ(split("nLF Cond \xC2\xB5S/cm"), "nLF Cond|\xC2\xB5S/cm");
  EXPECT_EQ(split("Pressure psi a"), "Pressure|psi a");
  EXPECT_EQ(split("BGA PC RFU"), "BGA PC|RFU");
  EXPECT_EQ(split("Date (MM/DD/YYYY)"), "Date|MM/DD/YYYY");
  EXPECT_EQ(split("Site Name"), "Site Name|");
  EXPECT_EQ(split("pH"), "pH|");
  EXPECT_EQ(split("Secchi depth cm"), "Secchi depth cm|");  // unknown: whole
}

TEST(YsiUnits, DateAndTimeColumnsOfEveryExport) {
  EXPECT_EQ(map_column({"Date", "MM/DD/YYYY"}).date_order, DateOrder::mdy);
  EXPECT_EQ(map_column({"Date", "DD/MM/YYYY"}).date_order, DateOrder::dmy);
  EXPECT_EQ(map_column({"Date", "yyyy-mm-dd"}).date_order, DateOrder::ymd);
  EXPECT_EQ(map_column({"Datum", "TT.MM.JJJJ"}).date_order, DateOrder::dmy);
  EXPECT_EQ(map_column({"Time", "HH:mm:ss"}).role, ColumnRole::time);
  EXPECT_EQ(map_column({"Time", "Fract. Sec"}).role, ColumnRole::time_fraction);
  EXPECT_EQ(map_column({"DateTime", ""}).role, ColumnRole::datetime);
  EXPECT_EQ(map_column({"Timestamp", "m/d/y hh:mm:ss"}).date_order, DateOrder::mdy);
  EXPECT_EQ(map_column({"Site Name", ""}).role, ColumnRole::text);
}

}  // namespace
}  // namespace sf
