#include "editor/script/script.hpp"

#include <GLFW/glfw3.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <map>
#include <sstream>

namespace gac::editor {

namespace {

std::string lowercase(std::string_view text) {
  std::string out(text);
  std::transform(out.begin(), out.end(), out.begin(), [](unsigned char c) { return std::tolower(c); });
  return out;
}

std::string_view trim(std::string_view text) {
  while (!text.empty() && std::isspace(static_cast<unsigned char>(text.front()))) text.remove_prefix(1);
  while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back()))) text.remove_suffix(1);
  return text;
}

/// A label or path, without surrounding quotes if it has them.
std::string unquote(std::string_view text) {
  text = trim(text);
  if (text.size() >= 2 && text.front() == '"' && text.back() == '"') text = text.substr(1, text.size() - 2);
  return std::string(text);
}

std::optional<int> keyCode(const std::string& name) {
  static const std::map<std::string, int> named = {
      {"up", GLFW_KEY_UP},         {"down", GLFW_KEY_DOWN},         {"left", GLFW_KEY_LEFT},
      {"right", GLFW_KEY_RIGHT},   {"pageup", GLFW_KEY_PAGE_UP},    {"pgup", GLFW_KEY_PAGE_UP},
      {"pagedown", GLFW_KEY_PAGE_DOWN}, {"pgdn", GLFW_KEY_PAGE_DOWN}, {"home", GLFW_KEY_HOME},
      {"end", GLFW_KEY_END},       {"insert", GLFW_KEY_INSERT},     {"delete", GLFW_KEY_DELETE},
      {"del", GLFW_KEY_DELETE},    {"backspace", GLFW_KEY_BACKSPACE}, {"enter", GLFW_KEY_ENTER},
      {"return", GLFW_KEY_ENTER},  {"escape", GLFW_KEY_ESCAPE},     {"esc", GLFW_KEY_ESCAPE},
      {"tab", GLFW_KEY_TAB},       {"space", GLFW_KEY_SPACE},       {"minus", GLFW_KEY_MINUS},
      {"equal", GLFW_KEY_EQUAL},
  };
  if (auto found = named.find(name); found != named.end()) return found->second;
  if (name.size() == 1 && name[0] >= 'a' && name[0] <= 'z') return GLFW_KEY_A + (name[0] - 'a');
  if (name.size() == 1 && name[0] >= '0' && name[0] <= '9') return GLFW_KEY_0 + (name[0] - '0');
  if (name.size() >= 2 && name.size() <= 3 && name[0] == 'f') {
    int number = 0;
    auto [end, error] = std::from_chars(name.data() + 1, name.data() + name.size(), number);
    if (error == std::errc() && end == name.data() + name.size() && number >= 1 && number <= 12)
      return GLFW_KEY_F1 + number - 1;
  }
  return std::nullopt;
}

/// Reads whitespace-separated numbers; false unless exactly `count` are there.
bool readNumbers(std::string_view text, std::vector<double>& out, std::size_t count) {
  std::istringstream in{std::string(text)};
  out.clear();
  double value = 0;
  while (in >> value) out.push_back(value);
  return in.eof() && out.size() == count;
}

std::optional<int> readCount(std::string_view text) {
  text = trim(text);
  int value = 0;
  auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size() || value < 0) return std::nullopt;
  return value;
}

}  // namespace

std::optional<KeyCombo> parseKeyCombo(std::string_view text) {
  KeyCombo combo;
  std::string rest = lowercase(trim(text));
  if (rest.empty()) return std::nullopt;
  // Modifiers come first, each followed by '+'; a lone "+" key is not supported.
  for (;;) {
    auto plus = rest.find('+');
    if (plus == std::string::npos) break;
    std::string modifier = rest.substr(0, plus);
    if (modifier == "ctrl" || modifier == "control") combo.ctrl = true;
    else if (modifier == "shift") combo.shift = true;
    else if (modifier == "alt") combo.alt = true;
    else return std::nullopt;
    rest = rest.substr(plus + 1);
  }
  auto code = keyCode(rest);
  if (!code) return std::nullopt;
  combo.key = *code;
  return combo;
}

