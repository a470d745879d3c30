#pragma once
// A small streaming JSON writer for the editor's own outputs (--dump-state); the
// project files themselves go through core/io.

#include <optional>
#include <string>
#include <vector>

#include "core/model/vec3.hpp"

namespace gac::editor {

class JsonWriter {
 public:
  void beginObject(const char* key = nullptr);
  void endObject();
  void beginArray(const char* key = nullptr);
  void endArray();
  void value(const char* key, const std::string& text);
  void value(const char* key, const char* text) { value(key, std::string(text)); }
  void value(const char* key, double number);
  void value(const char* key, int number);
  void value(const char* key, std::size_t number);
  void value(const char* key, bool flag);
  void value(const char* key, const Vec3& v);
  void value(const char* key, const std::optional<double>& number);
  void null(const char* key);
  /// The document written so far, with a final newline.
  std::string str() const { return out_ + "\n"; }

 private:
  void prefix(const char* key);
  /// Opens an object or array (`bracket` { or [) under `key`; close() ends it with } or ].
  void open(const char* key, char bracket);
  void close(char bracket);
  std::string out_;
  std::vector<bool> first_;  // per open container: nothing written into it yet
};

/// `text` as a JSON string literal.
std::string jsonQuoted(const std::string& text);

}  // namespace gac::editor
