#include "output/georeferenced_sample.hpp"

#include <cmath>
#include <utility>

namespace sf {

std::string_view layer_name(SurveyRecord record) {
  switch (record) {
    case SurveyRecord::water_quality: return "samples";
    case SurveyRecord::sounding: return "soundings";
    case SurveyRecord::quantity: return "quantities";
  }
  return "samples";
}

std::string sample_flags_text(std::uint32_t flags) {
  static constexpr std::pair<SampleFlag, const char*> kNames[] = {{kSampleNoFix, "no_fix"},
                                                                  {kSampleExtrapolated, "extrapolated"},
                                                                  {kSampleDeadReckoning, "dead_reckoning"},
                                                                  {kSampleNoAttitude, "no_attitude"},
                                                                  {kSampleStateGap, "state_gap"}};
  std::string s;
  for (const auto& [bit, name] : kNames)
    if (flags & bit) {
      // Appended piece by piece: GCC 12 warns (-Wrestrict, a false positive) on "|" + std::string.
      if (!s.empty()) s += '|';
      s += name;
    }
  return s;
}

double record_depth_m(const GeoreferencedSample& s) {
  double below_transducer = std::nan("");
  for (const auto& p : s.parameters) {
    if (p.name == "depth" && p.unit == "m") return p.value;
    if (p.name == "depth_below_transducer") below_transducer = p.value;
  }
  return below_transducer;
}

IhoOrder iho_s44_order_of(const GeoreferencedSample& s) { return iho_s44_order(s.h95_m, record_depth_m(s)); }

}  // namespace sf
