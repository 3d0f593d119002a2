#include "render/gl_program.h"

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

namespace fs = std::filesystem;

namespace silclip {
namespace {

// The info log on one line: trailing whitespace dropped, inner newlines folded into "; ".
std::string one_line(std::string log) {
  while (!log.empty() && (log.back() == '\n' || log.back() == '\r' || log.back() == ' ' ||
                          log.back() == '\0'))
    log.pop_back();
  std::string out;
  out.reserve(log.size());
  for (char ch : log) {
    if (ch == '\r') continue;
    if (ch == '\n')
      out += "; ";
    else
      out += ch;
  }
  return out.empty() ? std::string("(no info log)") : out;
}

// A shader or a program built: `status` (GL_COMPILE_STATUS, GL_LINK_STATUS) of `object` is
// GL_TRUE. Otherwise the object is deleted and a GlError "<failure>: <its info log on one line>"
// thrown. get_iv, get_log, remove: glGetShaderiv, glGetShaderInfoLog, glDeleteShader, or the
// program's.
template <class GetIv, class GetLog, class Remove>
void check_built(GLuint object, GLenum status, GetIv get_iv, GetLog get_log, Remove remove,
                 const std::string& failure) {
  GLint ok = GL_FALSE;
  get_iv(object, status, &ok);
  if (ok == GL_TRUE) return;
  GLint len = 0;
  get_iv(object, GL_INFO_LOG_LENGTH, &len);
  std::vector<char> buf(static_cast<size_t>(std::max(len, 1)));
  get_log(object, static_cast<GLsizei>(buf.size()), nullptr, buf.data());
  const std::string log = one_line(std::string(buf.data()));
  remove(object);
  throw GlError(failure + ": " + log);
}

GLuint compile(GLenum type, const std::string& src, const std::string& name) {
  GLuint s = glCreateShader(type);
  if (s == 0) throw GlError("cannot create a shader for " + name + " (is a GL context current?)");
  const char* text = src.c_str();
  glShaderSource(s, 1, &text, nullptr);
  glCompileShader(s);
  check_built(s, GL_COMPILE_STATUS, glGetShaderiv, glGetShaderInfoLog, glDeleteShader,
              "shader " + name + " does not compile");
  return s;
}

std::string read_text(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw GlError("cannot read shader " + path + ": the file is missing or unreadable");
  std::ostringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

fs::path executable_dir() {
  std::error_code ec;
  fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::path() : exe.parent_path();
}

}  // namespace

std::string shader_dir() {
  std::error_code ec;
  std::vector<fs::path> tried;
#ifdef SILCLIP_ASSET_DIR
  tried.push_back(fs::path(SILCLIP_ASSET_DIR) / "shaders");
#endif
  const fs::path exe_dir = executable_dir();
  if (!exe_dir.empty()) {
    tried.push_back(exe_dir / "assets" / "shaders");
    tried.push_back(exe_dir.parent_path() / "assets" / "shaders");
  }
  for (const fs::path& p : tried)
    if (fs::is_directory(p, ec)) return p.string();
  std::string list;
  for (const fs::path& p : tried) list += (list.empty() ? "" : ", ") + p.string();
  throw GlError("cannot find the shader folder (tried " + (list.empty() ? "nothing" : list) +
                "): copy assets/ next to the executable");
}

namespace {

GLuint link(const std::string& vert_src, const std::string& vert_label,
            const std::string& frag_src, const std::string& frag_label, const std::string& name) {
  GLuint vs = compile(GL_VERTEX_SHADER, vert_src, vert_label);
  GLuint fs_ = 0;
  try {
    fs_ = compile(GL_FRAGMENT_SHADER, frag_src, frag_label);
  } catch (...) {
    glDeleteShader(vs);
    throw;
  }
  GLuint prog = glCreateProgram();
  glAttachShader(prog, vs);
  glAttachShader(prog, fs_);
  glLinkProgram(prog);
  glDetachShader(prog, vs);
  glDetachShader(prog, fs_);
  glDeleteShader(vs);
  glDeleteShader(fs_);
  check_built(prog, GL_LINK_STATUS, glGetProgramiv, glGetProgramInfoLog, glDeleteProgram,
              "program " + name + " does not link");
  return prog;
}

}  // namespace

GLuint link_program_from_source(const std::string& vert_src, const std::string& frag_src,
                                const std::string& name) {
  return link(vert_src, name + " (vertex)", frag_src, name + " (fragment)", name);
}

GLuint load_program(const std::string& vert_file, const std::string& frag_file) {
  const fs::path dir = shader_dir();
  const std::string vs = read_text((dir / vert_file).string());
  const std::string fs_ = read_text((dir / frag_file).string());
  return link(vs, (dir / vert_file).string(), fs_, (dir / frag_file).string(),
              vert_file + " + " + frag_file);
}

GLint uniform_location(GLuint program, const char* uniform, const std::string& program_name) {
  GLint loc = glGetUniformLocation(program, uniform);
  if (loc < 0)
    throw GlError("program " + program_name + " has no active uniform " + uniform +
                  " (renamed or unused in the shader?)");
  return loc;
}

}  // namespace silclip
