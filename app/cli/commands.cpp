#include "app/cli/commands.hpp"

namespace gac::cli {

// Add one line per subcommand (declare its registrar here too).
void registerBenchGaCommand(CLI::App& app, CommandContext& context);
void registerSimulateCommand(CLI::App& app, CommandContext& context);
void registerBenchSimCommand(CLI::App& app, CommandContext& context);
void registerEvolveCommand(CLI::App& app, CommandContext& context);
void registerReplayCommand(CLI::App& app, CommandContext& context);

const std::vector<CommandRegistrar>& allCommands() {
  static const std::vector<CommandRegistrar> commands = {
      registerBenchGaCommand,
      registerSimulateCommand,
      registerBenchSimCommand,
      registerEvolveCommand,
      registerReplayCommand,
  };
  return commands;
}

}  // namespace gac::cli
