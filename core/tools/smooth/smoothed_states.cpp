#include "smooth/smoothed_states.hpp"

#include <spdlog/spdlog.h>

#include "config/vessel_config.hpp"

namespace sf {

bool request_smoothing_record(FilterConfig& filter, const std::filesystem::path& base) {
  if (filter.plugin != "gps_ins_ekf") return false;
  if (!filter.params.defined()) filter.params.node = YAML::Node(YAML::NodeType::Map);
  filter.params.node["smoothing"]["record"] = base.string();
  return true;
}

ins::SmootherStats smooth_recorded_survey(const std::filesystem::path& base,
                                          const std::function<void(const FusedState&)>& sink,
                                          const ins::SmootherOptions& options) {
  ins::SmoothingRecordReader record(base);
  for (const auto& t : record.truncations()) spdlog::warn("{}: the whole records before it are smoothed", t);
  return ins::smooth_record(record, options, [&](const ins::SmoothedSample& s) { sink(ins::fused_state_of(s)); });
}

}  // namespace sf
