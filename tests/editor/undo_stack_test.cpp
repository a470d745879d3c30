#include "editor/undo_stack.hpp"

#include <gtest/gtest.h>

#include "editor/editor_state.hpp"

namespace gac::editor {
namespace {

Project named(const std::string& name) {
  Project project;
  project.name = name;
  return project;
}

TEST(UndoStack, UndoAndRedoWalkTheHistory) {
  UndoStack stack;
  stack.push(named("a"), "first");
  stack.push(named("b"), "second");
  auto back = stack.undo(named("c"));
  ASSERT_TRUE(back);
  EXPECT_EQ(back->name, "b");
  EXPECT_EQ(stack.redoLabel(), "second");
  auto forward = stack.redo(named("b"));
  ASSERT_TRUE(forward);
  EXPECT_EQ(forward->name, "c");
  EXPECT_EQ(stack.undoCount(), 2u);
  EXPECT_EQ(stack.redoCount(), 0u);
}

TEST(UndoStack, NewEditForgetsRedo) {
  UndoStack stack;
  stack.push(named("a"), "one");
  ASSERT_TRUE(stack.undo(named("b")));
  EXPECT_TRUE(stack.canRedo());
  stack.push(named("a"), "other");
  EXPECT_FALSE(stack.canRedo());
}

TEST(UndoStack, EmptyStackGivesNothing) {
  UndoStack stack;
  EXPECT_FALSE(stack.undo(named("x")));
  EXPECT_FALSE(stack.redo(named("x")));
  EXPECT_EQ(stack.undoLabel(), "");
}

TEST(UndoStack, CapacityDropsTheOldest) {
  UndoStack stack(2);
  stack.push(named("1"), "a");
  stack.push(named("2"), "b");
  stack.push(named("3"), "c");
  EXPECT_EQ(stack.undoCount(), 2u);
  EXPECT_EQ(stack.undo(named("4"))->name, "3");
  EXPECT_EQ(stack.undo(named("3"))->name, "2");
  EXPECT_FALSE(stack.canUndo());
}

TEST(EditorState, OneEntryPerFinishedEditAndDirtyFollowsTheSavedState) {
  EditorState state;
  state.replaceDocument(named("doc"), "");
  EXPECT_FALSE(state.dirty());
  state.project.structure.bodies.push_back(Body{});
  state.noteEdit("Add body");
  state.commitPendingEdit(true);  // a drag is still going on: no entry yet
  EXPECT_EQ(state.undoStack().undoCount(), 0u);
  state.project.structure.bodies[0].mass = 3.0;
  state.commitPendingEdit(false);
  EXPECT_EQ(state.undoStack().undoCount(), 1u);
  EXPECT_EQ(state.undoStack().undoLabel(), "Add body");
  EXPECT_TRUE(state.dirty());
  state.undo();
  EXPECT_TRUE(state.project.structure.bodies.empty());
  EXPECT_FALSE(state.dirty());
  state.redo();
  ASSERT_EQ(state.project.structure.bodies.size(), 1u);
  EXPECT_EQ(state.project.structure.bodies[0].mass, 3.0);
}

TEST(EditorState, CameraMovesAreNotEdits) {
  EditorState state;
  state.replaceDocument(named("doc"), "");
  state.project.view.orbit_distance = 99.0;
  state.commitPendingEdit(false);
  EXPECT_EQ(state.undoStack().undoCount(), 0u);
  EXPECT_FALSE(state.dirty());
}

TEST(EditorState, UndoDropsSelectionOfBodiesThatNoLongerExist) {
  EditorState state;
  state.replaceDocument(named("doc"), "");
  state.project.structure.bodies.push_back(Body{});
  state.commitPendingEdit(false);
  state.selection.selectBody(0);
  state.undo();
  EXPECT_EQ(state.selection.kind, SelectionKind::None);
}

}  // namespace
}  // namespace gac::editor
