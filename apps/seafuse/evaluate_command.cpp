// `seafuse evaluate`'s command line: built into the program itself, which runs it
// without loading the rest of the commands (main.cpp), and into those commands'
// library, so that `seafuse --help` lists it with the others.

#include <cstdio>
#include <memory>

#include "cli/evaluate.hpp"
#include "commands.hpp"

namespace seafuse_app {

Command add_evaluate(CLI::App& app, std::string& log_level) {
  auto* cmd = app.add_subcommand("evaluate", "Run a vessel's filters over a dataset folder (CSV) and score them");
  auto o = std::make_shared<sf::EvaluateOptions>();
  auto imu_stamp = std::make_shared<std::string>("end");
  cmd->add_option("vessel", o->vessel, "Vessel YAML file (filters and their params)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--dataset", o->dataset, "Folder in the dataset layout (docs/dataset-format.md)")
      ->required()
      ->check(CLI::ExistingDirectory);
  cmd->add_option("--filter", o->filter, "Only this filter");
  cmd->add_option("--log-level", log_level, "debug (every rejected measurement), info, warn or error")
      ->check(log_levels());
  cmd->add_flag("--json", o->json, "One JSON object per filter");
  cmd->add_option("--map", o->maps, "Attribute a stream to a sensor: imu|gps|mag|heading=<sensor>");
  cmd->add_option("--gps-velocity-sigma", o->gps_velocity_sigma_mps,
                  "1σ per axis (m/s) of gps.csv velocities where it has no sigma_vel_mps column")
      ->default_val(0.1)
      ->check(CLI::PositiveNumber);
  cmd->add_option("--imu-stamp", *imu_stamp,
                  "What an imu.csv row's time marks in the interval its values cover: end (seafuse's "
                  "convention) or start (a simulator integrating forward)")
      ->check(CLI::IsMember({"end", "start"}))
      ->default_val("end");
  cmd->add_option("--trajectory", o->trajectory_dir, "Write each filter's scored states to DIR/<filter>.csv");
  cmd->add_option("--window", o->window, "Score only t0:t1, seconds from the dataset's start");
  cmd->add_option("--outages", o->outages,
                  "N:S — remove the GPS in N windows of S seconds spread over the scored span, score inside them");
  cmd->add_flag("--smooth", o->smooth,
                "Also smooth each GPS/INS filter's pass (Rauch–Tung–Striebel) and score it as <filter>_smoothed");
  return {cmd, [o, imu_stamp] {
            o->imu_stamp_at_start = *imu_stamp == "start";
            return sf::evaluate_dataset(*o, stdout);
          }};
}

}  // namespace seafuse_app
