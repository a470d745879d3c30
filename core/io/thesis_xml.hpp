#pragma once
// The three files of the thesis' appendix A, each read from / written to a tinyxml2
// document element for element. Extensions (docs/file-formats.md) are extra elements and
// attributes that the thesis' reader would ignore.

#include <tinyxml2.h>

#include "core/io/xml_support.hpp"
#include "core/model/project.hpp"

namespace gac::io {

inline constexpr const char* kStructureFileName = "Structure.xml";
inline constexpr const char* kPhenotypeFileName = "Phenotype.xml";
inline constexpr const char* kApplicationInputsFileName = "Application_inputs.xml";

/// Reads <Structure> (appendix A.1) into `structure`.
void readStructureXml(ElementReader& root, Structure& structure);
/// Writes `structure` as a Structure.xml document.
void writeStructureXml(const Structure& structure, tinyxml2::XMLDocument& document);

/// Reads <Phenotype> (appendix A.2) into `task`.
void readPhenotypeXml(ElementReader& root, Task& task);
/// Writes `task` as a Phenotype.xml document.
void writePhenotypeXml(const Task& task, tinyxml2::XMLDocument& document);

/// Reads <Application_inputs> (appendix A.3): evolution settings plus our extensions
/// (project name, scene physics, editor view).
void readApplicationInputsXml(ElementReader& root, Project& project);
/// Writes the evolution settings, scene, view and name as an Application_inputs.xml document.
void writeApplicationInputsXml(const Project& project, tinyxml2::XMLDocument& document);

}  // namespace gac::io
