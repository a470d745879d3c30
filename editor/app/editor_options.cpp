#include "editor/app/editor_options.hpp"

#include <charconv>

namespace gac::editor {

namespace {

bool parseNumber(const std::string& text, long& out) {
  auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), out);
  return error == std::errc() && end == text.data() + text.size();
}

}  // namespace

std::string editorUsage() {
  return "Usage: gac-editor [PATH] [options]\n"
         "  PATH                  a project (.gac.json) or a thesis folder to open\n"
         "  --frames N            quit after N frames\n"
         "  --script FILE         play an automation script (see docs/editor.md)\n"
         "  --screenshot OUT.png  save the last frame\n"
         "  --dump-state OUT.json write the editor state at exit\n"
         "  --frame-stats OUT.json write frame time statistics at exit\n"
         "  --size WxH            window size in pixels (default 1280x720)\n"
         "  --headless            render without a display (EGL surfaceless)\n"
         "  --config-dir DIR      where recent files, recovery files and imgui.ini go\n"
         "                        (default $XDG_CONFIG_HOME/gac or ~/.config/gac; scripted runs: none)\n"
         "  --autosave-seconds S  autosave a modified document every S seconds (default 120)\n"
         "  --help                this text\n"
         "Exit codes: 0 ok, 1 failure (no display, unreadable file), 2 usage, 3 script failed.\n";
}

std::optional<EditorOptions> parseEditorOptions(const std::vector<std::string>& arguments, std::string& error) {
  EditorOptions options;
  for (std::size_t i = 0; i < arguments.size(); ++i) {
    const std::string& argument = arguments[i];
    auto value = [&](std::string& out) {
      if (i + 1 >= arguments.size()) {
        error = argument + " needs a value";
        return false;
      }
      out = arguments[++i];
      return true;
    };
    std::string text;
    if (argument == "--help" || argument == "-h") {
      options.show_help = true;
    } else if (argument == "--frames") {
      long frames = 0;
      if (!value(text)) return std::nullopt;
      if (!parseNumber(text, frames) || frames < 1) {
        error = "--frames needs a positive whole number, got \"" + text + "\"";
        return std::nullopt;
      }
      options.frames = frames;
    } else if (argument == "--script") {
      if (!value(options.script_path)) return std::nullopt;
    } else if (argument == "--screenshot") {
      if (!value(options.screenshot_path)) return std::nullopt;
    } else if (argument == "--dump-state") {
      if (!value(options.dump_state_path)) return std::nullopt;
    } else if (argument == "--frame-stats") {
      if (!value(options.frame_stats_path)) return std::nullopt;
    } else if (argument == "--size") {
      if (!value(text)) return std::nullopt;
      auto x = text.find('x');
      long width = 0, height = 0;
      if (x == std::string::npos || !parseNumber(text.substr(0, x), width) || !parseNumber(text.substr(x + 1), height) ||
          width < 320 || height < 240 || width > 8192 || height > 8192) {
        error = "--size needs WIDTHxHEIGHT between 320x240 and 8192x8192, got \"" + text + "\"";
        return std::nullopt;
      }
      options.width = static_cast<int>(width);
      options.height = static_cast<int>(height);
    } else if (argument == "--config-dir") {
      if (!value(options.config_dir)) return std::nullopt;
    } else if (argument == "--autosave-seconds") {
      if (!value(text)) return std::nullopt;
      double seconds = 0.0;
      auto [end, problem] = std::from_chars(text.data(), text.data() + text.size(), seconds);
      if (problem != std::errc() || end != text.data() + text.size() || !(seconds > 0.0)) {
        error = "--autosave-seconds needs a positive number of seconds, got \"" + text + "\"";
        return std::nullopt;
      }
      options.autosave_seconds = seconds;
    } else if (argument == "--headless") {
      options.headless = true;
    } else if (!argument.empty() && argument[0] == '-') {
      error = "unknown option " + argument;
      return std::nullopt;
    } else if (options.project_path.empty()) {
      options.project_path = argument;
    } else {
      error = "only one PATH may be given (got \"" + options.project_path + "\" and \"" + argument + "\")";
      return std::nullopt;
    }
  }
  return options;
}

}  // namespace gac::editor
