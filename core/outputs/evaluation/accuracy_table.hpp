#pragma once
// The accuracy table printed by `seafuse run` (with outputs.truth) and
// `seafuse evaluate`, as text lines or JSON.

#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "evaluation/truth_evaluator.hpp"

namespace sf {

using ErrorTable = std::map<std::string, ErrorStats, std::less<>>;

/// Fixed-width lines: a header, one row per filter, one per filter that never
/// produced a state (`never_aligned`), one per raw GNSS receiver.
std::vector<std::string> accuracy_table(const ErrorTable& filters, const ErrorTable& sensors,
                                        const std::vector<std::string>& never_aligned = {});

/// One object per filter with the figures by name (units in the names), plus the
/// first raw receiver's horizontal and vertical RMS and inside-95 % share; a
/// filter in `never_aligned` is an object with "aligned": false.
nlohmann::json accuracy_json(const ErrorTable& filters, const ErrorTable& sensors,
                             const std::vector<std::string>& never_aligned = {});

}  // namespace sf
