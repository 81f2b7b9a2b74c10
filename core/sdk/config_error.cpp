#include "sf/config_error.hpp"

namespace sf {

ConfigError::ConfigError(const SourceMark& where, const std::string& message)
    : std::runtime_error(where.file + ":" + std::to_string(where.line) + ":" + std::to_string(where.column) + ": " +
                         message),
      where_(where),
      message_(message) {}

}  // namespace sf
