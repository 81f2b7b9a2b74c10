#include "smooth/smoothed_states.hpp"

#include <cstdlib>
#include <stdexcept>

#include <spdlog/spdlog.h>

#include "config/vessel_config.hpp"

namespace sf {

ScratchFolder::ScratchFolder(std::filesystem::path parent) {
  if (parent.empty()) parent = std::filesystem::temp_directory_path();
  std::string pattern = (parent / "seafuse-smooth-XXXXXX").string();
  if (mkdtemp(pattern.data()) == nullptr) throw std::runtime_error(pattern + ": cannot create a scratch folder");
  path_ = pattern;
}

ScratchFolder::~ScratchFolder() {
  std::error_code ignored;
  std::filesystem::remove_all(path_, ignored);
}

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
