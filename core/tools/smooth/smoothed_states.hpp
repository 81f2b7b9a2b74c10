#pragma once
// The smoother from the command line's side: asking a GPS/INS filter to keep
// the record of its forward pass, and turning the record into smoothed states
// (plugins/filters/gps_ins_ekf/rts_smoother.hpp does the maths).

#include <filesystem>
#include <functional>

#include "rts_smoother.hpp"
#include "sf/fused_state.hpp"

namespace sf {

struct FilterConfig;

/// Sets a gps_ins_ekf filter's `smoothing.record` to `base`; false (and
/// nothing changed) for a filter of another plugin, which has no smoother.
bool request_smoothing_record(FilterConfig& filter, const std::filesystem::path& base);

/// A folder of its own for a forward pass's record, under `parent` (empty:
/// the system's temporary folder), removed with everything in it.
class ScratchFolder {
 public:
  explicit ScratchFolder(std::filesystem::path parent = {});
  ~ScratchFolder();
  ScratchFolder(const ScratchFolder&) = delete;
  ScratchFolder& operator=(const ScratchFolder&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

/// Smooths the record at `base`, handing each smoothed state to `sink` in
/// time order.
ins::SmootherStats smooth_recorded_survey(const std::filesystem::path& base,
                                          const std::function<void(const FusedState&)>& sink,
                                          const ins::SmootherOptions& options = {});

}  // namespace sf
