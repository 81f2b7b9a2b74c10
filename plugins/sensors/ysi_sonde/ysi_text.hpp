#pragma once
// Small text helpers shared by the YSI parsers: ASCII-only case folding and the
// number shapes the sondes print (docs/ysi-sonde.md §2: "23.76", "-0.008", "5.4").

#include <optional>
#include <string>
#include <string_view>

namespace sf::ysi {

std::string_view trim(std::string_view s);
std::string to_lower(std::string_view s);
/// Case-insensitive (ASCII) substring test.
bool contains_ci(std::string_view haystack, std::string_view needle);

/// A plain decimal: optional sign, digits with at most one '.', at least one digit.
/// No exponent, no "inf"/"nan": the sondes never print them, so such text is garbage.
std::optional<double> parse_decimal(std::string_view s);

/// True when `s` is a run of digits (at least one).
bool all_digits(std::string_view s);

}  // namespace sf::ysi
