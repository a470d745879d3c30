#pragma once
// How a `gac` subcommand plugs into the CLI: it adds itself to the app and, when run,
// stores its exit code (0 success, 1 invalid input or failure, 2 usage).

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace gac::cli {

struct CommandContext {
  int exit_code = 0;
  std::vector<std::string> arguments;  // argv as given, for commands that record how they were run
};

using CommandRegistrar = void (*)(CLI::App& app, CommandContext& context);

}  // namespace gac::cli
