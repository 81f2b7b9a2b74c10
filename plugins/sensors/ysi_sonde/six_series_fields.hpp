#pragma once
// Splitting 6-series lines into fields, and pairing a header's names line with its
// units line (docs/ysi-sonde.md §2). Two layouts:
//  - fixed width: fields separated by spaces, each column right-aligned, so a name
//    and its unit end at the same place. A unit may be blank (pH has none in real
//    headers: "pH      pH" over "        mV"), so names and units are paired by
//    position: a unit belongs to the column whose span (after the previous name's
//    end, up to its own name's end) holds the unit's last character.
//  - comma/quoted: fields separated by commas (or the separator a file declares in
//    a `sep=` line), each maybe in double quotes; names and units pair one to one.
// A third header layout has no units line: one line whose fields hold their units
// ("Cond µS/cm", "Date (MM/DD/YYYY)"), as KorEXO exports and processed sheets write.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "ysi_columns.hpp"

namespace sf {

struct TextField {
  std::string_view text;  ///< without quotes and surrounding blanks
  std::size_t end = 0;    ///< one past its last character in the line (fixed width)
};

/// Fields of a line split at `separator`; with 0, at commas when the line holds one,
/// else at blanks.
std::vector<TextField> split_fields(std::string_view line, char separator = 0);
bool is_comma_line(std::string_view line);

/// A rule line: only '=' or '-' (at least three), blanks, quotes and commas.
bool is_rule_line(std::string_view line);

/// Pairs names and units; nullopt (and `why`) when they do not line up.
std::optional<std::vector<ColumnSpec>> pair_header(std::string_view names_line, std::string_view units_line,
                                                   char separator, std::string& why);

/// The columns of a one-line header with units inside the names: every field text,
/// not a number, at least two the table knows (text columns aside), and a parameter among them with its
/// unit, or a time column. nullopt for any other line.
std::optional<std::vector<ColumnSpec>> header_with_units_in_names(const std::vector<TextField>& fields);

}  // namespace sf
