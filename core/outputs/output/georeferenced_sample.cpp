#include "output/georeferenced_sample.hpp"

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

}  // namespace sf
