#include "editor/app/editor_app.hpp"

#include <imgui.h>
#include <imgui_internal.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "editor/app/frame_pacing.hpp"
#include "editor/app/frame_painter.hpp"
#include "editor/app/frame_stats.hpp"
#include "editor/app/ini_settings.hpp"
#include "editor/app/platform.hpp"
#include "editor/app/state_dump.hpp"
#include "editor/debug/debug_actions.hpp"
#include "editor/debug/structure_debug.hpp"
#include "core/io/atomic_write.hpp"
#include "editor/evolution/evolution_hooks.hpp"
#include "editor/export/export_actions.hpp"
#include "editor/export/export_folder.hpp"
#include "editor/files/autosave.hpp"
#include "editor/files/document_files.hpp"
#include "editor/files/recent_files.hpp"
#include "editor/gui/theme.hpp"
#include "editor/panels/panels.hpp"
#include "editor/render/scene_renderer.hpp"
#include "editor/render/screenshot.hpp"
#include "editor/script/script_player.hpp"
#include "editor/viewport/render_list_builder.hpp"
#include "editor/viewport/shown_pose.hpp"

namespace gac::editor {

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

constexpr double kScriptedFrameSeconds = 1.0 / 60.0;  // fixed step for reproducible runs
constexpr float kFontPixels = 16.0f;
constexpr int kWarmUpFrames = 2;   // shader compilation and font upload are not frame times

/// $XDG_CONFIG_HOME/gac, or ~/.config/gac; "" if neither is known.
std::string userConfigDirectory() {
  if (const char* xdg = std::getenv("XDG_CONFIG_HOME"); xdg && *xdg) return (fs::path(xdg) / "gac").string();
  if (const char* home = std::getenv("HOME"); home && *home) return (fs::path(home) / ".config" / "gac").string();
  return {};
}

std::optional<ScriptPlayer> loadScript(const std::string& path, std::string& error) {
  std::ifstream in(path);
  if (!in) {
    error = "cannot read script " + path;
    return std::nullopt;
  }
  std::stringstream text;
  text << in.rdbuf();
  auto commands = parseScript(text.str(), path);
  if (!commands) {
    error = commands.diagnostics().toString();
    return std::nullopt;
  }
  return ScriptPlayer(std::move(commands).value(), path);
}

/// What the next frame has to show (frame_pacing.hpp).
FrameDemand frameDemand(const EditorState& state, const ImGuiIO& io) {
  const EvolutionFrameNeeds evolution = evolutionFrameNeeds(state);
  FrameDemand demand;
  demand.interacting = state.debug || state.viewport_drag.kind != ViewportDragKind::None || io.WantTextInput ||
                       ImGui::IsAnyItemActive() || state.export_job;
  demand.animation_rate_hz = evolution.animation_rate_hz;
  demand.evolution_running = evolution.working;
  return demand;
}

bool writeOutput(const std::string& path, const std::string& content) {
  Diagnostics problems = io::writeFileAtomically(path, content);
  if (!problems.hasErrors()) return true;
  std::cerr << "gac-editor: " << problems.toString();
  return false;
}

}  // namespace

