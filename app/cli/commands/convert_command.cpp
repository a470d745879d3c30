// `gac convert IN OUT`: between the native .gac.json file and the thesis folder
// (Structure.xml, Phenotype.xml, Application_inputs.xml), either way. OUT ending in
// .gac.json is written as JSON, anything else as a thesis folder (created if missing).

#include <iostream>
#include <memory>
#include <string>

#include "app/cli/command.hpp"
#include "core/io/project_files.hpp"

namespace gac::cli {

namespace {

int convert(const std::string& in, const std::string& out) {
  const Result<Project> loaded = io::loadProject(in);
  std::cerr << loaded.diagnostics().toString();
  if (!loaded.ok()) {
    std::cerr << in << ": not converted: the project is invalid\n";
    return 1;
  }
  const bool to_json = io::isProjectJsonPath(out);
  const Diagnostics written =
      to_json ? io::saveProjectJson(loaded.value(), out) : io::saveThesisFolder(loaded.value(), out);
  std::cerr << written.toString();
  if (written.hasErrors()) return 1;
  std::cout << "wrote " << out << (to_json ? " (JSON project)" : " (thesis folder: Structure.xml, Phenotype.xml, Application_inputs.xml)")
            << "\n";
  return 0;
}

}  // namespace

void registerConvertCommand(CLI::App& app, CommandContext& context) {
  struct Options {
    std::string in;
    std::string out;
  };
  auto options = std::make_shared<Options>();
  CLI::App* command = app.add_subcommand(
      "convert", "Convert a project between a .gac.json file and a thesis folder (either way)");
  command->add_option("IN", options->in, "a .gac.json file, a folder holding one, or a thesis folder")->required();
  command->add_option("OUT", options->out, "NAME.gac.json to write JSON; any other path is written as a thesis folder")
      ->required();
  command->callback([options, &context] { context.exit_code = convert(options->in, options->out); });
}

}  // namespace gac::cli
