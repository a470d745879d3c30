#include "editor/render/shader_program.hpp"

#include <algorithm>
#include <string>
#include <vector>

namespace gac::editor {

namespace {

/// The info log of a shader or program: `get_parameter` is glGetShaderiv or glGetProgramiv,
/// `get_log` the matching glGetShaderInfoLog or glGetProgramInfoLog.
template <typename GetParameter, typename GetLog>
std::string infoLog(GLuint object, GetParameter get_parameter, GetLog get_log) {
  GLint length = 0;
  get_parameter(object, GL_INFO_LOG_LENGTH, &length);
  std::vector<char> log(static_cast<std::size_t>(std::max(length, 1)));
  get_log(object, length, nullptr, log.data());
  return log.data();
}

GLuint compileStage(GLenum stage, const char* source, std::string& error) {
  GLuint shader = glCreateShader(stage);
  glShaderSource(shader, 1, &source, nullptr);
  glCompileShader(shader);
  GLint ok = GL_FALSE;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok == GL_TRUE) return shader;
  error = std::string(stage == GL_VERTEX_SHADER ? "vertex" : "fragment") +
          " shader: " + infoLog(shader, glGetShaderiv, glGetShaderInfoLog);
  glDeleteShader(shader);
  return 0;
}

}  // namespace

ShaderProgram::~ShaderProgram() {
  if (program_) glDeleteProgram(program_);
}

bool ShaderProgram::build(const char* vertex_source, const char* fragment_source, std::string& error) {
  GLuint vertex = compileStage(GL_VERTEX_SHADER, vertex_source, error);
  if (!vertex) return false;
  GLuint fragment = compileStage(GL_FRAGMENT_SHADER, fragment_source, error);
  if (!fragment) {
    glDeleteShader(vertex);
    return false;
  }
  program_ = glCreateProgram();
  glAttachShader(program_, vertex);
  glAttachShader(program_, fragment);
  glLinkProgram(program_);
  glDeleteShader(vertex);
  glDeleteShader(fragment);
  GLint ok = GL_FALSE;
  glGetProgramiv(program_, GL_LINK_STATUS, &ok);
  if (ok == GL_TRUE) return true;
  error = "link: " + infoLog(program_, glGetProgramiv, glGetProgramInfoLog);
  glDeleteProgram(program_);
  program_ = 0;
  return false;
}

void ShaderProgram::setMat4(const char* name, const std::array<float, 16>& value) const {
  glUniformMatrix4fv(uniform(name), 1, GL_FALSE, value.data());
}
void ShaderProgram::setMat3(const char* name, const std::array<float, 9>& value) const {
  glUniformMatrix3fv(uniform(name), 1, GL_FALSE, value.data());
}
void ShaderProgram::setVec4(const char* name, float x, float y, float z, float w) const {
  glUniform4f(uniform(name), x, y, z, w);
}
void ShaderProgram::setVec3(const char* name, float x, float y, float z) const { glUniform3f(uniform(name), x, y, z); }
void ShaderProgram::setFloat(const char* name, float value) const { glUniform1f(uniform(name), value); }
void ShaderProgram::setInt(const char* name, int value) const { glUniform1i(uniform(name), value); }

}  // namespace gac::editor
