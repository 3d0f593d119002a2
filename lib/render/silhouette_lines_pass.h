// silclip — antialiased lines for the silhouette (paper §6) and the contour view: each segment a
// screen-space quad with analytic coverage (assets/shaders/aa_line.*), since the core profile
// has neither wide nor smooth lines.
#pragma once
#include <epoxy/gl.h>

#include <cstddef>

#include <glm/glm.hpp>

namespace silclip {

struct SilhouetteLinesPass {
  GLuint program = 0, vao = 0, vbo = 0, ebo = 0;
  GLint u_mvp = -1, u_viewport = -1, u_half_width = -1, u_side = -1, u_mask = -1;
  GLsizei index_count = 0;
};

SilhouetteLinesPass create_silhouette_lines_pass();
void destroy_silhouette_lines_pass(SilhouetteLinesPass& p);
// segments: 6 floats each (p0, p1, relative to the mvp's origin); colors: 4 floats each (RGBA),
// or null for opaque white.
void upload_segments(SilhouetteLinesPass& p, const float* segments, std::size_t count, const float* colors);
enum class LineBlend {
  Over,             // colour over the target, alpha max (the contour view)
  AlphaMax,         // coverage into alpha only, max with what is there (one-sided AA)
  SilhouetteOutside,  // the AA pass, pixels outside the silhouette: alpha = max(alpha, coverage)
  SilhouetteInside,   // the AA pass, pixels inside: alpha = min(alpha, coverage)
};
// Depth test off (depth_test: on, GL_LEQUAL against the bound target's depth, no depth write).
// The Silhouette* modes read `mask_texture` (R8, 1 where the stencil is non-zero, same size as
// the target) to tell the interior side of each edge. Leaves blending off, the depth test off
// and the colour mask all on.
void draw_segments(const SilhouetteLinesPass& p, const glm::mat4& mvp, int width, int height, float half_width_px,
                   LineBlend blend, GLuint mask_texture = 0, bool depth_test = false);

}  // namespace silclip
