#include "render/shader_program.h"

#include <stdexcept>
#include <vector>

#include "render/gl_api.h"
#include "render/shader_sources.h"

namespace dtf::render {
namespace {

GLuint compile(GLenum stage, const std::string& name) {
  const std::string& source = embeddedShaderSource(name);
  GLuint shader = gl::CreateShader(stage);
  const char* text = source.c_str();
  gl::ShaderSource(shader, 1, &text, nullptr);
  gl::CompileShader(shader);
  GLint ok = 0;
  gl::GetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    GLint length = 0;
    gl::GetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
    std::vector<char> log(length + 1, '\0');
    gl::GetShaderInfoLog(shader, length, nullptr, log.data());
    gl::DeleteShader(shader);
    throw std::runtime_error("shaders/" + name + ": " + log.data());
  }
  return shader;
}

}  // namespace

ShaderProgram::ShaderProgram(const std::string& vertex, const std::string& fragment,
                             const std::string& geometry) {
  std::vector<GLuint> shaders = {compile(GL_VERTEX_SHADER, vertex), compile(GL_FRAGMENT_SHADER, fragment)};
  if (!geometry.empty()) shaders.push_back(compile(GL_GEOMETRY_SHADER, geometry));
  program_ = gl::CreateProgram();
  for (GLuint s : shaders) gl::AttachShader(program_, s);
  gl::LinkProgram(program_);
  for (GLuint s : shaders) {
    gl::DetachShader(program_, s);
    gl::DeleteShader(s);
  }
  GLint ok = 0;
  gl::GetProgramiv(program_, GL_LINK_STATUS, &ok);
  if (!ok) {
    GLint length = 0;
    gl::GetProgramiv(program_, GL_INFO_LOG_LENGTH, &length);
    std::vector<char> log(length + 1, '\0');
    gl::GetProgramInfoLog(program_, length, nullptr, log.data());
    gl::DeleteProgram(program_);
    throw std::runtime_error("linking " + vertex + " + " + fragment + ": " + log.data());
  }
}

ShaderProgram::~ShaderProgram() { gl::DeleteProgram(program_); }

void ShaderProgram::use() const { gl::UseProgram(program_); }

int ShaderProgram::location(const char* name) {
  auto it = locations_.find(name);
  if (it == locations_.end()) it = locations_.emplace(name, gl::GetUniformLocation(program_, name)).first;
  return it->second;
}

void ShaderProgram::set(const char* name, int value) { gl::Uniform1i(location(name), value); }
void ShaderProgram::set(const char* name, float value) { gl::Uniform1f(location(name), value); }
void ShaderProgram::set(const char* name, const Eigen::Vector2f& v) { gl::Uniform2f(location(name), v.x(), v.y()); }
void ShaderProgram::set(const char* name, const Eigen::Vector3f& v) {
  gl::Uniform3f(location(name), v.x(), v.y(), v.z());
}
void ShaderProgram::set(const char* name, const Eigen::Matrix3f& m) {
  gl::UniformMatrix3fv(location(name), 1, GL_FALSE, m.data());  // Eigen is column-major, as GL
}
void ShaderProgram::set(const char* name, const Eigen::Matrix4f& m) {
  gl::UniformMatrix4fv(location(name), 1, GL_FALSE, m.data());
}

}  // namespace dtf::render
