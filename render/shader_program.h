// A linked GLSL program built from embedded shaders/*.glsl sources, with uniform setters that
// look locations up once.
#pragma once
#include <Eigen/Core>
#include <string>
#include <unordered_map>

namespace dtf::render {

class ShaderProgram {
 public:
  // Names of embedded files (e.g. "mesh.vert.glsl"); geometry may be empty. Needs a current
  // context. Throws std::runtime_error with the compiler log on failure.
  ShaderProgram(const std::string& vertex, const std::string& fragment,
                const std::string& geometry = "");
  ~ShaderProgram();
  ShaderProgram(const ShaderProgram&) = delete;
  ShaderProgram& operator=(const ShaderProgram&) = delete;

  void use() const;
  // Setters on the program in use; a uniform the compiler removed is ignored.
  void set(const char* name, int value);
  void set(const char* name, float value);
  void set(const char* name, const Eigen::Vector2f& value);
  void set(const char* name, const Eigen::Vector3f& value);
  void set(const char* name, const Eigen::Matrix3f& value);
  void set(const char* name, const Eigen::Matrix4f& value);

 private:
  int location(const char* name);
  unsigned program_ = 0;
  std::unordered_map<std::string, int> locations_;
};

}  // namespace dtf::render
