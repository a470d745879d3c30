#include "editor/app/editor_options.hpp"

#include <charconv>

#include <CLI/CLI.hpp>

namespace gac::editor {

namespace {

/// "" for WIDTHxHEIGHT within 320x240..8192x8192, else the problem.
std::string checkSize(const std::string& text) {
  const auto x = text.find('x');
  long width = 0, height = 0;
  auto whole = [](std::string_view part, long& out) {
    auto [end, error] = std::from_chars(part.data(), part.data() + part.size(), out);
    return error == std::errc() && end == part.data() + part.size();
  };
  const std::string_view view(text);
  if (x == std::string::npos || !whole(view.substr(0, x), width) || !whole(view.substr(x + 1), height) ||
      width < 320 || height < 240 || width > 8192 || height > 8192)
    return "needs WIDTHxHEIGHT between 320x240 and 8192x8192, got \"" + text + "\"";
  return "";
}

/// "" for a whole number of at least 1, else the problem.
std::string checkPositiveWhole(const std::string& text) {
  long value = 0;
  auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error == std::errc() && end == text.data() + text.size() && value >= 1) return "";
  return "needs a positive whole number, got \"" + text + "\"";
}

/// "" for a number of seconds above 0, else the problem.
std::string checkPositiveSeconds(const std::string& text) {
  double value = 0.0;
  auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error == std::errc() && end == text.data() + text.size() && value > 0.0) return "";
  return "needs a positive number of seconds, got \"" + text + "\"";
}

/// The parser with every option bound to `options` (or to a value checked after parsing).
struct CommandLine {
  CLI::App app{"gac-editor: build characters, set goals and evolve their animations", "gac-editor"};
  EditorOptions options;
  long frames = 0;
  std::string size;      // --size WxH, checked by checkSize
  double autosave = 0.0;

  CommandLine() {
    app.add_option("PATH", options.project_path, "a project (.gac.json) or a thesis folder to open");
    app.add_option("--frames", frames, "quit after N frames")->type_name("N")->check(CLI::Validator(checkPositiveWhole, ""));
    app.add_option("--script", options.script_path, "play an automation script (see docs/editor.md)")->type_name("FILE");
    app.add_option("--screenshot", options.screenshot_path, "save the last frame")->type_name("OUT.png");
    app.add_option("--dump-state", options.dump_state_path, "write the editor state at exit")->type_name("OUT.json");
    app.add_option("--frame-stats", options.frame_stats_path, "write frame time statistics at exit")
        ->type_name("OUT.json");
    app.add_option("--size", size, "window size in pixels (default: as the last session left it, else 1280x720)")
        ->type_name("WxH")
        ->check(CLI::Validator(checkSize, ""));
    app.add_flag("--headless", options.headless, "render without a display (EGL surfaceless)");
    app.add_flag("--full-redraw", options.full_redraw,
                 "repaint the whole window every frame (default: only what changed, to spare the CPU with software GL)");
    app.add_option("--config-dir", options.config_dir,
                   "where recent files, recovery files and imgui.ini go (default $XDG_CONFIG_HOME/gac or "
                   "~/.config/gac; scripted runs: none)")
        ->type_name("DIR");
    app.add_option("--autosave-seconds", autosave, "autosave a modified document every S seconds (default 120)")
        ->type_name("S")
        ->check(CLI::Validator(checkPositiveSeconds, ""));
    app.footer("Exit codes: 0 ok, 1 failure (no display, unreadable file), 2 usage, 3 script failed.");
  }
};

}  // namespace

std::string editorUsage() { return CommandLine().app.help(); }

std::optional<EditorOptions> parseEditorOptions(const std::vector<std::string>& arguments, std::string& error) {
  CommandLine line;
  EditorOptions& options = line.options;
  try {
    line.app.parse(std::vector<std::string>(arguments.rbegin(), arguments.rend()));  // CLI11 takes them last first
  } catch (const CLI::CallForHelp&) {
    options.show_help = true;
    return options;
  } catch (const CLI::ParseError& e) {
    error = e.what();
    return std::nullopt;
  }
  if (line.app.count("--frames")) options.frames = line.frames;
  if (line.app.count("--autosave-seconds")) options.autosave_seconds = line.autosave;
  if (!line.size.empty()) {
    options.size_given = true;
    const auto x = line.size.find('x');
    options.width = std::stoi(line.size.substr(0, x));
    options.height = std::stoi(line.size.substr(x + 1));
  }
  return options;
}

}  // namespace gac::editor
