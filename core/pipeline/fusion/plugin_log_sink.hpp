#pragma once
// Routes a plugin's log lines into spdlog, prefixed with its instance name.

#include <string>

#include <spdlog/spdlog.h>

#include "sf/plugin_log.hpp"

namespace sf {

class PluginLogSink : public PluginLog {
 public:
  explicit PluginLogSink(std::string prefix) : prefix_(std::move(prefix)) {}
  void log(LogLevel level, std::string_view message) override {
    static constexpr spdlog::level::level_enum kLevels[] = {spdlog::level::debug, spdlog::level::info,
                                                            spdlog::level::warn, spdlog::level::err};
    spdlog::log(kLevels[static_cast<int>(level)], "{}: {}", prefix_, message);
  }

 private:
  std::string prefix_;
};

}  // namespace sf
