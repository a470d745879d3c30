#include "core/io/json_locations.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <set>
#include <string>

#include "core/util/json_pointer.hpp"

namespace gac::io {

namespace {

void appendUtf8(std::string& out, unsigned code_point) {
  if (code_point < 0x80) {
    out += static_cast<char>(code_point);
  } else if (code_point < 0x800) {
    out += static_cast<char>(0xC0 | (code_point >> 6));
    out += static_cast<char>(0x80 | (code_point & 0x3F));
  } else if (code_point < 0x10000) {
    out += static_cast<char>(0xE0 | (code_point >> 12));
    out += static_cast<char>(0x80 | ((code_point >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (code_point & 0x3F));
  } else {
    out += static_cast<char>(0xF0 | (code_point >> 18));
    out += static_cast<char>(0x80 | ((code_point >> 12) & 0x3F));
    out += static_cast<char>(0x80 | ((code_point >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (code_point & 0x3F));
  }
}

/// A cursor over valid JSON text that counts lines as it goes. The explicit stack (no
/// recursion) keeps deeply nested input from exhausting the call stack.
class Scanner {
 public:
  Scanner(std::string_view text, std::size_t max_depth) : text_(text), max_depth_(max_depth) {}

  JsonLocations run() {
    struct Frame {
      std::string pointer;
      bool is_array = false;
      std::size_t index = 0;
      std::set<std::string> keys;
    };
    std::vector<Frame> stack;
    std::string pointer;  // of the value about to start
    while (true) {
      skipSpace();
      if (atEnd()) return std::move(result_);
      result_.lines[pointer] = line_;
      const char c = text_[pos_];
      bool opened = false;
      if (c == '{' || c == '[') {
        ++pos_;
        skipSpace();
        const char close = c == '{' ? '}' : ']';
        if (!atEnd() && text_[pos_] == close) {
          ++pos_;
        } else {
          if (stack.size() == max_depth_) {
            result_.too_deep = true;
            return std::move(result_);
          }
          stack.push_back(Frame{pointer, c == '[', 0, {}});
          if (c == '[') pointer = stack.back().pointer + "/0";
          else pointer = readKey(stack.back().pointer, stack.back().keys);
          opened = true;
        }
      } else {
        skipScalar();
      }
      if (opened) continue;
      // After a value: a comma starts the next sibling, a bracket closes the container.
      bool next_sibling = false;
      while (!stack.empty() && !next_sibling) {
        skipSpace();
        if (atEnd()) return std::move(result_);
        const char after = text_[pos_++];
        if (after == ',') {
          Frame& top = stack.back();
          pointer = top.is_array ? top.pointer + "/" + std::to_string(++top.index) : readKey(top.pointer, top.keys);
          next_sibling = true;
        } else {
          stack.pop_back();
        }
      }
      if (stack.empty() && !next_sibling) return std::move(result_);
    }
  }

 private:
  bool atEnd() const { return pos_ >= text_.size(); }

  void skipSpace() {
    while (!atEnd() && (text_[pos_] == ' ' || text_[pos_] == '\t' || text_[pos_] == '\n' || text_[pos_] == '\r')) {
      if (text_[pos_] == '\n') ++line_;
      ++pos_;
    }
  }

  void skipScalar() {
    if (text_[pos_] == '"') {
      readString();
      return;
    }
    while (!atEnd() && std::string_view(",]} \t\r\n").find(text_[pos_]) == std::string_view::npos) ++pos_;
  }

  /// Reads `"key" :` and returns the child pointer; notes keys seen twice.
  std::string readKey(const std::string& parent, std::set<std::string>& keys) {
    skipSpace();
    std::string key = readString();
    skipSpace();
    if (!atEnd() && text_[pos_] == ':') ++pos_;
    std::string child = parent + "/" + jsonPointerToken(key);
    if (!keys.insert(key).second) result_.duplicate_keys.push_back(child);
    return child;
  }

  unsigned readHex4() {
    unsigned value = 0;
    for (int i = 0; i < 4 && !atEnd(); ++i, ++pos_) {
      const char h = text_[pos_];
      value = value * 16 + static_cast<unsigned>(h <= '9' ? h - '0' : (h | 0x20) - 'a' + 10);
    }
    return value;
  }

  /// Reads a string literal starting at the opening quote and returns it decoded.
  std::string readString() {
    std::string out;
    if (atEnd() || text_[pos_] != '"') return out;
    ++pos_;
    while (!atEnd() && text_[pos_] != '"') {
      char c = text_[pos_++];
      if (c != '\\' || atEnd()) {
        out += c;
        continue;
      }
      const char escape = text_[pos_++];
      switch (escape) {
        case 'n': out += '\n'; break;
        case 't': out += '\t'; break;
        case 'r': out += '\r'; break;
        case 'b': out += '\b'; break;
        case 'f': out += '\f'; break;
        case 'u': {
          unsigned code = readHex4();
          if (code >= 0xD800 && code < 0xDC00 && pos_ + 1 < text_.size() && text_[pos_] == '\\' && text_[pos_ + 1] == 'u') {
            pos_ += 2;
            code = 0x10000 + ((code - 0xD800) << 10) + (readHex4() - 0xDC00);
          }
          appendUtf8(out, code);
          break;
        }
        default: out += escape;  // \" \\ \/
      }
    }
    ++pos_;  // closing quote
    return out;
  }

  std::string_view text_;
  std::size_t max_depth_;
  std::size_t pos_ = 0;
  int line_ = 1;
  JsonLocations result_;
};

}  // namespace

JsonLocations locateJsonValues(std::string_view text, std::size_t max_depth) {
  return Scanner(text, max_depth).run();
}

int lineOfOffset(std::string_view text, std::size_t offset) {
  offset = std::min(offset, text.size());
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(offset), '\n'));
}

int JsonLocations::lineOf(const std::string& pointer) const {
  for (std::string probe = pointer;; probe.erase(probe.rfind('/'))) {
    if (auto found = lines.find(probe); found != lines.end()) return found->second;
    if (probe.empty()) return 0;
  }
}

int lineOfFirstOverflowingNumber(std::string_view text) {
  bool in_string = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      if (c == '\\') ++i;
      else if (c == '"') in_string = false;
      continue;
    }
    if (c == '"') {
      in_string = true;
      continue;
    }
    if (c != '-' && !std::isdigit(static_cast<unsigned char>(c))) continue;
    std::size_t end = i;
    while (end < text.size() && (std::isdigit(static_cast<unsigned char>(text[end])) || text[end] == '-' ||
                                 text[end] == '+' || text[end] == '.' || text[end] == 'e' || text[end] == 'E'))
      ++end;
    const std::string number(text.substr(i, end - i));
    if (std::isinf(std::strtod(number.c_str(), nullptr))) return lineOfOffset(text, i);
    i = end - 1;
  }
  return 0;
}

}  // namespace gac::io
