// seafuse: the command-line front end. Thin: parse arguments, call the library.
//
// `seafuse evaluate` runs here, linked only with what it needs. Every other
// command is in libseafuse_commands.so (commands_main.cpp), loaded when asked
// for: DDS, GDAL and the libraries they pull in cost 60 ms and 44 MiB before
// main() even starts, most of evaluate's time and memory on a short dataset.

#include <dlfcn.h>

#include <filesystem>
#include <string>
#include <string_view>

#include <fmt/format.h>
#include <boost/dll/runtime_symbol_info.hpp>

#include "cli/logging.hpp"
#include "commands.hpp"
#include "run_command.hpp"

namespace {

int evaluate_main(int argc, char** argv) {
  using namespace seafuse_app;
  CLI::App app{"seafuse: sensor fusion for autonomous survey vessels", "seafuse"};
  app.require_subcommand(1);
  std::string log_level;
  const Command evaluate = add_evaluate(app, log_level);
  CLI11_PARSE(app, argc, argv);
  sf::setup_logging(log_level.empty() ? "info" : log_level);
  return run_reporting_errors(evaluate.action);
}

// The library sits in ../lib/seafuse beside the plugins' folder, in the build
// tree and once installed.
int commands_main(int argc, char** argv) {
  const std::filesystem::path exe(boost::dll::program_location().string());
  const std::filesystem::path library =
      (exe.parent_path() / ".." / "lib" / "seafuse" / "libseafuse_commands.so").lexically_normal();
  void* handle = ::dlopen(library.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr) {
    fmt::print(stderr, "seafuse: cannot load its commands: {}\n", ::dlerror());
    return 1;
  }
  using Main = int (*)(int, char**);
  auto* main = reinterpret_cast<Main>(::dlsym(handle, "seafuse_commands_main"));
  if (main == nullptr) {
    fmt::print(stderr, "seafuse: {}: no seafuse_commands_main\n", library.string());
    return 1;
  }
  return main(argc, argv);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc > 1 && std::string_view(argv[1]) == "evaluate") return evaluate_main(argc, argv);
  return commands_main(argc, argv);
}
