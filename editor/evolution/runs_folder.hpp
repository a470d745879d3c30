#pragma once
// Where a document's runs go: the Runs folder field of the Run tab, shown before the first
// Start. Each Start makes a new run directory in it, `<YYYYmmdd-HHMMSS>-seed<seed>`. By default
// the folder is beside the document, `<document folder>/<name>.runs`; a folder the user
// chooses is remembered per document in the editor's settings (CONFIG_DIR/run-folders.txt,
// one `DOCUMENT<tab>FOLDER` line each), not in the document, which may be a shared sample.

#include <filesystem>
#include <string>

#include "editor/editor_state.hpp"

namespace gac::editor {

/// The folder the document's relative paths start from (untitled: the working directory).
std::filesystem::path documentFolder(const EditorState& state);
/// `<document folder>/<name>.runs` (untitled: `runs/untitled` in the user directory, or
/// `gac-runs/untitled` in the system's temporary directory when there is none).
std::string defaultRunsFolder(const EditorState& state);
/// The folder the next Start writes its run directory in: the chosen one, else the default.
std::string runsFolder(const EditorState& state);
/// A new run directory in runsFolder(), named for now and the seed (never an existing one).
std::string newRunDirectory(const EditorState& state);
/// Sets the runs folder to `typed` (relative: to the document's folder; "" or the default: the
/// default) and remembers it for the document when it has a path and there is a config directory.
void chooseRunsFolder(EditorState& state, const std::string& typed);
/// The remembered runs folder of the document just opened or made (none: the default).
void loadRunsFolder(EditorState& state);
/// Remembers the runs folder chosen for the document (state.runs_folder) for its path as it is
/// now; the default (or none) forgets it. After Save As the runs go on to the folder chosen for
/// the document (one typed while it was untitled too), and a document on the default gets the
/// default beside its new file.
void rememberRunsFolder(EditorState& state);

}  // namespace gac::editor
