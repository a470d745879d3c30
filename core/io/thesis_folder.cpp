// A thesis folder: Structure.xml (required), Phenotype.xml and Application_inputs.xml
// (optional; missing means defaults), read and written as one project.

#include <system_error>

#include "core/io/atomic_write.hpp"
#include "core/io/parsed_project.hpp"
#include "core/io/project_files.hpp"
#include "core/io/thesis_xml.hpp"

namespace gac::io {

namespace {

namespace fs = std::filesystem;

/// Reads one XML file of the folder with `read(root_reader)`; false if it is absent.
template <typename Read>
bool readXmlFile(const fs::path& path, const char* root_name, ParsedProject& parsed, Read read) {
  std::error_code ec;
  if (!fs::exists(path, ec)) return false;
  auto text = readTextFile(path);
  if (!text) {
    parsed.diagnostics.append(text.diagnostics());
    return true;
  }
  Diagnostics file_diagnostics;
  XmlFile file(path.string(), file_diagnostics, parsed.sources);
  tinyxml2::XMLDocument document;
  if (const tinyxml2::XMLElement* root = parseXml(document, text.value(), file, root_name)) {
    ElementReader reader(file, *root);
    read(reader);
  }
  parsed.diagnostics.append(sortedByLine(file_diagnostics));
  return true;
}

/// A document holding the declaration and whatever `write` adds, as text.
template <typename Write>
std::string documentText(Write write) {
  tinyxml2::XMLDocument document;
  document.InsertEndChild(document.NewDeclaration());
  write(document);
  return printDocument(document);
}

}  // namespace

ParsedProject readThesisFolder(const fs::path& folder) {
  ParsedProject parsed;
  Project& project = parsed.project;
  const fs::path structure = folder / kStructureFileName;
  if (!readXmlFile(structure, "Structure", parsed, [&](ElementReader& root) { readStructureXml(root, project.structure); }))
    parsed.diagnostics.error({structure.string(), 0, ""}, "no such file (a thesis folder needs Structure.xml)");
  // Problems with defaults of a missing file point at the folder.
  const fs::path phenotype = folder / kPhenotypeFileName;
  if (!readXmlFile(phenotype, "Phenotype", parsed, [&](ElementReader& root) { readPhenotypeXml(root, project.task); }))
    parsed.sources["/task"] = SourceRef{folder.string(), 0, "default task (no Phenotype.xml)"};
  const fs::path inputs = folder / kApplicationInputsFileName;
  if (!readXmlFile(inputs, "Application_inputs", parsed, [&](ElementReader& root) { readApplicationInputsXml(root, project); }))
    parsed.sources["/evolution"] = SourceRef{folder.string(), 0, "default settings (no Application_inputs.xml)"};
  return parsed;
}

Result<Project> loadThesisFolder(const fs::path& folder) {
  std::error_code ec;
  if (!fs::is_directory(folder, ec)) {
    Diagnostics diagnostics;
    diagnostics.error({folder.string(), 0, ""}, "not a folder");
    return Result<Project>::failure(diagnostics);
  }
  return finishLoading(readThesisFolder(folder));
}

std::vector<std::pair<std::string, std::string>> thesisXmlFiles(const Project& project) {
  return {
      {kStructureFileName, documentText([&](auto& document) { writeStructureXml(project.structure, document); })},
      {kPhenotypeFileName, documentText([&](auto& document) { writePhenotypeXml(project.task, document); })},
      {kApplicationInputsFileName, documentText([&](auto& document) { writeApplicationInputsXml(project, document); })}};
}

Diagnostics saveThesisFolder(const Project& project, const fs::path& folder) {
  Diagnostics diagnostics;
  std::error_code ec;
  fs::create_directories(folder, ec);
  if (ec) {
    diagnostics.error({folder.string(), 0, ""}, "cannot create the folder: " + ec.message());
    return diagnostics;
  }
  for (const auto& [name, text] : thesisXmlFiles(project))
    diagnostics.append(writeFileAtomically(folder / name, text));
  return diagnostics;
}

}  // namespace gac::io
