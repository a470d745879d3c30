#pragma once
// Export animation... as the user drives it: the dialog's choice of format, the export
// started from the chosen file, the video export advanced once per window frame (with
// the progress modal's Cancel) and the folder remembered for next time.

#include <string>

#include "editor/editor_state.hpp"

namespace gac::editor {

/// Opens the export dialog in the last export's folder, the file name following the chosen format.
void openExportDialog(EditorState& state);
/// Exports the shown animation to `path` in the format the name and the dialog's choice
/// ask for; false (with state.error_message) if it failed at once. A video goes on in
/// state.export_job.
bool exportAnimationAction(EditorState& state, const std::string& path);
/// Once per frame, after the panels (the GL context current): advances a video export.
/// Scripted runs render a fixed number of frames per window frame, others for ~25 ms.
void stepAnimationExport(EditorState& state);
/// The progress modal's Cancel.
void cancelAnimationExport(EditorState& state);

}  // namespace gac::editor
