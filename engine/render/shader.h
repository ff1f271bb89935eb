#pragma once
// GLSL programs loaded from files at run time, so the look can be tuned without a rebuild.
// A line `#include "name.glsl"` is replaced by that file (one level, from the same folder).
#include <string>
#include <utility>

#include <GL/gl.h>
#include <GL/glext.h>

namespace evo {

// The folder holding the shaders: $EVQ_SHADER_DIR if set, else shaders/ next to the
// executable, else the source tree's shaders/ (EVQ_SOURCE_DIR). The first that holds
// common.glsl wins; throws InputError naming every place tried.
std::string find_shader_dir();

class ShaderProgram {
 public:
  ShaderProgram() = default;
  ~ShaderProgram();
  ShaderProgram(const ShaderProgram&) = delete;
  ShaderProgram& operator=(const ShaderProgram&) = delete;

  // Compiles and links dir/vertex_file and dir/fragment_file. Throws InputError with the
  // file name and the driver's first error line on failure.
  void load(const std::string& dir, const std::string& vertex_file, const std::string& fragment_file);
  GLuint id() const { return id_; }
  void swap(ShaderProgram& other) { std::swap(id_, other.id_); }
  void use() const;
  GLint uniform(const char* name) const;

 private:
  GLuint id_ = 0;
};

// The source of dir/file with its #include lines expanded.
std::string load_shader_source(const std::string& dir, const std::string& file);

}  // namespace evo
