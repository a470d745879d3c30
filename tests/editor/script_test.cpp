#include "editor/script/script.hpp"

#include <GLFW/glfw3.h>
#include <gtest/gtest.h>

#include "editor/script/widget_registry.hpp"

namespace gac::editor {
namespace {

TEST(KeyCombo, ParsesModifiersAndNames) {
  EXPECT_EQ(parseKeyCombo("ctrl+z"), (KeyCombo{true, false, false, GLFW_KEY_Z}));
  EXPECT_EQ(parseKeyCombo("Ctrl+Shift+Z"), (KeyCombo{true, true, false, GLFW_KEY_Z}));
  EXPECT_EQ(parseKeyCombo("f5"), (KeyCombo{false, false, false, GLFW_KEY_F5}));
  EXPECT_EQ(parseKeyCombo("F12"), (KeyCombo{false, false, false, GLFW_KEY_F12}));
  EXPECT_EQ(parseKeyCombo("1"), (KeyCombo{false, false, false, GLFW_KEY_1}));
  EXPECT_EQ(parseKeyCombo("pagedown"), (KeyCombo{false, false, false, GLFW_KEY_PAGE_DOWN}));
  EXPECT_EQ(parseKeyCombo("alt+left"), (KeyCombo{false, false, true, GLFW_KEY_LEFT}));
  EXPECT_FALSE(parseKeyCombo("hyper+z"));
  EXPECT_FALSE(parseKeyCombo("f13"));
  EXPECT_FALSE(parseKeyCombo(""));
  EXPECT_FALSE(parseKeyCombo("ctrl+"));
}

TEST(Script, ParsesEveryCommand) {
  auto script = parseScript(
      "# comment\n"
      "frames 3\n"
      "click Add box\n"
      "ctrl+click \"Sphere1\"\n"
      "click_at 10 20.5\n"
      "drag 1 2 3 4\n"
      "key ctrl+shift+z\n"
      "type hello world\n"
      "\n"
      "screenshot out/a.png\n"
      "wait_until generation 2 timeout 30\n"
      "save x.gac.json\n",
      "s.txt");
  ASSERT_TRUE(script) << script.diagnostics().toString();
  const auto& c = script.value();
  ASSERT_EQ(c.size(), 10u);
  EXPECT_EQ(c[0].kind, ScriptCommandKind::Frames);
  EXPECT_EQ(c[0].count, 3);
  EXPECT_EQ(c[0].line, 2);
  EXPECT_EQ(c[1].kind, ScriptCommandKind::Click);
  EXPECT_EQ(c[1].text, "Add box");
  EXPECT_FALSE(c[1].key.ctrl);
  EXPECT_EQ(c[2].text, "Sphere1");
  EXPECT_TRUE(c[2].key.ctrl);
  EXPECT_EQ(c[3].kind, ScriptCommandKind::ClickAt);
  EXPECT_DOUBLE_EQ(c[3].y1, 20.5);
  EXPECT_EQ(c[4].kind, ScriptCommandKind::Drag);
  EXPECT_DOUBLE_EQ(c[4].x2, 3.0);
  EXPECT_EQ(c[5].kind, ScriptCommandKind::Key);
  EXPECT_TRUE(c[5].key.shift);
  EXPECT_EQ(c[6].text, "hello world");
  EXPECT_EQ(c[7].kind, ScriptCommandKind::Screenshot);
  EXPECT_EQ(c[7].line, 10);
  EXPECT_EQ(c[8].kind, ScriptCommandKind::WaitUntilGeneration);
  EXPECT_EQ(c[8].count, 2);
  EXPECT_DOUBLE_EQ(c[8].timeout_seconds, 30.0);
  EXPECT_EQ(c[9].kind, ScriptCommandKind::Save);
}

TEST(Script, NamesTheLineOfAnUnknownCommand) {
  auto script = parseScript("frames 1\nfly away\n", "bad.txt");
  ASSERT_FALSE(script);
  std::string message = script.diagnostics().toString();
  EXPECT_NE(message.find("bad.txt:2:"), std::string::npos) << message;
  EXPECT_NE(message.find("unknown command `fly`"), std::string::npos) << message;
}

TEST(Script, WaitsUntilTheEvolutionStopped) {
  auto script = parseScript("wait_until stopped\nwait_until stopped timeout 5\n", "s.txt");
  ASSERT_TRUE(script) << script.diagnostics().toString();
  ASSERT_EQ(script.value().size(), 2u);
  EXPECT_EQ(script.value()[0].kind, ScriptCommandKind::WaitUntilStopped);
  EXPECT_EQ(script.value()[1].kind, ScriptCommandKind::WaitUntilStopped);
  EXPECT_EQ(script.value()[1].timeout_seconds, 5.0);
}

TEST(Script, WaitsUntilTheEvolutionPaused) {
  auto script = parseScript("wait_until paused\nwait_until paused timeout 20\n", "s.txt");
  ASSERT_TRUE(script) << script.diagnostics().toString();
  ASSERT_EQ(script.value().size(), 2u);
  EXPECT_EQ(script.value()[0].kind, ScriptCommandKind::WaitUntilPaused);
  EXPECT_EQ(script.value()[1].timeout_seconds, 20.0);
  EXPECT_FALSE(parseScript("wait_until paused 3\n", "s.txt"));
}

TEST(Script, WaitsUntilAnAnimationPlays) {
  auto script = parseScript("wait_until playing\nwait_until playing timeout 30\n", "s.txt");
  ASSERT_TRUE(script) << script.diagnostics().toString();
  ASSERT_EQ(script.value().size(), 2u);
  EXPECT_EQ(script.value()[0].kind, ScriptCommandKind::WaitUntilPlaying);
  EXPECT_EQ(script.value()[1].timeout_seconds, 30.0);
}

TEST(Script, MovesThePointerWithoutPressing) {
  auto script = parseScript("move 120 340.5\n", "s.txt");
  ASSERT_TRUE(script) << script.diagnostics().toString();
  ASSERT_EQ(script.value().size(), 1u);
  EXPECT_EQ(script.value()[0].kind, ScriptCommandKind::Move);
  EXPECT_EQ(script.value()[0].x1, 120.0);
  EXPECT_EQ(script.value()[0].y1, 340.5);
}

TEST(Script, RejectsMalformedArguments) {
  for (const char* line : {"frames x", "frames -1", "click_at 1", "move 1", "move a b", "drag 1 2 3", "key ctrl+nothing", "click",
                           "wait_until generation", "wait_until fitness 2", "wait_until generation 2 timeout -1",
                           "wait_until stopped 3", "wait_until stopped timeout", "wait_until playing 2", "screenshot"})
    EXPECT_FALSE(parseScript(line, "s")) << line;
}

TEST(WidgetRegistry, FindsTheLastRectangleByVisibleLabel) {
  WidgetRegistry registry;
  registry.beginFrame(1);
  registry.record("Add box##toolbar", 0, 0, 10, 10);
  registry.beginFrame(2);
  registry.record("Add box##menu", 20, 20, 40, 30);
  auto rect = registry.find("Add box");
  ASSERT_TRUE(rect);
  EXPECT_DOUBLE_EQ(rect->centreX(), 30.0);
  EXPECT_DOUBLE_EQ(rect->centreY(), 25.0);
  EXPECT_EQ(rect->frame, 2);
  EXPECT_FALSE(registry.find("Add sphere"));
  EXPECT_EQ(visibleLabel("Undo Add box###Undo"), "Undo Add box");
}

// A button of a dialog that has closed must not be clicked where it used to be.
TEST(WidgetRegistry, ForgetsWidgetsNotDrawnInTheLatestFrame) {
  WidgetRegistry registry;
  registry.beginFrame(1);
  registry.record("Save", 0, 0, 10, 10);
  registry.record("Add box", 0, 20, 10, 30);
  registry.beginFrame(2);
  registry.record("Add box", 0, 20, 10, 30);
  EXPECT_FALSE(registry.find("Save"));
  EXPECT_TRUE(registry.find("Add box"));
}

TEST(ScriptParser, ReadsDropAndClose) {
  auto commands = parseScript("drop /tmp/a b.gac.json\nclose\n", "s");
  ASSERT_TRUE(commands);
  auto& c = commands.value();
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c[0].kind, ScriptCommandKind::Drop);
  EXPECT_EQ(c[0].text, "/tmp/a b.gac.json");
  EXPECT_EQ(c[1].kind, ScriptCommandKind::Close);
  EXPECT_FALSE(parseScript("drop", "s"));
  EXPECT_FALSE(parseScript("close now", "s"));
}

}  // namespace
}  // namespace gac::editor
