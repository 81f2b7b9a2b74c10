#pragma once

#include <string>

namespace sf {

/// Log lines go to stderr ("[time] [level] message"), so stdout stays for data.
void setup_logging(const std::string& level);

}  // namespace sf
