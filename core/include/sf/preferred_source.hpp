#pragma once
/// @file
/// Which of several sentence types carrying the same quantity produces
/// measurements. A device often sends one reading in two or three sentences (a
/// sounder's DPT and DBT, a log's VBW and VHW); taking each would count the
/// reading that many times in a filter. One type is chosen: the configured one,
/// or ("auto") the most preferred type seen so far — a more preferred type takes
/// over from the moment it appears, and a chosen type silent for a while gives
/// way to the type that still arrives.

#include <optional>

#include "sf/time.hpp"

namespace sf {

/// `Source`: an enum whose order is the order of preference (the first preferred).
template <class Source>
class PreferredSource {
 public:
  /// `configured`: the one type to use, or nullopt for auto; `silent_after_ns`: how
  /// long (receive time) auto waits for the chosen type before giving way.
  PreferredSource(std::optional<Source> configured, TimeNs silent_after_ns)
      : configured_(configured), chosen_(configured), silent_after_ns_(silent_after_ns) {}

  /// A reading of type `source` arrived at `t_receive_ns`: true if it is the one to use.
  bool take(Source source, TimeNs t_receive_ns) {
    if (!configured_) {
      const bool silent = chosen_ && t_receive_ns - chosen_seen_ns_ > silent_after_ns_;
      if (!chosen_ || source < *chosen_ || silent) chosen_ = source;
    }
    if (chosen_ != source) return false;
    chosen_seen_ns_ = t_receive_ns;
    return true;
  }

  /// The type in use; nullopt while auto has seen none.
  std::optional<Source> chosen() const { return chosen_; }

 private:
  std::optional<Source> configured_;
  std::optional<Source> chosen_;
  TimeNs silent_after_ns_;
  TimeNs chosen_seen_ns_ = 0;
};

}  // namespace sf
