#include "evaluation/accuracy_table.hpp"

#include <fmt/format.h>

namespace sf {

namespace {

std::string or_dash(bool known, const std::string& text) { return known ? text : std::string("-"); }

}  // namespace

std::vector<std::string> accuracy_table(const ErrorTable& filters, const ErrorTable& sensors,
                                        const std::vector<std::string>& never_aligned) {
  std::vector<std::string> lines;
  lines.push_back(fmt::format("{:<16} {:>9} {:>9} {:>10} {:>7} {:>7} {:>8} {:>13} {:>9} {:>9}", "source", "horiz RMS",
                              "vert RMS", "vel RMS", "roll", "pitch", "heading", "outage drift", "in 95% ⌀",
                              "NEES ok"));
  for (const auto& [name, e] : filters) {
    const bool att = e.attitude_count > 0, hdg = e.heading_count > 0, vel = e.velocity_count > 0;
    lines.push_back(fmt::format(
        "{:<16} {:>7.2f} m {:>7.2f} m {:>10} {:>7} {:>7} {:>8} {:>13} {:>8.1f}% {:>9}", name, e.horizontal_rms_m(),
        e.vertical_rms_m(), or_dash(vel, fmt::format("{:.3f} m/s", e.velocity_rms_mps())),
        or_dash(att, fmt::format("{:.2f}°", e.roll_rms_deg())), or_dash(att, fmt::format("{:.2f}°", e.pitch_rms_deg())),
        or_dash(hdg, fmt::format("{:.2f}°", e.heading_rms_deg())),
        or_dash(e.outage_states > 0, fmt::format("{:.1f} m", e.max_outage_drift_m)), 100 * e.inside_95_fraction(),
        or_dash(e.nees_count > 0, fmt::format("{:.1f}%", 100 * e.nees_in_band_fraction()))));
  }
  for (const auto& name : never_aligned) lines.push_back(fmt::format("{:<16} never aligned: no state to score", name));
  std::string middles;
  for (const auto& [name, e] : filters)
    if (e.mid_outage_states > 0)
      middles += fmt::format("{}{} {:.2f} m", middles.empty() ? "" : ", ", name, e.mid_outage_rms_m());
  if (!middles.empty()) lines.push_back("horizontal RMS within 1 s of the outages' middles: " + middles);
  for (const auto& [name, e] : sensors) {
    lines.push_back(fmt::format("{:<16} {:>7.2f} m {:>7.2f} m {:>10} {:>7} {:>7} {:>8} {:>13} {:>8.1f}% {:>9}",
                                "raw " + name, e.horizontal_rms_m(), e.vertical_rms_m(), "-", "-", "-", "-", "-",
                                100 * e.inside_95_fraction(), "-"));
  }
  return lines;
}

nlohmann::json accuracy_json(const ErrorTable& filters, const ErrorTable& sensors,
                             const std::vector<std::string>& never_aligned) {
  const ErrorStats raw = sensors.empty() ? ErrorStats{} : sensors.begin()->second;
  const auto known = [](bool k, double v) { return k ? nlohmann::json(v) : nlohmann::json(); };
  nlohmann::json out = nlohmann::json::array();
  for (const auto& [name, e] : filters) {
    out.push_back({{"filter", name},
                   {"aligned", true},
                   {"states_scored", e.count},
                   {"horizontal_rms_m", e.horizontal_rms_m()},
                   {"vertical_rms_m", e.vertical_rms_m()},
                   {"max_horizontal_error_m", e.max_horizontal_m},
                   {"velocity_rms_mps", known(e.velocity_count > 0, e.velocity_rms_mps())},
                   {"roll_rms_deg", known(e.attitude_count > 0, e.roll_rms_deg())},
                   {"pitch_rms_deg", known(e.attitude_count > 0, e.pitch_rms_deg())},
                   {"heading_rms_deg", known(e.heading_count > 0, e.heading_rms_deg())},
                   {"outage_states", e.outage_states},
                   {"max_outage_drift_m", known(e.outage_states > 0, e.max_outage_drift_m)},
                   {"outage_horizontal_rms_m", known(e.outage_states > 0, e.outage_rms_m())},
                   {"outage_inside_95_fraction", known(e.outage_states > 0, e.outage_inside_95_fraction())},
                   {"mid_outage_horizontal_rms_m", known(e.mid_outage_states > 0, e.mid_outage_rms_m())},
                   {"inside_95_fraction", e.inside_95_fraction()},
                   {"nees_in_band_fraction", known(e.nees_count > 0, e.nees_in_band_fraction())},
                   {"nees_above_band_fraction", known(e.nees_count > 0, e.nees_above_band_fraction())},
                   {"raw_gps_horizontal_rms_m", raw.horizontal_rms_m()},
                   {"raw_gps_vertical_rms_m", raw.vertical_rms_m()},
                   {"raw_gps_inside_95_fraction", raw.inside_95_fraction()}});
  }
  for (const auto& name : never_aligned) out.push_back({{"filter", name}, {"aligned", false}, {"states_scored", 0}});
  return out;
}

}  // namespace sf
