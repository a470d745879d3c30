// `gac-editor`: the Genetic Animation Creator's editor window.

#include <iostream>
#include <string>
#include <vector>

#include "editor/app/editor_app.hpp"

int main(int argc, char** argv) {
  std::vector<std::string> arguments(argv + 1, argv + argc);
  std::string error;
  auto options = gac::editor::parseEditorOptions(arguments, error);
  if (!options) {
    std::cerr << "gac-editor: " << error << "\n" << gac::editor::editorUsage();
    return gac::editor::kExitUsage;
  }
  if (options->show_help) {
    std::cout << gac::editor::editorUsage();
    return gac::editor::kExitOk;
  }
  return gac::editor::runEditor(*options);
}
