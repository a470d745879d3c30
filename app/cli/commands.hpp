#pragma once
// Every `gac` subcommand, one registrar each (defined in app/cli/commands/*.cpp).

#include "app/cli/command.hpp"

namespace gac::cli {

/// The registrars in the order `gac --help` lists them.
const std::vector<CommandRegistrar>& allCommands();

}  // namespace gac::cli