int runEditor(const EditorOptions& options) {
  std::string error;
  std::optional<ScriptPlayer> script;
  if (!options.script_path.empty()) {
    script = loadScript(options.script_path, error);
    if (!script) {
      std::cerr << "gac-editor: " << error << "\n";
      return kExitScriptFailed;
    }
  }
  if (!options.headless && !std::getenv("DISPLAY") && !std::getenv("WAYLAND_DISPLAY")) {
    std::cerr << "gac-editor: no display: DISPLAY is not set. Run it in a desktop session, under "
                 "xvfb-run, or with --headless (offscreen, for --frames/--script/--screenshot).\n";
    return kExitFailure;
  }

  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  WidgetRegistry registry;
  io.UserData = &registry;
  EditorState state;
  state.scripted = options.automated();
  // Scripted runs touch no user files unless --config-dir names a (test's) folder for them.
  state.user_paths.config_dir = !options.config_dir.empty() ? options.config_dir
                                : state.scripted            ? ""
                                                            : userConfigDirectory();
  if (options.autosave_seconds) state.autosave_interval = *options.autosave_seconds;
  // The layout persists for people only: tests start from the same layout every time.
  std::string ini_path = state.scripted || state.user_paths.config_dir.empty()
                             ? ""
                             : (fs::path(state.user_paths.config_dir) / "imgui.ini").string();
  io.IniFilename = nullptr;  // ImGui's own writing is not atomic: ini_settings does it
  SessionSettings session{&state, std::nullopt};
  registerSessionSettings(session);
  loadIniSettings(ini_path);
  applyEditorTheme(kFontPixels);

  std::unique_ptr<Platform> platform = options.headless
                                           ? createHeadlessPlatform(options.width, options.height, error)
                                           : createWindowPlatform(options.width, options.height, "GAC Editor", error);
  if (!platform) {
    std::cerr << "gac-editor: " << error << "\n";
    ImGui::DestroyContext();
    return kExitFailure;
  }
  if (!ini_path.empty() && session.window && !options.size_given) platform->placeWindow(*session.window);
  std::string session_written = sessionText(session);
  // GL objects must go before the context that owns them: the renderer before the platform.
  auto renderer = std::make_unique<SceneRenderer>();
  auto painter = std::make_unique<FramePainter>(options.full_redraw);
  auto shut_down = [&] {
    cancelAnimationExport(state);  // its GL objects go while the context is there
    if (std::string problem = saveIniSettingsIfWanted(ini_path, true); !problem.empty())
      std::cerr << "gac-editor: the window layout was not kept: " << problem;
    painter.reset();
    renderer.reset();
    io.UserData = nullptr;
    platform.reset();
    ImGui::DestroyContext();
  };
  if (!renderer->initialise(error)) {
    std::cerr << "gac-editor: the 3-D view's shaders failed: " << error << "\n";
    shut_down();
    return kExitFailure;
  }

  loadRecentFiles(state);
  loadExportFolder(state);
  newDocument(state);
  if (!options.project_path.empty() && !openDocument(state, options.project_path)) {
    std::cerr << "gac-editor: " << state.error_message << "\n";
    if (state.scripted) {
      shut_down();
      return kExitFailure;
    }
  }
  state.setStatus(state.document_path.empty() && options.project_path.empty() ? "Welcome: Add box / Add sphere to start a character"
                                                                              : state.status_message);
  if (options.project_path.empty()) offerRecoveryIfNewer(state);  // an untitled document's autosave

  std::vector<double> frame_ms;
  std::vector<double> repainted_shares;  // of the window's pixels, per frame
  long frame = 0;
  int exit_code = kExitOk;
  std::string title;
  Clock::time_point previous = Clock::now();
  for (;;) {
    // A person's session (or a script from its real_time command on) draws only what changes.
    const bool paced = !state.scripted || (script && script->realTime());
    if (paced && frame > kWarmUpFrames) {
      FramePause pause = nextFramePause(frameDemand(state, io), state.evolving_frame_rate,
                                        std::chrono::duration<double>(Clock::now() - previous).count());
      if (pause.until_input) {
        platform->waitEvents(pause.seconds);
      } else {
        // A fixed interval: input arriving meanwhile is kept for the frame that follows.
        const Clock::time_point due = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                                         std::chrono::duration<double>(pause.seconds));
        for (Clock::time_point now = Clock::now(); now < due; now = Clock::now())
          platform->waitEvents(std::max(1e-4, std::chrono::duration<double>(due - now).count()));
        platform->pollEvents();  // a frame slower than the interval waits for nothing, but sees its input
      }
    } else {
      platform->pollEvents();
    }
    openDroppedPaths(state, platform->takeDroppedFiles());
    if (platform->closeRequested()) {
      platform->cancelClose();
      requestDocumentAction(state, {PendingDocumentAction::Kind::Quit, ""});
    }

    Clock::time_point now = Clock::now();
    double delta = paced ? std::chrono::duration<double>(now - previous).count() : kScriptedFrameSeconds;
    previous = now;
    state.time_seconds += delta;
    platform->newFrame(delta);
    io.DeltaTime = static_cast<float>(std::max(delta, 1e-4));
    updateEvolution(state, delta);
    ScriptFrameActions actions;
    if (script) actions = script->beginFrame(io, registry, state.evolution);
    if (actions.save_path && !saveDocument(state, *actions.save_path)) {
      script->fail("save " + *actions.save_path + " failed: " + state.error_message);
    }
    // A script's drop and close go where GLFW's drop callback and close button go.
    if (actions.dropped_path) platform->dropFiles({*actions.dropped_path});
    if (actions.close_window) platform->requestClose();
    bool last_frame = (options.frames && frame + 1 >= *options.frames) ||
                      (script && (script->finished() || script->failure()));

    registry.beginFrame(frame);
    ImGui::NewFrame();
    drawEditor(state);
    ImGui::Render();
    stepAnimationExport(state);  // a video export's next frames, offscreen in this GL context

    platform->bindFramebuffer();
    int fb_width = platform->framebufferWidth(), fb_height = platform->framebufferHeight();
    std::vector<BodyPlacement> placements = shownPlacements(state);
    painter->paint(*ImGui::GetDrawData(),
                   {buildRenderList(state, placements.empty() ? nullptr : &placements), state.camera,
                    state.viewport_rect, platform->pixelScale()},
                   *renderer, fb_width, fb_height, platform->keepsPixels());
    if (frame >= kWarmUpFrames) repainted_shares.push_back(painter->lastRepaintedShare());

    auto screenshot = [&](const std::string& path) {
      std::string problem;
      if (!saveFramebufferPng(path, fb_width, fb_height, problem)) {
        std::cerr << "gac-editor: " << problem << "\n";
        exit_code = kExitFailure;
      }
    };
    if (actions.screenshot_path) screenshot(*actions.screenshot_path);
    if (last_frame && !options.screenshot_path.empty()) screenshot(options.screenshot_path);
    platform->present(painter->lastCopied());

    updateStructureDebug(state, delta);
    state.commitPendingEdit(state.viewport_drag.kind != ViewportDragKind::None || ImGui::IsAnyItemActive());
    autosaveIfDue(state);
    session.window = platform->windowRect();
    state.window_rect = session.window.value_or(PixelRect{0, 0, 0, 0});
    if (std::string now_session = sessionText(session); now_session != session_written) {
      session_written = std::move(now_session);
      if (!ini_path.empty()) ImGui::MarkIniSettingsDirty();
    }
    if (std::string problem = saveIniSettingsIfWanted(ini_path, false); !problem.empty())
      state.setStatus("The window layout was not kept: " + problem);
    if (std::string wanted = windowTitle(state); wanted != title) platform->setTitle(title = wanted);

    Clock::time_point end = Clock::now();
    if (frame >= kWarmUpFrames) frame_ms.push_back(std::chrono::duration<double, std::milli>(end - now).count());
    ++frame;
    if (last_frame || state.quit_confirmed) break;
  }

  if (script && script->failure()) {
    std::cerr << "gac-editor: script failed: " << *script->failure() << "\n";
    exit_code = kExitScriptFailed;
  }
  if (!options.dump_state_path.empty() && !writeOutput(options.dump_state_path, stateDumpJson(state, &registry)))
    exit_code = std::max(exit_code, static_cast<int>(kExitFailure));
  if (!options.frame_stats_path.empty() &&
      !writeOutput(options.frame_stats_path, frameStatsJson(computeFrameStats(frame_ms, repainted_shares))))
    exit_code = std::max(exit_code, static_cast<int>(kExitFailure));
  shut_down();
  return exit_code;
}

}  // namespace gac::editor
