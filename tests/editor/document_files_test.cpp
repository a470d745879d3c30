#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "core/io/project_files.hpp"
#include "editor/edit/structure_edits.hpp"
#include "editor/evolution/runs_folder.hpp"
#include "editor/files/autosave.hpp"
#include "editor/files/document_files.hpp"
#include "editor/files/recent_files.hpp"
#include "tests/temp_folder.hpp"

namespace gac::editor {
namespace {

namespace fs = std::filesystem;

using test::TempFolder;

EditorState stateWithConfig(const fs::path& config) {
  EditorState state;
  state.user_paths.config_dir = config.string();
  newDocument(state);
  return state;
}

void addBox(EditorState& state) {
  addBody(state.project, BodyShape::Box, std::nullopt);
  state.commitPendingEdit(false);
}

/// Saves `document`, adds a box and lets the autosave fire (as before a crash).
void saveThenAutosaveAnEdit(EditorState& state, const std::string& document) {
  ASSERT_TRUE(saveDocument(state, document));
  addBox(state);
  state.time_seconds = state.autosave_interval + 1.0;
  autosaveIfDue(state);
}

TEST(RecentFiles, MostRecentFirstWithoutDuplicatesAtMostTenAndKeptAcrossSessions) {
  TempFolder folder;
  EditorState state = stateWithConfig(folder.path());
  for (int i = 0; i < 12; ++i) rememberRecentFile(state, "/p/" + std::to_string(i) + ".gac.json");
  rememberRecentFile(state, "/p/5.gac.json");
  ASSERT_EQ(state.recent_files.size(), 10u);
  EXPECT_EQ(state.recent_files[0], "/p/5.gac.json");
  EXPECT_EQ(state.recent_files[1], "/p/11.gac.json");
  EXPECT_EQ(std::count(state.recent_files.begin(), state.recent_files.end(), "/p/5.gac.json"), 1);

  EditorState next_session = stateWithConfig(folder.path());
  loadRecentFiles(next_session);
  EXPECT_EQ(next_session.recent_files, state.recent_files);
  clearRecentFiles(next_session);
  loadRecentFiles(state);
  EXPECT_TRUE(state.recent_files.empty());
}

TEST(RecentFiles, AMissingFileIsReportedAndForgotten) {
  TempFolder folder;
  EditorState state = stateWithConfig(folder.path());
  std::string gone = (folder.path() / "gone.gac.json").string();
  rememberRecentFile(state, gone);
  openRecentFile(state, gone);
  EXPECT_NE(state.error_message.find("Cannot open " + gone), std::string::npos);
  EXPECT_NE(state.error_message.find("no longer exists"), std::string::npos);
  EXPECT_TRUE(state.recent_files.empty());
  EXPECT_TRUE(state.document_path.empty());
}

TEST(RecentFiles, OneEntryPerFileHoweverItsPathIsSpelt) {
  TempFolder folder;
  EditorState state = stateWithConfig(folder.path() / "config");
  fs::create_directories(folder.path() / "sub");
  std::string document = (folder.path() / "doc.gac.json").string();
  ASSERT_TRUE(saveDocument(state, document));
  ASSERT_TRUE(openDocument(state, (folder.path() / "sub" / ".." / "." / "doc.gac.json").string()));
  EXPECT_EQ(state.document_path, document);
  EXPECT_EQ(state.recent_files, std::vector<std::string>{document});
}

TEST(RecentFiles, NothingIsStoredWithoutAConfigFolder) {
  EditorState state;
  rememberRecentFile(state, "/p/a.gac.json");
  loadRecentFiles(state);
  EXPECT_TRUE(state.recent_files.empty());
}

TEST(Autosave, RecoveryFilesAreInTheConfigFolderOnePerDocument) {
  TempFolder folder;
  EditorState state = stateWithConfig(folder.path() / "config");
  EXPECT_EQ(recoveryPath(state), (folder.path() / "config" / "recovery" / "untitled.gac.json").string());
  state.document_path = "/a/walker.gac.json";
  std::string first = recoveryPath(state);
  state.document_path = "/b/walker.gac.json";
  EXPECT_NE(recoveryPath(state), first);
  EXPECT_EQ(fs::path(first).parent_path(), folder.path() / "config" / "recovery");
  EXPECT_EQ(fs::path(first).filename().string().rfind("walker-", 0), 0u);
  EXPECT_EQ(recoveryPath(EditorState{}), "");
}

TEST(Autosave, WritesOnlyAModifiedDocumentOnceTheIntervalPassedAndASaveRemovesIt) {
  TempFolder folder;
  EditorState state = stateWithConfig(folder.path() / "config");
  std::string document = (folder.path() / "doc.gac.json").string();
  ASSERT_TRUE(saveDocument(state, document));
  std::string recovery = recoveryPath(state);
  state.autosave_interval = 10.0;
  state.time_seconds = 20.0;
  autosaveIfDue(state);
  EXPECT_FALSE(fs::exists(recovery)) << "nothing changed, nothing to autosave";
  addBox(state);
  state.time_seconds = 25.0;
  autosaveIfDue(state);
  EXPECT_TRUE(fs::exists(recovery));
  auto saved = io::loadProject(recovery);
  ASSERT_TRUE(saved);
  EXPECT_EQ(saved.value().structure.bodies.size(), 1u);
  auto on_disk = io::loadProject(document);
  ASSERT_TRUE(on_disk);
  EXPECT_TRUE(on_disk.value().structure.bodies.empty()) << "the autosave went over the document";
  ASSERT_TRUE(saveDocument(state, document));
  EXPECT_FALSE(fs::exists(recovery));
}

TEST(Autosave, ANewerRecoveryFileIsOfferedAndRecoveredAsAnUndoableEdit) {
  TempFolder folder;
  EditorState state = stateWithConfig(folder.path() / "config");
  std::string document = (folder.path() / "doc.gac.json").string();
  saveThenAutosaveAnEdit(state, document);  // then the editor "crashes"

  EditorState next = stateWithConfig(folder.path() / "config");
  ASSERT_TRUE(openDocument(next, document));
  EXPECT_EQ(next.recovery.path, recoveryPath(next));
  EXPECT_TRUE(next.recovery.requested);
  ASSERT_TRUE(recoverOfferedAutosave(next));
  EXPECT_EQ(next.project.structure.bodies.size(), 1u);
  EXPECT_TRUE(next.dirty());
  next.undo();
  EXPECT_TRUE(next.project.structure.bodies.empty());
  EXPECT_FALSE(next.dirty());
}

TEST(Autosave, AnOlderRecoveryFileIsNotOfferedAndDiscardDeletesANewerOne) {
  TempFolder folder;
  EditorState state = stateWithConfig(folder.path() / "config");
  std::string document = (folder.path() / "doc.gac.json").string();
  saveThenAutosaveAnEdit(state, document);
  std::string recovery = recoveryPath(state);
  fs::last_write_time(recovery, fs::last_write_time(document) - std::chrono::hours(1));
  EditorState older = stateWithConfig(folder.path() / "config");
  ASSERT_TRUE(openDocument(older, document));
  EXPECT_TRUE(older.recovery.path.empty());

  fs::last_write_time(recovery, fs::last_write_time(document) + std::chrono::hours(1));
  EditorState newer = stateWithConfig(folder.path() / "config");
  ASSERT_TRUE(openDocument(newer, document));
  ASSERT_FALSE(newer.recovery.path.empty());
  discardOfferedAutosave(newer);
  EXPECT_FALSE(fs::exists(recovery));
}

/// The runs folder the document at `path` gets when it is opened in a new session.
std::string runsFolderWhenOpened(const fs::path& config, const fs::path& path) {
  EditorState state = stateWithConfig(config);
  EXPECT_TRUE(openDocument(state, path.string()));
  loadRunsFolder(state);  // as the Evolution panel does for each new document
  return runsFolder(state);
}

TEST(DocumentFiles, SaveAsCarriesTheRunsFolderChosenForTheDocumentToItsNewPath) {
  TempFolder folder;
  const fs::path config = folder.path() / "config", chosen = folder.path() / "my-runs";
  EditorState state = stateWithConfig(config);
  chooseRunsFolder(state, chosen.string());  // typed while untitled
  ASSERT_TRUE(saveDocument(state, (folder.path() / "first.gac.json").string()));
  EXPECT_EQ(runsFolder(state), chosen.string());
  ASSERT_TRUE(saveDocument(state, (folder.path() / "copy.gac.json").string()));  // Save As
  EXPECT_EQ(runsFolder(state), chosen.string());
  EXPECT_EQ(runsFolderWhenOpened(config, folder.path() / "copy.gac.json"), chosen.string());
  EXPECT_EQ(runsFolderWhenOpened(config, folder.path() / "first.gac.json"), chosen.string());

  // A document on the default gets the default beside its new file, now and when reopened,
  // whatever an earlier document of that name had chosen.
  EditorState other = stateWithConfig(config);
  ASSERT_TRUE(saveDocument(other, (folder.path() / "plain.gac.json").string()));
  ASSERT_TRUE(saveDocument(other, (folder.path() / "copy.gac.json").string()));
  const std::string beside = (folder.path() / "copy.runs").string();
  EXPECT_EQ(runsFolder(other), beside);
  EXPECT_EQ(runsFolderWhenOpened(config, folder.path() / "copy.gac.json"), beside);
}

TEST(DocumentActions, QuitAfterDiscardRemovesTheRecoveryFileAndAModifiedDocumentAsks) {
  TempFolder folder;
  EditorState state = stateWithConfig(folder.path() / "config");
  saveThenAutosaveAnEdit(state, (folder.path() / "doc.gac.json").string());
  ASSERT_TRUE(fs::exists(recoveryPath(state)));
  requestDocumentAction(state, {PendingDocumentAction::Kind::Quit, ""});
  EXPECT_TRUE(state.unsaved_prompt_requested);
  EXPECT_FALSE(state.quit_confirmed);
  performDocumentAction(state, state.pending_action);  // Discard
  EXPECT_TRUE(state.quit_confirmed);
  EXPECT_FALSE(fs::exists(recoveryPath(state)));
}

}  // namespace
}  // namespace gac::editor
