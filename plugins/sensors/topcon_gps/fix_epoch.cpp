#include "fix_epoch.hpp"

#include <algorithm>
#include <string>

namespace sf {

void FixEpoch::note(std::string_view tag, TimeNs t_receive_ns) {
  last_receive_ns_ = t_receive_ns;
  tag = tag.substr(0, kTagLength);
  for (std::size_t i = 0; i < tag_count_; ++i)
    if (tags_[i].view() == tag) return;
  if (tag_count_ == kMaxTags) return;
  Tag& slot = tags_[tag_count_++];
  std::copy(tag.begin(), tag.end(), slot.text.begin());
  slot.length = tag.size();
}

std::string FixEpoch::sources() const {
  std::string out;
  for (std::size_t i = 0; i < tag_count_; ++i) {
    if (i) out += ' ';
    out += tags_[i].view();
  }
  return out;
}

void FixEpoch::add_position(const nmea_gps::PositionReport& r, std::string_view tag) {
  const int rank = static_cast<int>(r.sentence);
  const bool combined = tag.starts_with("GN");
  if (!position_ || rank < static_cast<int>(position_->sentence) ||
      (rank == static_cast<int>(position_->sentence) && combined && !position_combined_)) {
    position_ = r;
    position_combined_ = combined;
  }
  // A field from the best sentence that has it (a tie keeps the first).
  if (r.altitude_msl_m && rank < altitude_rank_) {
    altitude_rank_ = rank;
    altitude_msl_m_ = r.altitude_msl_m;
    separation_m_ = r.geoid_separation_m;
  }
  if ((r.satellites || r.hdop) && rank < satellites_rank_) {
    satellites_rank_ = rank;
    satellites_ = r.satellites;
    hdop_ = r.hdop;
  }
}

}  // namespace sf
