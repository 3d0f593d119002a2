// An image view: a framed region showing a texture that the user zooms (mouse wheel, about the
// mouse) and pans (drag with the left or the middle button), with a read-out of the texel under
// the mouse so that the caller can show its value from its own CPU copy of the image.
//
//   ui::ImageReadout px;
//   ui::image_view(ctx, "render##view", tex, w, h, {0, 0}, nullptr, &px);
//   if (px.valid) ui::text(ctx, format_rgba(image.at(px.x, px.y)));
//
// The view (see ImageViewState) is a zoom, in screen pixels per texel, and the texel-space point
// shown at the centre of the frame. Texel space has its origin at the image's top-left corner,
// x right, y down; texel (i, j) covers [i, i+1) × [j, j+1) and uv = texel / (w, h), so v = 0 is
// the top row (the layout of a texture uploaded top row first, like the font atlas).
//
// Behaviour:
//   * "fit" (the initial view) shows the whole image, centred, as large as the frame allows; it
//     follows the frame's size until the user zooms or pans.
//   * wheel over the frame: zoom by 2^(lines / 2) about the mouse (the image point under the
//     mouse stays under it), clamped to [kImageViewMinZoom, kImageViewMaxZoom] (widened to
//     include the fit zoom, so a very large or very small image can always be fitted).
//   * drag (left or middle button, pressed over the frame) pans by the mouse's movement. The
//     frame's centre is kept over the image (the centre stays in [0, w] × [0, h]), so the image
//     can never be lost off-screen.
//   * double-click (two left presses within 0.3 s and 4 pixels) or Home while hovered: back to fit.
//   * zoom >= kImageViewGridZoom: a one-pixel grid on the texel boundaries. The hovered texel is
//     outlined (at least 7 pixels wide, so it shows at low zoom too).
//   * only the visible part of the image is emitted, as one quad whose uvs are the visible
//     sub-rectangle: no clip command, and the quad never leaves the frame.
//   * tex_w or tex_h <= 0: an empty frame, no read-out, the state untouched.
//
// Nearest-neighbour magnification is the backend's sampler setting for `tex`; the view only
// computes uvs.
#pragma once

#include <string_view>

#include "ui/context.h"

namespace ui {

constexpr float kImageViewMinZoom = 1.0f / 16.0f;
constexpr float kImageViewMaxZoom = 256.0f;
constexpr float kImageViewGridZoom = 8.0f;

// What persists between frames. Pass your own to image_view to read or set the view (to link
// two views, or to restore one); with nullptr the view keeps it in the window's storage, keyed
// by the label's id.
struct ImageViewState {
  float zoom = 1.0f;   // screen pixels per texel, > 0
  Vec2 center;         // texel-space point at the frame's centre
  bool fit = true;     // zoom and centre are recomputed from the frame every frame
  // Gesture bookkeeping.
  bool middle_drag = false;          // a middle-button drag that began over the frame
  float last_click_time = -1e9f;     // of the last left press, for double-clicks
  Vec2 last_click_pos;
};

// The texel under the mouse this frame.
struct ImageReadout {
  bool valid = false;  // the mouse is over the image (not just the frame) and the view is hovered
  int x = -1, y = -1;  // integer texel, top-left origin, in [0, w) × [0, h) when valid
  Vec2 texel;          // continuous texel-space position of the mouse
};

// Draws the view in a `size` item (size.x <= 0: the content width; size.y <= 0: the height that
// keeps the image's aspect at that width, clamped to [4, 30] frame heights). `label` gives the
// id and is not shown ("##name" is fine). Returns true on frames the user changed the view
// (zoom, pan, reset to fit).
bool image_view(Context& ctx, std::string_view label, TextureId tex, int tex_w, int tex_h,
                Vec2 size, ImageViewState* state = nullptr, ImageReadout* readout = nullptr);

// --- pure helpers: the view's geometry (no context, no drawing) ---
// Invariant of every helper: screen = frame centre + (texel − state.center) × state.zoom.

// The zoom that shows the whole image in `frame`; 1 when a dimension is <= 0 or the frame is empty.
float image_fit_zoom(const Rect& frame, int tex_w, int tex_h);
// The zoom range allowed for this image in this frame: [min(kMin, fit), max(kMax, fit)].
void image_zoom_limits(const Rect& frame, int tex_w, int tex_h, float* min_zoom, float* max_zoom);

Vec2 image_to_screen(const Rect& frame, const ImageViewState& s, Vec2 texel);
Vec2 screen_to_image(const Rect& frame, const ImageViewState& s, Vec2 screen);

// Sets the fit view (keeps `fit` as it is; the caller decides whether the view follows the frame).
void image_view_fit(ImageViewState* s, const Rect& frame, int tex_w, int tex_h);
// Zooms to `new_zoom` (clamped to image_zoom_limits) keeping the image point under
// `screen_anchor` fixed, then keeps the centre on the image.
void image_view_zoom_at(ImageViewState* s, const Rect& frame, int tex_w, int tex_h,
                        Vec2 screen_anchor, float new_zoom);
// Moves the image by `screen_delta` pixels (the centre moves the other way), centre kept on the image.
void image_view_pan(ImageViewState* s, Vec2 screen_delta, int tex_w, int tex_h);

// The visible part of the image: its screen rectangle (inside `frame`) and the uvs of its
// corners (inside [0, 1]). visible is false when no part of the image is in the frame.
struct ImageQuad {
  bool visible = false;
  Rect rect;
  Vec2 uv0, uv1;
};
ImageQuad image_visible_quad(const Rect& frame, const ImageViewState& s, int tex_w, int tex_h);

}  // namespace ui
