// `gac`: the headless command-line front end of the Genetic Animation Creator.

#include <exception>
#include <iostream>

#include "app/cli/commands.hpp"

namespace {

int run(int argc, char** argv) {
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

}  // namespace

// A command's own errors are messages and exit codes; an exception reaching here (out of
// memory, a filesystem error no command expected) is reported the same way, never an abort.
int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::exception& error) {
    std::cerr << "gac: error: " << error.what() << "\n";
    return 1;
  }
}
