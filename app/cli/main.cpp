// `gac`: the headless command-line front end of the Genetic Animation Creator.

#include <iostream>

#include "app/cli/commands.hpp"

int main(int argc, char** argv) {
  CLI::App app{"GAC, the Genetic Animation Creator: evolve physically simulated character animations"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "gac 0.1.0");
  gac::cli::CommandContext context;
  context.arguments.assign(argv, argv + argc);
  for (auto registrar : gac::cli::allCommands()) registrar(app, context);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return 2;  // usage error
  }
  return context.exit_code;
}
