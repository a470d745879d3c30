#pragma once
// How a `gac` subcommand plugs into the CLI: it adds itself to the app and, when run,
// stores its exit code (0 success, 1 invalid input or failure, 2 usage).

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "core/model/enum_names.hpp"

namespace gac::cli {

/// Accepts an optimiser's name as project files spell it (enum_names: "ga", "cmaes").
inline CLI::Validator optimiserName() {
  return CLI::Validator(
      [](const std::string& name) {
        return parseOptimiserKind(name)
                   ? std::string()
                   : "\"" + name + "\" is not an optimiser (" + std::string(optimiserKindNames()) + ")";
      },
      "OPTIMISER");
}

struct CommandContext {
  int exit_code = 0;
  std::vector<std::string> arguments;  // argv as given, for commands that record how they were run
};

using CommandRegistrar = void (*)(CLI::App& app, CommandContext& context);

}  // namespace gac::cli
