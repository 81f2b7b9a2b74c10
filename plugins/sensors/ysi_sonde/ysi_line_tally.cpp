#include "ysi_line_tally.hpp"

#include <algorithm>

namespace sf {

namespace {

constexpr std::size_t kQuotedChars = 60;

void append(std::string& out, std::uint64_t n, std::string_view what) {
  if (n == 0) return;
  if (!out.empty()) out += ", ";
  out += std::to_string(n) + " " + std::string(what);
}

std::pair<std::string, std::uint64_t> most_common(const YsiLineTally& tally) {
  const auto it = std::max_element(tally.rejected.begin(), tally.rejected.end(),
                                   [](const auto& a, const auto& b) { return a.second < b.second; });
  return {it->first, it->second};
}

std::uint64_t rejected_for(const YsiLineTally& tally, std::string_view reason) {
  const auto it = tally.rejected.find(reason);
  return it == tally.rejected.end() ? 0 : it->second;
}

}  // namespace

void YsiLineTally::reject(std::string_view reason) {
  const auto it = rejected.find(reason);
  if (it == rejected.end()) {
    rejected.emplace(std::string(reason), 1);
  } else {
    ++it->second;
  }
}

void YsiLineTally::text(std::string_view line) {
  ++text_lines;
  if (first_text_line.empty()) first_text_line = std::string(line.substr(0, kQuotedChars));
}

std::uint64_t YsiLineTally::rejected_lines() const {
  std::uint64_t n = 0;
  for (const auto& [reason, count] : rejected) n += count;
  return n;
}

std::uint64_t YsiLineTally::lines() const {
  return sample_lines + header_lines + preamble_lines + rule_lines + stabilizing_lines + text_lines + rejected_lines();
}

std::string summary(const YsiLineTally& tally) {
  std::string parts;
  append(parts, tally.sample_lines, "samples");
  append(parts, tally.header_lines, "header");
  append(parts, tally.preamble_lines, "file preamble");
  append(parts, tally.rule_lines, "rules");
  append(parts, tally.stabilizing_lines, "countdown");
  append(parts, tally.text_lines, "text not read");
  std::string out = std::to_string(tally.lines()) + " lines: " + (parts.empty() ? "none" : parts);
  if (!tally.rejected.empty()) {
    std::string reasons;
    for (const auto& [reason, count] : tally.rejected) append(reasons, count, reason);
    out += "; rejected: " + reasons;
  }
  return out;
}

std::optional<std::string> no_sample_hint(const YsiLineTally& tally, TextEncoding encoding) {
  if (tally.sample_lines > 0 || tally.lines() == 0) return std::nullopt;
  if (const auto n = rejected_for(tally, "NUL bytes in line"); n > 0)
    return "the lines hold NUL bytes: the file is in an encoding seafuse does not read "
           "(ASCII, Latin-1, UTF-8 and UTF-16 are read); re-export it as CSV";
  if (const auto n = rejected_for(tally, "data line before any header"); n > 0) {
    std::string hint = std::to_string(n) +
                       " data lines came before any header seafuse recognised: set `columns` "
                       "in the vessel file, or check the file's header";
    if (!tally.first_text_line.empty()) hint += " (the first line not read: \"" + tally.first_text_line + "\")";
    return hint;
  }
  if (tally.rejected_lines() > 0) {
    const auto [reason, count] = most_common(tally);
    return "every data line was rejected, most often for \"" + reason + "\" (" + std::to_string(count) +
           " lines); docs/ysi-sonde.md says what each reason means";
  }
  if (tally.header_lines > 0) return "a header but no data lines: the file holds no samples";
  std::string hint = "no line looked like a YSI header or sample";
  if (encoding == TextEncoding::utf16le || encoding == TextEncoding::utf16be)
    hint += " (read as " + std::string(to_string(encoding)) + ")";
  if (!tally.first_text_line.empty()) hint += "; the first line: \"" + tally.first_text_line + "\"";
  return hint +
         ". seafuse reads the 6-series output, EcoWatch CSV and KorEXO CSV "
         "(docs/ysi-sonde.md §4)";
}

}  // namespace sf
