#pragma once
// DDS participants restricted to the interfaces the vessel file allows.

#include <memory>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>

#include "config/participant_config.hpp"

namespace sf {

/// Deletes the participant (and everything it created) on destruction.
struct ParticipantDeleter {
  void operator()(eprosima::fastdds::dds::DomainParticipant* p) const;
};
using ParticipantPtr = std::unique_ptr<eprosima::fastdds::dds::DomainParticipant, ParticipantDeleter>;

/// Throws std::runtime_error with the reason when the participant cannot be made.
/// `listener` (optional) hears discovery from the very first announcement.
ParticipantPtr make_participant(const DdsParticipantOptions& options,
                                eprosima::fastdds::dds::DomainParticipantListener* listener = nullptr);

}  // namespace sf
