#include "fix_epoch.hpp"

namespace sf {

void FixEpoch::note(std::string_view tag, TimeNs t_receive_ns) {
  last_receive_ns_ = t_receive_ns;
  if (sources_.find(tag) != std::string::npos) return;
  if (!sources_.empty()) sources_ += ' ';
  sources_ += tag;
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
