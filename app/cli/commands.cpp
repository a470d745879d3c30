#include "app/cli/commands.hpp"

namespace gac::cli {

// Add one line per subcommand (declare its registrar here too).

const std::vector<CommandRegistrar>& allCommands() {
  static const std::vector<CommandRegistrar> commands = {
  };
  return commands;
}

}  // namespace gac::cli
