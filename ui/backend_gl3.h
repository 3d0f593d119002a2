// The OpenGL 3.3 core renderer of the UI toolkit: draws a frame's DrawData into the bound
// framebuffer. Needs a current 3.3 core context (libepoxy resolves the entry points).
//
//   ui::Gl3Renderer renderer;
//   if (!renderer.init(&error)) ...;
//   each frame:  ctx.begin_frame(); renderer.update_font(ctx); ...widgets...; ctx.end_frame();
//                renderer.render(ctx.draw_data(), fb_width, fb_height);
//   at the end:  renderer.shutdown();   (with the context still current)
//
// Conventions:
//   * a TextureId is a GL texture name (texture_id() / gl_texture() convert). TextureId 0 draws
//     with the font atlas: draw lists built before update_font first set ctx.font_texture.
//   * the font atlas is a GL_R8 texture swizzled to sample as (1, 1, 1, alpha), with NEAREST
//     filtering: glyphs are baked at the size they are drawn and placed on whole pixels, so
//     each texel is one pixel and any filtering would only blur. User images are RGBA8 and
//     go through the same shader (colour = vertex colour × texel).
//   * vertex colours are straight alpha; blending is straight-alpha "over" on colour and
//     "over" on alpha (the framebuffer ends up with coverage in alpha, like render's images).
//   * DrawData::display_size maps to the whole viewport (0, 0, fb_width, fb_height); it is
//     already in framebuffer pixels on every platform here, so the two normally agree.
//   * clip rectangles become scissor boxes: a pixel is drawn when its centre lies in the
//     rectangle (edges rounded to the nearest pixel boundary), y flipped to GL's bottom-left
//     origin; commands whose box is empty are skipped. Callbacks are always called.
//
// render() saves the GL state it changes and restores it before returning: program, VAO,
// array buffer, texture unit 0's 2-D texture and sampler, the active texture unit, blending
// (enable, equation, functions), depth/stencil/scissor/cull/primitive-restart enables, the
// scissor box, the viewport and the polygon mode. It leaves the framebuffer binding alone.
#pragma once

#include <epoxy/gl.h>

#include <cstdint>
#include <string>

#include "ui/context.h"

namespace ui {

class Gl3Renderer {
 public:
  Gl3Renderer() = default;
  Gl3Renderer(const Gl3Renderer&) = delete;
  Gl3Renderer& operator=(const Gl3Renderer&) = delete;
  ~Gl3Renderer();  // frees nothing: GL objects need the context, call shutdown() while current

  // Compiles the shaders and creates the buffers and the (empty) font texture. On failure
  // puts one line in *error (the shader log, squeezed to one line), frees what it made and
  // returns false. Calling it again after success is a no-op that returns true.
  bool init(std::string* error);
  bool initialized() const { return program_ != 0; }

  // Uploads the font atlas when ctx.font().version() differs from the one last uploaded (the
  // context rebuilds the font in begin_frame when the content scale changes), and sets
  // ctx.font_texture. The texture name never changes, so draw lists that already hold it
  // stay valid. Call between begin_frame and the first window.
  void update_font(Context& ctx);
  // How many times the atlas was uploaded (tests: a scale change re-uploads it).
  int font_uploads() const { return font_uploads_; }
  GLuint font_texture() const { return font_texture_; }

  // Draws every list, back to front, over what the framebuffer holds (it does not clear).
  void render(const DrawData& data, int fb_width, int fb_height);

  // Deletes the GL objects (the context must be current). Safe to call twice.
  void shutdown();

  // User images: a TextureId is the GL texture name.
  static TextureId texture_id(GLuint texture) { return static_cast<TextureId>(texture); }
  static GLuint gl_texture(TextureId id) { return static_cast<GLuint>(id); }

 private:
  // The renderer's own state, set before the first command and again after each callback.
  void setup_state(const DrawData& data, int fb_width, int fb_height);

  GLuint program_ = 0;
  GLint proj_location_ = -1;
  GLint texture_location_ = -1;
  GLuint vao_ = 0, vbo_ = 0, ebo_ = 0;
  GLuint font_texture_ = 0;
  std::uint32_t font_version_ = 0;  // the font version in the texture (0: none yet)
  int font_uploads_ = 0;
};

// A GL_RGBA8 texture of w × h pixels, rows top first (so uv (0, 0) is the top-left corner, as
// everywhere in the UI), LINEAR or NEAREST filtered, clamped to the edge. Returns its name;
// delete it with glDeleteTextures. Leaves the active unit's 2-D binding as it was.
GLuint create_texture_rgba8(int width, int height, const std::uint8_t* rgba_top_row_first,
                            bool linear = true);

}  // namespace ui
