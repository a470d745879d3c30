// Modal dialogs: a file browser (Open / Save As / Import thesis folder), the unsaved
// changes prompt, the crash recovery offer, error messages and the shortcut reference.

#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <filesystem>
#include <utility>

#include "core/io/project_files.hpp"
#include "editor/evolution/run_actions.hpp"
#include "editor/export/animation_export_job.hpp"
#include "editor/export/export_actions.hpp"
#include "editor/files/autosave.hpp"
#include "editor/files/document_files.hpp"
#include "editor/gui/widgets.hpp"
#include "editor/panels/panels.hpp"
#include "editor/panels/shortcut_rows.hpp"

namespace gac::editor {

namespace {

namespace fs = std::filesystem;

const char* dialogTitle(FileDialogState::Purpose purpose) {
  switch (purpose) {
    case FileDialogState::Purpose::Open: return "Open project###FileDialog";
    case FileDialogState::Purpose::SaveAs: return "Save project as###FileDialog";
    case FileDialogState::Purpose::ImportFolder: return "Import thesis folder###FileDialog";
    case FileDialogState::Purpose::OpenRun: return "Open run directory###FileDialog";
    case FileDialogState::Purpose::ExportAnimation: return "Export animation###FileDialog";
  }
  return "###FileDialog";
}

/// True for the files Export animation... writes (so the user sees what is already there).
bool isExportFile(const fs::path& path) {
  const std::string extension = path.extension().string();
  return extension == ".json" || extension == ".png" || exports::exportFormatFromExtension(path).has_value();
}

/// The export dialog's formats, one radio button each: picking one changes the file's extension.
void drawExportFormats(FileDialogState& dialog) {
  const auto& choices = animationExportChoices();
  ImGui::TextUnformatted("Format:");
  for (std::size_t i = 0; i < choices.size(); ++i) {
    // Files in the first row, pictures and video in the second, under the first button.
    if (i == 5) ImGui::Dummy(ImVec2(0.0f, 0.0f));
    if (i == 0 || i == 5) ImGui::SameLine(70.0f);
    else ImGui::SameLine();
    if (gui::radioButton(animationExportLabel(choices[i]), dialog.export_choice == static_cast<int>(i))) {
      dialog.export_choice = static_cast<int>(i);
      const bool plot = choices[i] == exports::ExportFormat::Plot;
      dialog.file_name = withExportExtension(dialog.file_name.empty() ? (plot ? "fitness" : "animation") : dialog.file_name,
                                             choices[i]);
    }
  }
}

/// True for folders holding the thesis' Structure.xml.
bool isThesisFolder(const fs::path& path) {
  std::error_code error;
  return fs::is_regular_file(path / "Structure.xml", error);
}

/// Save As, then the quit, new or open that the unsaved-changes prompt held up, if any.
void saveAsAndCarryOn(EditorState& state, const std::string& path) {
  if (saveDocument(state, path)) performDocumentAction(state, std::exchange(state.pending_action, {}));
  else state.pending_action = {};
}

void acceptFileDialog(EditorState& state, const fs::path& chosen) {
  FileDialogState& dialog = state.file_dialog;
  switch (dialog.purpose) {
    case FileDialogState::Purpose::Open:
    case FileDialogState::Purpose::ImportFolder:
      requestDocumentAction(state, {PendingDocumentAction::Kind::Open, chosen.string()});
      break;
    case FileDialogState::Purpose::SaveAs: {
      std::string path = chosen.string();
      if (!io::isProjectJsonPath(path)) path += std::string(io::kProjectFileSuffix);
      std::error_code error;
      if (fs::exists(path, error) && fs::path(path).lexically_normal() != fs::path(state.document_path)) {
        dialog.replace_path = path;  // asks first; the dialog stays open behind the question
        return;
      }
      saveAsAndCarryOn(state, path);
      break;
    }
    case FileDialogState::Purpose::OpenRun: openRunAction(state, chosen.string()); break;
    case FileDialogState::Purpose::ExportAnimation: exportAnimationAction(state, chosen.string()); break;
  }
  ImGui::CloseCurrentPopup();
}

/// "X already exists. Replace it?", nested in the Save As dialog (drawn inside it):
/// Replace saves and closes both, Cancel goes back to the dialog for another name.
void drawReplacePrompt(EditorState& state) {
  FileDialogState& dialog = state.file_dialog;
  if (!dialog.replace_path.empty() && !ImGui::IsPopupOpen("Replace file?")) ImGui::OpenPopup("Replace file?");
  if (!ImGui::BeginPopupModal("Replace file?", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
  ImGui::Text("\"%s\" already exists.", fs::path(dialog.replace_path).filename().string().c_str());
  ImGui::Text("Replace it with this document?");
  ImGui::Spacing();
  bool replace = gui::button("Replace", ImVec2(110, 0));
  ImGui::SameLine();
  bool cancel = gui::button("Cancel", ImVec2(110, 0));
  std::string path;
  if (replace || cancel) {
    path = std::exchange(dialog.replace_path, {});
    ImGui::CloseCurrentPopup();
  }
  ImGui::EndPopup();
  if (replace) {
    saveAsAndCarryOn(state, path);
    ImGui::CloseCurrentPopup();  // now the Save As dialog's
  }
}

void drawFileDialog(EditorState& state) {
  FileDialogState& dialog = state.file_dialog;
  if (dialog.requested) {
    ImGui::OpenPopup("###FileDialog");
    dialog.requested = false;
  }
  ImGui::SetNextWindowSize(ImVec2(640, 460), ImGuiCond_Appearing);
  if (!ImGui::BeginPopupModal(dialogTitle(dialog.purpose), nullptr)) return;
  std::error_code error;
  fs::path directory = dialog.directory.empty() ? fs::current_path(error) : fs::path(dialog.directory);
  ImGui::SetNextItemWidth(-1);
  std::string typed_directory = directory.string();
  if (ImGui::InputText("##directory", &typed_directory, ImGuiInputTextFlags_EnterReturnsTrue)) dialog.directory = typed_directory;
  if (gui::button("Up") && directory.has_parent_path()) dialog.directory = directory.parent_path().string();
  ImGui::SameLine();
  bool import = dialog.purpose == FileDialogState::Purpose::ImportFolder;
  bool run = dialog.purpose == FileDialogState::Purpose::OpenRun;
  bool export_animation = dialog.purpose == FileDialogState::Purpose::ExportAnimation;
  ImGui::TextDisabled(import ? "Folders with Structure.xml are thesis folders"
                      : run  ? "Run directories hold best.genome.json"
                      : export_animation ? "The file's extension picks the format too (.png: the filmstrip, or the plot if chosen)"
                                         : "Project files end in .gac.json");
  if (export_animation) drawExportFormats(dialog);

  ImGui::BeginChild("##entries", ImVec2(0, -ImGui::GetFrameHeightWithSpacing() * 2.2f), true);
  std::vector<fs::directory_entry> entries;
  for (const auto& entry : fs::directory_iterator(directory, fs::directory_options::skip_permission_denied, error))
    entries.push_back(entry);
  std::sort(entries.begin(), entries.end(), [](const auto& a, const auto& b) {
    std::error_code e;
    if (a.is_directory(e) != b.is_directory(e)) return a.is_directory(e);
    return a.path().filename() < b.path().filename();
  });
  for (const auto& entry : entries) {
    std::string name = entry.path().filename().string();
    if (name.empty() || name[0] == '.') continue;
    bool folder = entry.is_directory(error);
    if (!folder && (run || !(export_animation ? isExportFile(entry.path()) : io::isProjectJsonPath(entry.path()))))
      continue;
    bool run_folder = folder && fs::is_regular_file(entry.path() / "best.genome.json", error);
    std::string label = (folder ? "[dir] " : "      ") + name + (folder && isThesisFolder(entry.path()) ? "   (thesis)" : "") +
                        (run_folder ? "   (run)" : "");
    bool picked = ImGui::Selectable(label.c_str(), dialog.file_name == name, ImGuiSelectableFlags_AllowDoubleClick);
    gui::recordLastItem(name.c_str());  // scripts pick an entry by its file name
    if (picked) {
      dialog.file_name = name;
      if (ImGui::IsMouseDoubleClicked(0)) {
        if (folder && !(import && isThesisFolder(entry.path())) && !(run && run_folder)) {
          dialog.directory = entry.path().string();
          dialog.file_name.clear();
        } else {
          acceptFileDialog(state, entry.path());
        }
      }
    }
  }
  ImGui::EndChild();
  ImGui::SetNextItemWidth(-220);
  // The dialog starts in the name field, selected: typing a name or a path replaces it.
  if (ImGui::IsWindowAppearing()) ImGui::SetKeyboardFocusHere();
  ImGui::InputText("##file", &dialog.file_name, ImGuiInputTextFlags_AutoSelectAll);
  gui::recordLastItem("File name");
  ImGui::SameLine();
  const char* accept = dialog.purpose == FileDialogState::Purpose::SaveAs ? "Save"
                       : import                                             ? "Import"
                       : run                                                ? "Open run"
                       : export_animation                                   ? "Export"
                                                                            : "Open";
  if (gui::button(accept, ImVec2(100, 0)) && !dialog.file_name.empty()) {
    fs::path chosen = fs::path(dialog.file_name).is_absolute() ? fs::path(dialog.file_name) : directory / dialog.file_name;
    acceptFileDialog(state, chosen);
  }
  ImGui::SameLine();
  if (gui::button("Cancel", ImVec2(100, 0))) {
    state.pending_action = {};  // a quit waiting for Save As does not happen either
    ImGui::CloseCurrentPopup();
  }
  drawReplacePrompt(state);
  ImGui::EndPopup();
}

/// "quitting", "opening 3dof.gac.json": what the prompt holds up.
std::string pendingActionDescription(const PendingDocumentAction& action) {
  switch (action.kind) {
    case PendingDocumentAction::Kind::Quit: return "quitting";
    case PendingDocumentAction::Kind::New: return "starting a new document";
    case PendingDocumentAction::Kind::Open: return "opening " + fs::path(action.path).filename().string();
    case PendingDocumentAction::Kind::None: break;
  }
  return "going on";
}

std::string documentName(const EditorState& state) {
  return state.document_path.empty() ? state.project.name : fs::path(state.document_path).filename().string();
}

void drawUnsavedPrompt(EditorState& state) {
  if (state.unsaved_prompt_requested) {
    ImGui::OpenPopup("Unsaved changes");
    state.unsaved_prompt_requested = false;
  }
  if (!ImGui::BeginPopupModal("Unsaved changes", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
  ImGui::Text("\"%s\" has changes that are not saved.", documentName(state).c_str());
  ImGui::Text("Save them before %s?", pendingActionDescription(state.pending_action).c_str());
  ImGui::Spacing();
  PendingDocumentAction action = state.pending_action;
  if (gui::button("Save", ImVec2(110, 0))) {
    ImGui::CloseCurrentPopup();
    if (state.document_path.empty()) {
      openFileDialog(state, FileDialogState::Purpose::SaveAs);  // keeps pending_action for after the save
    } else {
      state.pending_action = {};
      if (saveDocument(state, state.document_path)) performDocumentAction(state, action);
    }
  }
  ImGui::SameLine();
  if (gui::button("Discard", ImVec2(110, 0))) {
    ImGui::CloseCurrentPopup();
    state.pending_action = {};
    performDocumentAction(state, action);
  }
  ImGui::SameLine();
  if (gui::button("Cancel", ImVec2(110, 0))) {
    ImGui::CloseCurrentPopup();
    state.pending_action = {};
  }
  ImGui::EndPopup();
}

void drawRecoveryOffer(EditorState& state) {
  if (state.recovery.requested) {
    ImGui::OpenPopup("Recover unsaved changes");
    state.recovery.requested = false;
  }
  if (!ImGui::BeginPopupModal("Recover unsaved changes", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
  ImGui::Text("\"%s\" has autosaved changes that were never saved", documentName(state).c_str());
  ImGui::Text("(the editor did not close normally). The autosave is newer than the file.");
  ImGui::TextDisabled("%s", state.recovery.path.c_str());
  ImGui::Spacing();
  if (gui::button("Recover", ImVec2(150, 0))) {
    ImGui::CloseCurrentPopup();
    recoverOfferedAutosave(state);
  }
  ImGui::SameLine();
  if (gui::button("Discard autosave", ImVec2(150, 0))) {
    ImGui::CloseCurrentPopup();
    discardOfferedAutosave(state);
  }
  ImGui::EndPopup();
}

void drawErrorMessage(EditorState& state) {
  if (!state.error_message.empty() && !ImGui::IsPopupOpen("Problem")) ImGui::OpenPopup("Problem");
  ImGui::SetNextWindowSizeConstraints(ImVec2(360, 0), ImVec2(900, 600));
  if (!ImGui::BeginPopupModal("Problem", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
  ImGui::PushTextWrapPos(860);
  ImGui::TextUnformatted(state.error_message.c_str());
  ImGui::PopTextWrapPos();
  if (gui::button("OK", ImVec2(120, 0))) {
    state.error_message.clear();
    ImGui::CloseCurrentPopup();
  }
  ImGui::EndPopup();
}

void drawAbout(EditorState& state) {
  if (!state.show_about) return;
  const ImGuiViewport* screen = ImGui::GetMainViewport();
  ImGui::SetNextWindowPos(ImVec2(screen->WorkPos.x + screen->WorkSize.x * 0.5f, screen->WorkPos.y + screen->WorkSize.y * 0.5f),
                          ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
  // As wide as it needs up to the window, as tall as its rows: no row is ever cut off.
  ImGui::SetNextWindowSizeConstraints(ImVec2(std::min(640.0f, screen->WorkSize.x), 0),
                                      ImVec2(screen->WorkSize.x, screen->WorkSize.y));
  if (ImGui::Begin("About GAC Editor", &state.show_about, ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_AlwaysAutoResize)) {
    gui::recordLastWindow("About GAC Editor");
    ImGui::TextUnformatted("GAC - Genetic Animation Creator: build a character, set goals, evolve its motion.");
    ImGui::Separator();
    if (ImGui::BeginTable("shortcuts", 2, ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingFixedFit)) {
      ImGui::TableSetupColumn("what", ImGuiTableColumnFlags_WidthFixed, 150.0f);
      ImGui::TableSetupColumn("keys", ImGuiTableColumnFlags_WidthFixed, 460.0f);
      for (const ShortcutRow& row : shortcutRows()) {
        ImGui::TableNextRow();
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(row.what);
        ImGui::TableNextColumn();
        ImGui::PushTextWrapPos(0.0f);  // wrapped at the column's edge
        ImGui::TextUnformatted(row.keys);
        ImGui::PopTextWrapPos();
      }
      ImGui::EndTable();
    }
  }
  ImGui::End();
}

}  // namespace

/// A video export in progress: its frames so far and Cancel.
void drawExportProgress(EditorState& state) {
  if (state.export_job && !ImGui::IsPopupOpen("Exporting animation")) ImGui::OpenPopup("Exporting animation");
  if (!ImGui::BeginPopupModal("Exporting animation", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
  if (!state.export_job) {
    ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
    return;
  }
  const AnimationExportJob& job = *state.export_job;
  ImGui::Text("Writing %s", job.path().filename().string().c_str());
  const int total = std::max(job.framesTotal(), 1);
  const std::string overlay = std::to_string(job.framesDone()) + " / " + std::to_string(job.framesTotal()) + " frames";
  ImGui::ProgressBar(static_cast<float>(job.framesDone()) / static_cast<float>(total), ImVec2(320, 0), overlay.c_str());
  gui::recordLastItem("Export progress");
  if (gui::button("Cancel export", ImVec2(140, 0))) {
    cancelAnimationExport(state);
    ImGui::CloseCurrentPopup();
  }
  ImGui::EndPopup();
}

void drawDialogs(EditorState& state) {
  drawFileDialog(state);
  drawExportProgress(state);
  drawUnsavedPrompt(state);
  drawRecoveryOffer(state);
  drawErrorMessage(state);
  drawAbout(state);
}

}  // namespace gac::editor
