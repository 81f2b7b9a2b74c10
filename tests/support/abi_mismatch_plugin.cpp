// A library that declares itself a seafuse plugin for another SDK ABI.

#include <cstdint>

#include "sf/abi.hpp"

extern "C" __attribute__((visibility("default"))) std::uint32_t sf_plugin_abi_version() { return sf::kAbiVersion + 1; }
extern "C" __attribute__((visibility("default"))) const void* sf_plugin_descriptor() { return nullptr; }
