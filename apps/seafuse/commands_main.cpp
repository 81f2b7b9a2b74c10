// Every command of `seafuse` but evaluate, in a library the program loads when
// one of them is asked for (main.cpp): they bring DDS, GDAL and their hundred
// shared libraries, which evaluate does not need.

#include <string>
#include <vector>

#include "cli/logging.hpp"
#include "commands.hpp"
#include "run_command.hpp"

extern "C" __attribute__((visibility("default"))) int seafuse_commands_main(int argc, char** argv) {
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
                                      add_report(app),
                                      add_smooth(app),
                                      add_calibrate(app),
                                      add_collect(app)};
  CLI11_PARSE(app, argc, argv);

  for (const Command& c : commands) {
    if (!c.app->parsed()) continue;
    // run sets up logging from the vessel file's log.level.
    if (c.app != run.app) sf::setup_logging(log_level.empty() ? "info" : log_level);
    return run_reporting_errors(c.action);
  }
  return 0;
}
