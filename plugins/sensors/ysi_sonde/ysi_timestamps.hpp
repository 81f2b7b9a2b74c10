#pragma once
// The date and time fields of YSI lines and files (docs/ysi-sonde.md §6): the
// sondes' y/m/d, m/d/y or d/m/y with two- or four-digit years, ISO yyyy-mm-dd,
// times hh:mm:ss with optional fractional seconds and AM/PM (spreadsheet re-saves),
// and both in one field ("11/12/2019 08:40:30", "2019-11-12T08:40:30Z").

#include <optional>
#include <string_view>

#include "sf/time.hpp"
#include "ysi_columns.hpp"

namespace sf::ysi {

struct CivilDate {
  int year = 0, month = 0, day = 0;
};

/// Three runs of digits between '/', '-' or '.' (one separator throughout).
bool is_date_shape(std::string_view s);
/// h:m:s, optionally with a fraction and AM/PM.
bool is_time_shape(std::string_view s);
/// A date, then a blank or 'T', then a time (and an optional 'Z').
bool is_datetime_shape(std::string_view s);

/// A date (or a date and time) whose first part has four digits: ISO, year first.
bool is_year_first(std::string_view s);

/// The date in `order`; a four-digit first part is always year first (ISO). Two-digit
/// years: 80–99 → 19xx, else 20xx. nullopt for anything not a valid date.
std::optional<CivilDate> parse_date(std::string_view s, DateOrder order);
/// The first of m/d/y and d/m/y that reads `s` as a valid date, for the message on a
/// date the header's order cannot read ("13/11/2019" under MM/DD/YYYY).
std::optional<DateOrder> order_that_reads(std::string_view s);

/// Seconds since midnight, with the fraction; nullopt out of range.
std::optional<double> parse_time_of_day(std::string_view s);

/// Date and time in one field, in `order`.
std::optional<TimeNs> parse_datetime(std::string_view s, DateOrder order);

/// The time of `date` at `seconds_of_day` as if the sonde clock were UTC.
std::optional<TimeNs> to_time_ns(const CivilDate& date, double seconds_of_day);

}  // namespace sf::ysi
