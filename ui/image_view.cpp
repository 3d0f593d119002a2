#include "ui/image_view.h"

#include <algorithm>
#include <cmath>

#include "ui/layout.h"

namespace ui {
namespace {

constexpr float kDoubleClickSeconds = 0.3f;
constexpr float kDoubleClickPixels = 4.0f;  // logical pixels, times the content scale
constexpr float kMinOutlinePixels = 7.0f;   // the hovered-texel outline's smallest side

Vec2 frame_center(const Rect& f) { return {(f.x0 + f.x1) * 0.5f, (f.y0 + f.y1) * 0.5f}; }

// The state of a view without a caller-owned ImageViewState lives in the window's storage
// under keys derived from the item id: one entry per field.
enum StorageField : int { kZoom = 1, kCenterX, kCenterY, kFlags, kClickTime, kClickX, kClickY };
enum StorageFlags : int { kFlagFit = 1, kFlagMiddleDrag = 2 };

ImageViewState load_state(const Storage& st, Id id) {
  ImageViewState s;
  s.zoom = st.get_float(hash_int(kZoom, id), 1.0f);
  s.center = {st.get_float(hash_int(kCenterX, id)), st.get_float(hash_int(kCenterY, id))};
  const int flags = st.get_int(hash_int(kFlags, id), kFlagFit);
  s.fit = flags & kFlagFit;
  s.middle_drag = flags & kFlagMiddleDrag;
  s.last_click_time = st.get_float(hash_int(kClickTime, id), -1e9f);
  s.last_click_pos = {st.get_float(hash_int(kClickX, id)), st.get_float(hash_int(kClickY, id))};
  return s;
}

void save_state(Storage& st, Id id, const ImageViewState& s) {
  st.set_float(hash_int(kZoom, id), s.zoom);
  st.set_float(hash_int(kCenterX, id), s.center.x);
  st.set_float(hash_int(kCenterY, id), s.center.y);
  st.set_int(hash_int(kFlags, id), (s.fit ? kFlagFit : 0) | (s.middle_drag ? kFlagMiddleDrag : 0));
  st.set_float(hash_int(kClickTime, id), s.last_click_time);
  st.set_float(hash_int(kClickX, id), s.last_click_pos.x);
  st.set_float(hash_int(kClickY, id), s.last_click_pos.y);
}

void clamp_center(ImageViewState* s, int tex_w, int tex_h) {
  s->center.x = std::clamp(s->center.x, 0.0f, static_cast<float>(tex_w));
  s->center.y = std::clamp(s->center.y, 0.0f, static_cast<float>(tex_h));
}

Vec2 item_size(Context& ctx, Vec2 size, int tex_w, int tex_h) {
  if (size.x <= 0.0f) size.x = content_width(ctx);
  if (size.y <= 0.0f) {
    const float fh = ctx.frame_height();
    const float aspect_h = tex_w > 0 && tex_h > 0
                               ? size.x * static_cast<float>(tex_h) / static_cast<float>(tex_w)
                               : 10.0f * fh;
    size.y = std::round(std::clamp(aspect_h, 4.0f * fh, 30.0f * fh));
  }
  return size;
}

// One-pixel lines on the texel boundaries inside the visible quad.
void draw_grid(DrawList& dl, const Rect& frame, const ImageViewState& s, const ImageQuad& q) {
  const Color grid = rgba(128, 128, 128, 90);
  const Vec2 t0 = screen_to_image(frame, s, {q.rect.x0, q.rect.y0});
  const Vec2 t1 = screen_to_image(frame, s, {q.rect.x1, q.rect.y1});
  for (float tx = std::ceil(t0.x); tx <= std::floor(t1.x); tx += 1.0f) {
    const float x = std::min(std::round(image_to_screen(frame, s, {tx, 0.0f}).x), q.rect.x1 - 1.0f);
    dl.add_rect_filled({std::max(x, q.rect.x0), q.rect.y0, std::max(x, q.rect.x0) + 1.0f, q.rect.y1}, grid);
  }
  for (float ty = std::ceil(t0.y); ty <= std::floor(t1.y); ty += 1.0f) {
    const float y = std::min(std::round(image_to_screen(frame, s, {0.0f, ty}).y), q.rect.y1 - 1.0f);
    dl.add_rect_filled({q.rect.x0, std::max(y, q.rect.y0), q.rect.x1, std::max(y, q.rect.y0) + 1.0f}, grid);
  }
}

// A dark-then-light outline around texel (x, y), kept inside the frame.
void draw_hovered_texel(DrawList& dl, const Rect& frame, const ImageViewState& s, int x, int y,
                        float scale) {
  const Vec2 a = image_to_screen(frame, s, {static_cast<float>(x), static_cast<float>(y)});
  const Vec2 b = image_to_screen(frame, s, {static_cast<float>(x + 1), static_cast<float>(y + 1)});
  Rect r{std::round(a.x), std::round(a.y), std::round(b.x), std::round(b.y)};
  const float min_side = std::round(kMinOutlinePixels * scale);
  if (r.width() < min_side) {
    const float cx = std::round((a.x + b.x) * 0.5f - min_side * 0.5f);
    r.x0 = cx, r.x1 = cx + min_side;
  }
  if (r.height() < min_side) {
    const float cy = std::round((a.y + b.y) * 0.5f - min_side * 0.5f);
    r.y0 = cy, r.y1 = cy + min_side;
  }
  r = intersect(Rect{r.x0 - 1.0f, r.y0 - 1.0f, r.x1 + 1.0f, r.y1 + 1.0f}, frame);
  if (r.empty()) return;
  dl.add_rect(r, rgba(0, 0, 0, 200));
  dl.add_rect({r.x0 + 1.0f, r.y0 + 1.0f, r.x1 - 1.0f, r.y1 - 1.0f}, rgba(255, 255, 255, 230));
}

}  // namespace

float image_fit_zoom(const Rect& frame, int tex_w, int tex_h) {
  if (tex_w <= 0 || tex_h <= 0 || frame.empty()) return 1.0f;
  return std::min(frame.width() / static_cast<float>(tex_w), frame.height() / static_cast<float>(tex_h));
}

void image_zoom_limits(const Rect& frame, int tex_w, int tex_h, float* min_zoom, float* max_zoom) {
  const float fit = image_fit_zoom(frame, tex_w, tex_h);
  *min_zoom = std::min(kImageViewMinZoom, fit);
  *max_zoom = std::max(kImageViewMaxZoom, fit);
}

Vec2 image_to_screen(const Rect& frame, const ImageViewState& s, Vec2 texel) {
  return frame_center(frame) + (texel - s.center) * s.zoom;
}

Vec2 screen_to_image(const Rect& frame, const ImageViewState& s, Vec2 screen) {
  return s.center + (screen - frame_center(frame)) * (1.0f / s.zoom);
}

void image_view_fit(ImageViewState* s, const Rect& frame, int tex_w, int tex_h) {
  s->zoom = image_fit_zoom(frame, tex_w, tex_h);
  s->center = {std::max(tex_w, 0) * 0.5f, std::max(tex_h, 0) * 0.5f};
}

void image_view_zoom_at(ImageViewState* s, const Rect& frame, int tex_w, int tex_h,
                        Vec2 screen_anchor, float new_zoom) {
  float lo, hi;
  image_zoom_limits(frame, tex_w, tex_h, &lo, &hi);
  const Vec2 anchor = screen_to_image(frame, *s, screen_anchor);
  s->zoom = std::clamp(new_zoom, lo, hi);
  // Solve image_to_screen(anchor) == screen_anchor for the centre.
  s->center = anchor - (screen_anchor - frame_center(frame)) * (1.0f / s->zoom);
  clamp_center(s, tex_w, tex_h);
}

void image_view_pan(ImageViewState* s, Vec2 screen_delta, int tex_w, int tex_h) {
  s->center = s->center - screen_delta * (1.0f / s->zoom);
  clamp_center(s, tex_w, tex_h);
}

ImageQuad image_visible_quad(const Rect& frame, const ImageViewState& s, int tex_w, int tex_h) {
  ImageQuad q;
  if (tex_w <= 0 || tex_h <= 0 || !(s.zoom > 0.0f)) return q;
  const float w = static_cast<float>(tex_w), h = static_cast<float>(tex_h);
  const Vec2 a = image_to_screen(frame, s, {0.0f, 0.0f});
  const Vec2 b = image_to_screen(frame, s, {w, h});
  q.rect = intersect(Rect{a.x, a.y, b.x, b.y}, frame);
  if (q.rect.empty()) return q;
  q.visible = true;
  // uv of a screen point, from the inverse mapping; clamped since float rounding may step a
  // hair outside [0, 1] at an edge the image itself touches.
  const Vec2 t0 = screen_to_image(frame, s, {q.rect.x0, q.rect.y0});
  const Vec2 t1 = screen_to_image(frame, s, {q.rect.x1, q.rect.y1});
  q.uv0 = {std::clamp(t0.x / w, 0.0f, 1.0f), std::clamp(t0.y / h, 0.0f, 1.0f)};
  q.uv1 = {std::clamp(t1.x / w, 0.0f, 1.0f), std::clamp(t1.y / h, 0.0f, 1.0f)};
  return q;
}

bool image_view(Context& ctx, std::string_view label, TextureId tex, int tex_w, int tex_h,
                Vec2 size, ImageViewState* state, ImageReadout* readout) {
  if (readout) *readout = ImageReadout{};
  WindowState* w = ctx.current_window();
  if (!w) return false;
  const Id id = ctx.get_id(label);
  ctx.register_item(id, label);
  const Rect frame = layout_item(ctx, item_size(ctx, size, tex_w, tex_h));
  w->last_item = frame;
  w->last_item_id = id;
  const ItemInteraction it = ctx.interact(id, frame);
  const Style& m = ctx.metrics();
  DrawList& dl = w->draw_list;
  const bool empty = tex_w <= 0 || tex_h <= 0 || frame.empty();

  if (empty) {
    if (frame.overlaps(dl.clip_rect())) {
      dl.add_rect_filled(frame, m.frame_bg, m.frame_rounding);
      dl.add_rect(frame, m.border, m.frame_rounding);
    }
    return false;
  }

  ImageViewState s = state ? *state : load_state(w->storage, id);
  bool changed = false;
  if (s.fit || !(s.zoom > 0.0f)) image_view_fit(&s, frame, tex_w, tex_h);

  // Reset: double-click or Home while hovered.
  const float scale = ctx.input.content_scale > 0.0f ? ctx.input.content_scale : 1.0f;
  const float now = static_cast<float>(ctx.input.time);
  bool reset = it.hovered && ctx.text_edit.id == 0 && ctx.key_pressed(Key::Home);
  if (it.pressed) {
    const Vec2 d = ctx.mouse_pos() - s.last_click_pos;
    const float near_px = kDoubleClickPixels * scale;
    if (now - s.last_click_time <= kDoubleClickSeconds && std::fabs(d.x) <= near_px &&
        std::fabs(d.y) <= near_px) {
      reset = true;
      s.last_click_time = -1e9f;  // a third press starts a new pair
    } else {
      s.last_click_time = now;
      s.last_click_pos = ctx.mouse_pos();
    }
  }
  if (reset && !s.fit) {
    s.fit = true;
    image_view_fit(&s, frame, tex_w, tex_h);
    changed = true;
  }

  // Pan: left drag (the item is active) or a middle drag that began over the frame. The press
  // frame's own mouse movement happened before the press, so it does not pan.
  if (ctx.mouse_pressed(kMouseMiddle) && it.hovered) s.middle_drag = true;
  if (!ctx.mouse_down(kMouseMiddle)) s.middle_drag = false;
  const bool panning = (it.held && !it.pressed) || (s.middle_drag && !ctx.mouse_pressed(kMouseMiddle));
  if (panning && !(ctx.mouse_delta() == Vec2{})) {
    image_view_pan(&s, ctx.mouse_delta(), tex_w, tex_h);
    s.fit = false;
    changed = true;
  }
  if (it.held || s.middle_drag) ctx.cursor = Cursor::ResizeAll;

  // Zoom about the mouse; the wheel is then taken, so the enclosing window does not scroll.
  if (it.hovered && ctx.wheel_available() && ctx.input.wheel.y != 0.0f) {
    ctx.consume_wheel();
    const float old_zoom = s.zoom;
    image_view_zoom_at(&s, frame, tex_w, tex_h, ctx.mouse_pos(),
                       s.zoom * std::exp2(0.5f * ctx.input.wheel.y));
    if (s.zoom != old_zoom) {
      s.fit = false;
      changed = true;
    }
  }

  const ImageQuad q = image_visible_quad(frame, s, tex_w, tex_h);
  ImageReadout px;
  px.texel = screen_to_image(frame, s, ctx.mouse_pos());
  if (it.hovered && q.visible && q.rect.contains(ctx.mouse_pos())) {
    px.x = std::clamp(static_cast<int>(std::floor(px.texel.x)), 0, tex_w - 1);
    px.y = std::clamp(static_cast<int>(std::floor(px.texel.y)), 0, tex_h - 1);
    px.valid = true;
  }
  if (readout) *readout = px;

  if (frame.overlaps(dl.clip_rect())) {
    dl.add_rect_filled(frame, m.frame_bg, m.frame_rounding);
    if (q.visible) {
      // Draw commands: the image is its own (texture) command; what follows returns to the font.
      dl.add_image(tex, q.rect, q.uv0, q.uv1);
      if (s.zoom >= kImageViewGridZoom) draw_grid(dl, frame, s, q);
      if (px.valid) draw_hovered_texel(dl, frame, s, px.x, px.y, scale);
    }
    dl.add_rect(frame, m.border, m.frame_rounding);
  }

  if (state)
    *state = s;
  else
    save_state(w->storage, id, s);
  return changed;
}

}  // namespace ui
