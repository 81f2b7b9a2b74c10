#pragma once
// Writes YSI sonde output as the sondes do (docs/ysi-sonde.md §2): the 6-series header
// and data lines of a run over RS-232, and the SDI-12 responses. Lines end with
// "\r\n".
//
// Fixed-width layout, as in the LAVC1010 example: every column right-aligned, a
// name over its unit ending in the same character column. Date (yy/mm/dd, units
// "y/m/d") is 8 wide and Time (hh:mm:ss) 9; a parameter column is 7 wide, or one
// more than its name, unit or value when that is longer. The header and the data
// lines are written separately, so a column wider than 7 in one of them (a long name
// such as "Battery") shifts the columns right of it in that line only; readers split
// data lines on blanks, and the header's names and units stay aligned. Names are one
// word each, as the sondes print them ("ODOsat", "Turbid+"): a blank in a name would
// read as two columns.

#include <string>
#include <utility>
#include <vector>

#include "sf/time.hpp"

namespace sf::sim {

/// The names line and the units line for Date, Time and then `columns_name_unit`
/// (the parameters, e.g. {"Temp", "C"}, {"SpCond", "mS/cm"}), then a `---` rule as
/// wide as the header.
std::string ysi_header_lines(const std::vector<std::pair<std::string, std::string>>& columns_name_unit);

/// One data line: the sonde clock's date (yy/mm/dd) and time (hh:mm:ss, seconds
/// truncated) from `t_local_ns`, then each value with decimals[i] decimals.
/// Throws std::invalid_argument when the sizes differ or a decimals entry is negative.
std::string ysi_data_line(TimeNs t_local_ns, const std::vector<double>& values, const std::vector<int>& decimals);

/// The `aM!` reply `atttn`: ready in `seconds` (0–999), `count` values (0–9).
/// Throws std::invalid_argument out of range.
std::string sdi12_measurement_response(char address, int seconds, int count);

/// The service request `a` the sonde sends when a measurement is ready.
std::string sdi12_service_request(char address);

/// One `aDk!` reply: `a` then each value with its sign and `decimals` decimals (SDI-12
/// allows 7 digits a value and 35 characters a reply to aM!: the caller splits the
/// values over D0, D1, …). Throws std::invalid_argument for negative decimals.
std::string sdi12_data_response(char address, const std::vector<double>& values, int decimals);

}  // namespace sf::sim
