#pragma once
// The subcommands of `seafuse`: each adds itself to the command line with its
// options and returns what runs it once the line is parsed.

#include <functional>

#include <CLI/CLI.hpp>

namespace seafuse_app {

/// Runs a parsed subcommand; returns the exit status.
using Action = std::function<int()>;

struct Command {
  CLI::App* app;
  Action action;
};

/// The values --log-level takes.
inline CLI::IsMember log_levels() { return CLI::IsMember({"debug", "info", "warn", "error"}); }

/// `log_level` is shared by the commands that take --log-level.
Command add_run(CLI::App& app, std::string& log_level);
Command add_sim(CLI::App& app);
Command add_decode(CLI::App& app);
Command add_import_sonde(CLI::App& app);
Command add_evaluate(CLI::App& app, std::string& log_level);
Command add_report(CLI::App& app);
Command add_smooth(CLI::App& app);
Command add_calibrate(CLI::App& app);
Command add_collect(CLI::App& app);  // collect_command.cpp
// The DDS bus tools (bus_commands.cpp).
Command add_topics(CLI::App& app);
Command add_record(CLI::App& app);
Command add_echo(CLI::App& app);

}  // namespace seafuse_app
