#pragma once
// gac-editor's main loop: platform and ImGui set-up, one frame after another (input,
// panels, 3-D view, UI, screenshots), scripted input and the outputs at exit.

#include "editor/app/editor_options.hpp"

namespace gac::editor {

/// Exit codes of gac-editor.
enum EditorExitCode { kExitOk = 0, kExitFailure = 1, kExitUsage = 2, kExitScriptFailed = 3 };

/// Runs the editor until the user quits, the frames run out or the script ends; the exit code.
int runEditor(const EditorOptions& options);

}  // namespace gac::editor
