#include "editor/app/json_writer.hpp"

#include <cmath>
#include <cstdio>

namespace gac::editor {

std::string jsonQuoted(const std::string& text) {
  std::string out = "\"";
  for (unsigned char c : text) {
    if (c == '"' || c == '\\') out += '\\', out += static_cast<char>(c);
    else if (c == '\n') out += "\\n";
    else if (c < 0x20) {
      char buffer[8];
      std::snprintf(buffer, sizeof buffer, "\\u%04x", c);
      out += buffer;
    } else out += static_cast<char>(c);
  }
  return out + "\"";
}

namespace {
std::string number(double v) {
  if (!std::isfinite(v)) return "null";
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.12g", v);
  return buffer;
}
}  // namespace

void JsonWriter::prefix(const char* key) {
  if (!first_.empty()) {
    if (!first_.back()) out_ += ",";
    first_.back() = false;
    out_ += "\n" + std::string(first_.size() * 2, ' ');
  }
  if (key) out_ += jsonQuoted(key) + ": ";
}

void JsonWriter::open(const char* key, char bracket) {
  prefix(key);
  out_ += bracket;
  first_.push_back(true);
}

void JsonWriter::close(char bracket) {
  bool empty = first_.back();
  first_.pop_back();
  if (!empty) out_ += "\n" + std::string(first_.size() * 2, ' ');
  out_ += bracket;
}

void JsonWriter::beginObject(const char* key) { open(key, '{'); }
void JsonWriter::endObject() { close('}'); }
void JsonWriter::beginArray(const char* key) { open(key, '['); }
void JsonWriter::endArray() { close(']'); }

void JsonWriter::value(const char* key, const std::string& text) { prefix(key), out_ += jsonQuoted(text); }
void JsonWriter::value(const char* key, double v) { prefix(key), out_ += number(v); }
void JsonWriter::value(const char* key, int v) { prefix(key), out_ += std::to_string(v); }
void JsonWriter::value(const char* key, std::size_t v) { prefix(key), out_ += std::to_string(v); }
void JsonWriter::value(const char* key, bool flag) { prefix(key), out_ += flag ? "true" : "false"; }
void JsonWriter::value(const char* key, const Vec3& v) {
  prefix(key);
  out_ += "[" + number(v.x) + ", " + number(v.y) + ", " + number(v.z) + "]";
}
void JsonWriter::value(const char* key, const std::optional<double>& v) {
  if (v) value(key, *v);
  else null(key);
}
void JsonWriter::null(const char* key) { prefix(key), out_ += "null"; }

}  // namespace gac::editor
