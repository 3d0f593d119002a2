// silclip — GLSL programs from the files in assets/shaders.
//
// The shader folder is SILCLIP_ASSET_DIR/shaders (set by CMake for silclip_render); when that
// folder is missing (an installed or moved binary) it falls back to assets/shaders next to the
// executable, then to ../assets/shaders. Every failure throws GlError with one line that names
// the file and carries the GL info log (its newlines folded into "; ").
#pragma once
#include <epoxy/gl.h>

#include <stdexcept>
#include <string>

namespace silclip {

class GlError : public std::runtime_error {
 public:
  explicit GlError(const std::string& one_line) : std::runtime_error(one_line) {}
};

// The folder the shader files are read from (no trailing slash). Throws GlError when neither
// SILCLIP_ASSET_DIR/shaders nor a folder next to the executable exists.
std::string shader_dir();

// Compiles shader_dir()/vert_file and shader_dir()/frag_file and links them into a program.
// Returns the program name; the caller owns it (glDeleteProgram). Throws GlError.
GLuint load_program(const std::string& vert_file, const std::string& frag_file);

// The same from source text; `name` only labels the error messages.
GLuint link_program_from_source(const std::string& vert_src, const std::string& frag_src,
                                const std::string& name);

// glGetUniformLocation that throws GlError when the uniform is missing or optimised away, so a
// renamed uniform is caught at start-up instead of silently drawing wrong.
GLint uniform_location(GLuint program, const char* uniform, const std::string& program_name);

}  // namespace silclip
