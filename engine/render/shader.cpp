#include "render/shader.h"

#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <vector>

#include "core/atomic_file.h"
#include "core/error.h"

namespace evo {

namespace fs = std::filesystem;

namespace {

std::string executable_dir() {
  std::vector<char> buf(4096);
  const ssize_t n = readlink("/proc/self/exe", buf.data(), buf.size() - 1);
  if (n <= 0) return {};
  return fs::path(std::string(buf.data(), size_t(n))).parent_path().string();
}

std::string first_error_line(const std::string& log) {
  std::istringstream in(log);
  std::string line;
  while (std::getline(in, line))
    if (!line.empty()) return line;
  return "unknown error";
}

GLuint compile(GLenum kind, const std::string& source, const std::string& name) {
  const GLuint s = glCreateShader(kind);
  const char* text = source.c_str();
  glShaderSource(s, 1, &text, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    GLint len = 0;
    glGetShaderiv(s, GL_INFO_LOG_LENGTH, &len);
    std::string log(size_t(std::max(len, 1)), '\0');
    glGetShaderInfoLog(s, len, nullptr, log.data());
    glDeleteShader(s);
    throw InputError(input_message(name, "", first_error_line(log)));
  }
  return s;
}

}  // namespace

std::string find_shader_dir() {
  std::vector<std::string> tried;
  if (const char* env = std::getenv("EVQ_SHADER_DIR"); env && *env) tried.push_back(env);
  if (std::string exe = executable_dir(); !exe.empty()) tried.push_back(exe + "/shaders");
  tried.push_back(std::string(EVQ_SOURCE_DIR) + "/shaders");
  for (const std::string& d : tried) {
    std::error_code ec;
    if (fs::exists(fs::path(d) / "common.glsl", ec)) return d;
  }
  std::string all;
  for (const std::string& d : tried) all += (all.empty() ? "" : ", ") + d;
  throw InputError(input_message("shaders", "", "common.glsl not found in " + all));
}

std::string load_shader_source(const std::string& dir, const std::string& file) {
  const std::string text = read_file(dir + "/" + file, 1u << 20);
  std::istringstream in(text);
  std::ostringstream out;
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    const auto pos = line.find("#include");
    if (pos != std::string::npos && line.find_first_not_of(" \t") == pos) {
      const auto q0 = line.find('"', pos), q1 = line.rfind('"');
      if (q0 == std::string::npos || q1 <= q0)
        throw InputError(input_message(file, "line " + std::to_string(line_no), "#include needs a quoted file name"));
      out << read_file(dir + "/" + line.substr(q0 + 1, q1 - q0 - 1), 1u << 20) << "\n";
      // Keep the driver's line numbers pointing into this file.
      out << "#line " << (line_no + 1) << "\n";
    } else {
      out << line << "\n";
    }
  }
  return out.str();
}

ShaderProgram::~ShaderProgram() {
  if (id_) glDeleteProgram(id_);
}

void ShaderProgram::load(const std::string& dir, const std::string& vertex_file, const std::string& fragment_file) {
  const GLuint vs = compile(GL_VERTEX_SHADER, load_shader_source(dir, vertex_file), vertex_file);
  GLuint fs_id = 0;
  try {
    fs_id = compile(GL_FRAGMENT_SHADER, load_shader_source(dir, fragment_file), fragment_file);
  } catch (...) {
    glDeleteShader(vs);
    throw;
  }
  const GLuint p = glCreateProgram();
  glAttachShader(p, vs);
  glAttachShader(p, fs_id);
  glLinkProgram(p);
  glDeleteShader(vs);
  glDeleteShader(fs_id);
  GLint ok = 0;
  glGetProgramiv(p, GL_LINK_STATUS, &ok);
  if (!ok) {
    GLint len = 0;
    glGetProgramiv(p, GL_INFO_LOG_LENGTH, &len);
    std::string log(size_t(std::max(len, 1)), '\0');
    glGetProgramInfoLog(p, len, nullptr, log.data());
    glDeleteProgram(p);
    throw InputError(input_message(vertex_file + " + " + fragment_file, "link", first_error_line(log)));
  }
  if (id_) glDeleteProgram(id_);
  id_ = p;
}

void ShaderProgram::use() const { glUseProgram(id_); }

GLint ShaderProgram::uniform(const char* name) const { return glGetUniformLocation(id_, name); }

}  // namespace evo
