#pragma once
// What became of every line a YSI stream or file held (docs/ysi-sonde.md §7):
// samples, the lines that describe them (header, file preamble,
// rules, the countdown), text the parser does not read, and rejected lines with
// their reason. Logged when the plugin stops, with a one-line hint when nothing at
// all became a sample — so an empty survey always comes with a reason.

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>

#include "text_decoder.hpp"

namespace sf {

struct YsiLineTally {
  std::uint64_t sample_lines = 0;
  std::uint64_t header_lines = 0;
  std::uint64_t preamble_lines = 0;  ///< `sep=`, KorEXO's title, serial numbers, statistics
  std::uint64_t rule_lines = 0;
  std::uint64_t stabilizing_lines = 0;
  std::uint64_t text_lines = 0;                                ///< menus, prompts, anything not recognised
  std::map<std::string, std::uint64_t, std::less<>> rejected;  ///< reason → lines
  std::string first_text_line;                                 ///< the first unrecognised line, for the hint

  void reject(std::string_view reason);
  void text(std::string_view line);
  std::uint64_t rejected_lines() const;
  std::uint64_t lines() const;
};

/// "1062 lines: 1060 samples, 2 header, …; rejected: 3 malformed date".
std::string summary(const YsiLineTally& tally);

/// Why a stream that gave no sample gave none, and what to do; nullopt when it gave
/// samples or held no line at all.
std::optional<std::string> no_sample_hint(const YsiLineTally& tally, TextEncoding encoding);

}  // namespace sf