Result<std::vector<ScriptCommand>> parseScript(std::string_view text, const std::string& file) {
  std::vector<ScriptCommand> commands;
  Diagnostics diagnostics;
  int line_number = 0;
  std::size_t start = 0;
  while (start <= text.size()) {
    auto end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = trim(text.substr(start, end - start));
    start = end + 1;
    ++line_number;
    if (line.empty() || line.front() == '#') continue;

    auto space = line.find_first_of(" \t");
    std::string verb = lowercase(line.substr(0, space));
    std::string_view argument = space == std::string_view::npos ? std::string_view{} : trim(line.substr(space));
    ScriptCommand command;
    command.line = line_number;
    auto fail = [&](const std::string& message) {
      diagnostics.error({file, line_number, verb}, message + " (line: \"" + std::string(line) + "\")");
    };
    std::vector<double> numbers;

    if (verb == "frames") {
      auto count = readCount(argument);
      if (!count) { fail("`frames` needs a whole number of frames"); continue; }
      command.kind = ScriptCommandKind::Frames;
      command.count = *count;
    } else if (verb == "click" || verb == "ctrl+click" || verb == "shift+click") {
      if (argument.empty()) { fail("`click` needs the label of a widget"); continue; }
      command.kind = ScriptCommandKind::Click;
      command.text = unquote(argument);
      command.key.ctrl = verb == "ctrl+click";
      command.key.shift = verb == "shift+click";
    } else if (verb == "click_at") {
      if (!readNumbers(argument, numbers, 2)) { fail("`click_at` needs X Y in window pixels"); continue; }
      command.kind = ScriptCommandKind::ClickAt;
      command.x1 = numbers[0];
      command.y1 = numbers[1];
    } else if (verb == "move") {
      if (!readNumbers(argument, numbers, 2)) { fail("`move` needs X Y in window pixels"); continue; }
      command.kind = ScriptCommandKind::Move;
      command.x1 = numbers[0];
      command.y1 = numbers[1];
    } else if (verb == "drag") {
      if (!readNumbers(argument, numbers, 4)) { fail("`drag` needs X1 Y1 X2 Y2 in window pixels"); continue; }
      command.kind = ScriptCommandKind::Drag;
      command.x1 = numbers[0], command.y1 = numbers[1], command.x2 = numbers[2], command.y2 = numbers[3];
    } else if (verb == "key") {
      auto combo = parseKeyCombo(argument);
      if (!combo) { fail("`key` needs a key such as ctrl+z, f5, 1 or pagedown"); continue; }
      command.kind = ScriptCommandKind::Key;
      command.key = *combo;
    } else if (verb == "type") {
      if (argument.empty()) { fail("`type` needs the text to type"); continue; }
      command.kind = ScriptCommandKind::Type;
      command.text = unquote(argument);
    } else if (verb == "screenshot" || verb == "save" || verb == "drop") {
      if (argument.empty()) { fail("`" + verb + "` needs a file path"); continue; }
      command.kind = verb == "save"   ? ScriptCommandKind::Save
                     : verb == "drop" ? ScriptCommandKind::Drop
                                      : ScriptCommandKind::Screenshot;
      command.text = unquote(argument);
    } else if (verb == "close") {
      if (!argument.empty()) { fail("`close` takes nothing after it"); continue; }
      command.kind = ScriptCommandKind::Close;
    } else if (verb == "wheel") {
      if (!readNumbers(argument, numbers, 1)) { fail("`wheel` needs the notches to turn (negative: down)"); continue; }
      command.kind = ScriptCommandKind::Wheel;
      command.y1 = numbers[0];
    } else if (verb == "real_time") {
      if (!argument.empty()) { fail("`real_time` takes nothing after it"); continue; }
      command.kind = ScriptCommandKind::RealTime;
    } else if (verb == "wait_until") {
      std::istringstream in{std::string(argument)};
      std::string what, timeout_word;
      int generation = -1;
      double timeout = command.timeout_seconds;
      in >> what;
      // `stopped`, `paused` and `playing` have no number: the run must have ended (after Stop,
      // or on its own), wait at a generation's end (Pause lets the generation in progress
      // finish), or the viewport must play an animation whose recording is ready.
      bool is_state = what == "stopped" || what == "paused" || what == "playing";
      if (is_state) generation = 0;
      else in >> generation;
      bool has_timeout = static_cast<bool>(in >> timeout_word);
      if (has_timeout && (timeout_word != "timeout" || !(in >> timeout) || timeout <= 0)) generation = -1;
      std::string trailing;
      if ((what != "generation" && !is_state) || generation < 0 || (in >> trailing)) {
        fail("`wait_until` needs `generation N`, `stopped`, `paused` or `playing`, and optionally `timeout SECONDS`");
        continue;
      }
      command.kind = what == "stopped"   ? ScriptCommandKind::WaitUntilStopped
                     : what == "paused"  ? ScriptCommandKind::WaitUntilPaused
                     : what == "playing" ? ScriptCommandKind::WaitUntilPlaying
                                         : ScriptCommandKind::WaitUntilGeneration;
      command.count = generation;
      command.timeout_seconds = timeout;
    } else {
      fail("unknown command `" + verb + "`");
      continue;
    }
    commands.push_back(std::move(command));
  }
  if (diagnostics.hasErrors()) return Result<std::vector<ScriptCommand>>::failure(std::move(diagnostics));
  return commands;
}

}  // namespace gac::editor
