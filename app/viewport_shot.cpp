#include "viewport_shot.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/input_error.h"
#include "render/offscreen_target.h"

namespace silclip {

std::vector<std::uint8_t> box_downsample(const std::vector<std::uint8_t>& src, int sw, int sh, int ss,
                                         const float* background) {
  ss = std::max(1, ss);
  const int w = sw / ss, h = sh / ss;
  std::vector<std::uint8_t> out(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 4);
  const double n = static_cast<double>(ss) * ss;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      double r = 0, g = 0, b = 0, a = 0;  // premultiplied sums
      for (int j = 0; j < ss; ++j) {
        const std::uint8_t* p = &src[(static_cast<std::size_t>(y * ss + j) * sw + static_cast<std::size_t>(x * ss)) * 4];
        for (int i = 0; i < ss; ++i, p += 4) {
          const double al = p[3] / 255.0;
          r += p[0] * al, g += p[1] * al, b += p[2] * al, a += al;
        }
      }
      std::uint8_t* q = &out[(static_cast<std::size_t>(y) * w + x) * 4];
      const double alpha = a / n;  // coverage of the block
      if (background) {
        // Over the background: premultiplied colour plus the background where uncovered.
        q[0] = static_cast<std::uint8_t>(std::lround(std::min(255.0, r / n + (1.0 - alpha) * 255.0 * background[0])));
        q[1] = static_cast<std::uint8_t>(std::lround(std::min(255.0, g / n + (1.0 - alpha) * 255.0 * background[1])));
        q[2] = static_cast<std::uint8_t>(std::lround(std::min(255.0, b / n + (1.0 - alpha) * 255.0 * background[2])));
        q[3] = 255;
      } else if (a > 0) {
        q[0] = static_cast<std::uint8_t>(std::lround(std::min(255.0, r / a)));
        q[1] = static_cast<std::uint8_t>(std::lround(std::min(255.0, g / a)));
        q[2] = static_cast<std::uint8_t>(std::lround(std::min(255.0, b / a)));
        q[3] = static_cast<std::uint8_t>(std::lround(255.0 * alpha));
      } else {
        q[0] = q[1] = q[2] = q[3] = 0;
      }
    }
  return out;
}

namespace {

// Pixels whose colour is already weighted by their coverage (the GPU's 2 x 2 averages of a
// picture drawn over transparent black): divided by it for a transparent image, or put over the
// background.
void resolve_premultiplied(std::vector<std::uint8_t>& px, const float* background) {
  for (std::size_t i = 0; i + 3 < px.size(); i += 4) {
    const double a = px[i + 3] / 255.0;
    for (int k = 0; k < 3; ++k) {
      const double c = px[i + k];
      const double v = background ? c + (1.0 - a) * 255.0 * background[k] : (a > 0 ? c / a : 0.0);
      px[i + k] = static_cast<std::uint8_t>(std::lround(std::min(255.0, v)));
    }
    if (background) px[i + 3] = 255;
  }
}

}  // namespace

std::vector<std::uint8_t> render_viewport_shot(Session& s, SharedView& v, const ViewportShot& shot) {
  if (!s.ready()) throw InputError("the model is not ready yet");
  const int ss = std::max(1, std::min(4, shot.supersample));
  if (shot.width < 1 || shot.height < 1) throw InputError("the image needs a size of at least 1 x 1");
  GLint max_rb = 0;
  glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &max_rb);
  const long long W = static_cast<long long>(shot.width) * ss, H = static_cast<long long>(shot.height) * ss;
  if (W > max_rb || H > max_rb)
    throw InputError(std::to_string(shot.width) + " x " + std::to_string(shot.height) + " at " + std::to_string(ss) +
                     "x is " + std::to_string(W) + " x " + std::to_string(H) + ": this GL renders at most " +
                     std::to_string(max_rb) + " pixels a side (a smaller size or less supersampling)");
  OffscreenTarget t = create_offscreen_target(static_cast<int>(W), static_cast<int>(H));
  std::vector<std::uint8_t> px;
  try {
    bind_offscreen_target(t);
    const RenderCamera cam = view_camera(v, static_cast<int>(W), static_cast<int>(H));
    // Supersampled, the box filter antialiases the silhouette: the clipped picture without the
    // antialiasing pass (its lines would be a quarter as wide after the filter, and it is 40 % of
    // the frame on software GL).
    const RenderMode mode = ss > 1 && v.mode == RenderMode::ClippedAA ? RenderMode::Clipped : v.mode;
    bool painted = false;
    const FrameStats st = draw_viewport_picture(s, v, cam, mode, &painted);
    if (!painted && mode == RenderMode::Stencil && !st.fallback) {
      // The winding numbers in the Stencil panel's false colour, as the viewport shows them.
      const std::vector<std::uint8_t> w = read_stencil(t);
      px.resize(w.size() * 4);
      for (std::size_t i = 0; i < w.size(); ++i) winding_colour(static_cast<std::int8_t>(w[i]), &px[4 * i]);
    } else {
      bind_offscreen_target(t);
      // The overlay's lines as thick in the image as in the viewport.
      draw_viewport_extras(s, v, cam, static_cast<float>(ss));
      if (ss == 2 || ss == 4) {
        // The box filter on the GPU: each halving is a linear blit at exactly half the size,
        // whose every sample falls between four texels and so averages them (over transparent
        // black: the colour comes out weighted by coverage). Only the small image is read back.
        OffscreenTarget from = t;
        for (int f = ss; f > 1; f /= 2) {
          OffscreenTarget half = create_offscreen_target(from.width / 2, from.height / 2);
          glBindFramebuffer(GL_READ_FRAMEBUFFER, from.fbo);
          glBindFramebuffer(GL_DRAW_FRAMEBUFFER, half.fbo);
          glBlitFramebuffer(0, 0, from.width, from.height, 0, 0, half.width, half.height, GL_COLOR_BUFFER_BIT, GL_LINEAR);
          if (from.fbo != t.fbo) destroy_offscreen_target(from);
          from = half;
        }
        px = read_rgba(from);
        destroy_offscreen_target(from);
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
        destroy_offscreen_target(t);
        resolve_premultiplied(px, shot.transparent ? nullptr : shot.background);
        return flip_rows(px, shot.width, shot.height, 4);
      }
      px = read_rgba(t);
    }
  } catch (...) {
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    destroy_offscreen_target(t);
    throw;
  }
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  destroy_offscreen_target(t);
  const std::vector<std::uint8_t> small =
      box_downsample(px, static_cast<int>(W), static_cast<int>(H), ss, shot.transparent ? nullptr : shot.background);
  return flip_rows(small, shot.width, shot.height, 4);
}

}  // namespace silclip
