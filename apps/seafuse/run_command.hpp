#pragma once
// What every command does with an error it throws: a vessel file's or a plugin's
// error is printed as it is (it names the file) with exit status 2; anything else
// is printed after "seafuse:" with status 1.

#include <cstdio>
#include <exception>

#include <fmt/format.h>

#include "commands.hpp"
#include "plugins/plugin_loader.hpp"
#include "sf/config_error.hpp"

namespace seafuse_app {

inline constexpr int kExitConfigError = 2;

inline int run_reporting_errors(const Action& action) {
  try {
    return action();
  } catch (const sf::ConfigError& e) {
    fmt::print(stderr, "{}\n", e.what());
    return kExitConfigError;
  } catch (const sf::PluginLoadError& e) {
    fmt::print(stderr, "{}\n", e.what());
    return kExitConfigError;
  } catch (const std::exception& e) {
    fmt::print(stderr, "seafuse: {}\n", e.what());
    return 1;
  }
}

}  // namespace seafuse_app
