#pragma once
// The outputs of one DDS link: one writer per topic of outputs.dds[].topics.

#include <memory>
#include <string>
#include <vector>

#include <fastdds/dds/domain/DomainParticipant.hpp>

#include "config/dds_config.hpp"
#include "output/output.hpp"

namespace sf {

/// Every topic of `link` except diagnostics (published by the runtime itself).
std::vector<std::unique_ptr<Output>> make_dds_outputs(const DdsLinkConfig& link,
                                                      eprosima::fastdds::dds::DomainParticipant& participant,
                                                      const std::string& vessel);

}  // namespace sf
