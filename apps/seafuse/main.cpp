// seafuse: the command-line front end. Thin: parse arguments, call the library.

#include <cstdio>
#include <vector>

#include <fmt/format.h>

#include "cli/logging.hpp"
#include "commands.hpp"
#include "plugins/plugin_loader.hpp"
#include "sf/config_error.hpp"

namespace {

constexpr int kExitConfigError = 2;

}  // namespace

int main(int argc, char** argv) {
  using namespace seafuse_app;
  CLI::App app{"seafuse: sensor fusion for autonomous survey vessels", "seafuse"};
  app.set_version_flag("--version", std::string("seafuse ") + SEAFUSE_VERSION);
  app.require_subcommand(1);

  std::string log_level;
  const Command run = add_run(app, log_level);
  const std::vector<Command> commands{run,
                                      add_sim(app),
                                      add_topics(app),
                                      add_record(app),
                                      add_echo(app),
                                      add_decode(app),
                                      add_import_sonde(app),
                                      add_evaluate(app, log_level),
                                      add_report(app)};
  CLI11_PARSE(app, argc, argv);

  try {
    for (const Command& c : commands) {
      if (!c.app->parsed()) continue;
      // run sets up logging from the vessel file's log.level.
      if (c.app != run.app) sf::setup_logging(log_level.empty() ? "info" : log_level);
      return c.action();
    }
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
  return 0;
}
