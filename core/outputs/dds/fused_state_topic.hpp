#pragma once
// The fused-state topic: conversion between sf::FusedState and the IDL type.

#include <string>

#include "FusedState.h"
#include "FusedStatePubSubTypes.h"
#include "dds/topic.hpp"
#include "sf/fused_state.hpp"

namespace sf {

/// The IDL form of a state.
msg::FusedState to_message(const FusedState& state, const std::string& vessel);
/// Back from the IDL form; `filter` views the message's string.
FusedState from_message(const msg::FusedState& message);

using FusedStateWriter = TopicWriter<msg::FusedState, msg::FusedStatePubSubType>;
using FusedStateReader = TopicReader<msg::FusedState, msg::FusedStatePubSubType>;

}  // namespace sf
