#pragma once
// A linked GLSL program with its uniform locations looked up by name.

#include <epoxy/gl.h>

#include <array>
#include <string>

namespace gac::editor {

class ShaderProgram {
 public:
  ShaderProgram() = default;
  ShaderProgram(const ShaderProgram&) = delete;
  ShaderProgram& operator=(const ShaderProgram&) = delete;
  ~ShaderProgram();

  /// Compiles and links; on failure returns false and fills `error` with the GL log.
  bool build(const char* vertex_source, const char* fragment_source, std::string& error);
  void use() const { glUseProgram(program_); }
  GLint uniform(const char* name) const { return glGetUniformLocation(program_, name); }
  void setMat4(const char* name, const std::array<float, 16>& value) const;
  void setMat3(const char* name, const std::array<float, 9>& value) const;
  void setVec4(const char* name, float x, float y, float z, float w) const;
  void setVec3(const char* name, float x, float y, float z) const;
  void setFloat(const char* name, float value) const;
  void setInt(const char* name, int value) const;

 private:
  GLuint program_ = 0;
};

}  // namespace gac::editor
