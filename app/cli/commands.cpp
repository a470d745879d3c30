#include "app/cli/commands.hpp"

namespace gac::cli {

// Add one line per subcommand (declare its registrar here too).
void registerValidateCommand(CLI::App& app, CommandContext& context);
void registerInfoCommand(CLI::App& app, CommandContext& context);
void registerConvertCommand(CLI::App& app, CommandContext& context);
void registerBenchGaCommand(CLI::App& app, CommandContext& context);
void registerSimulateCommand(CLI::App& app, CommandContext& context);
void registerBenchSimCommand(CLI::App& app, CommandContext& context);
void registerEvolveCommand(CLI::App& app, CommandContext& context);
void registerReplayCommand(CLI::App& app, CommandContext& context);
void registerStudyCommand(CLI::App& app, CommandContext& context);
void registerExportCommand(CLI::App& app, CommandContext& context);

const std::vector<CommandRegistrar>& allCommands() {
  static const std::vector<CommandRegistrar> commands = {
      registerValidateCommand,
      registerInfoCommand,
      registerConvertCommand,
      registerBenchGaCommand,
      registerSimulateCommand,
      registerBenchSimCommand,
      registerEvolveCommand,
      registerReplayCommand,
      registerStudyCommand,
      registerExportCommand,
  };
  return commands;
}

}  // namespace gac::cli
