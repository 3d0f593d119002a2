// silclip — the Atlas panel: the texture tiles baked from the original onto the current hull
// level (paper 4): normal map, colour map, or the debug map (inside grey, gutters blue, normal
// shooting's fallbacks red, parametric discontinuities yellow, with its legend), with the texel
// under the mouse. The session bakes the level shown by itself (workbench_session.h), whatever
// panel shows; the panel offers a cancelled level's bake again. render_gl() uploads the map
// shown. Options: map (0 normal, 1 colour, 2 debug); shade (1, the default: the hull is drawn
// with the maps in every mode that draws it; 0: plain, to compare — `--set Atlas.shade=0`),
// applied to the session from every viewport frame (draw_3d), so it holds with the panel hidden.
#include <cstdio>

#include "ui/color.h"
#include <cstdio>

#include "panel.h"
#include "ui/backend_gl3.h"
#include "ui/image_view.h"
#include "ui/layout.h"
#include "ui/widgets.h"

namespace silclip {
namespace {

class AtlasPanel final : public Panel {
 public:
  const char* name() const override { return "Atlas"; }
  void ui(ui::Context& ctx, Session& s, SharedView& v) override;
  void render_gl(Session& s, SharedView& v) override;
  void release_gl() override {
    if (texture_) glDeleteTextures(1, &texture_);
    texture_ = 0;
    uploaded_level_ = 1 << 30;
  }
  void model_replaced() override { uploaded_level_ = 1 << 30; }
  void save_options(PanelOptions& out) const override {
    out.emplace_back("map", std::to_string(map_));
    out.emplace_back("shade", shade_ ? "1" : "0");
  }
  void load_options(const PanelOptions& in) override {
    read_int_option(in, "map", 0, 2, &map_);
    read_bool_option(in, "shade", &shade_);
  }
  // Called for every viewport frame, showing or not: the session draws the hull as `shade` says.
  void draw_3d(Session& s, SharedView& /*v*/, const RenderCamera& /*camera*/) override {
    if (s.ready() && s.use_normal_map != shade_) s.set_use_normal_map(shade_);
  }

 private:
  const std::vector<std::uint8_t>& shown(const BakeResult& b) const {
    return map_ == 1 ? b.color_map : map_ == 2 ? b.debug_map : b.normal_map;
  }

  int map_ = 0;  // 0 normal, 1 colour, 2 debug
  bool shade_ = true;
  int uploaded_level_ = 1 << 30, uploaded_map_ = -1;
  GLuint texture_ = 0;
  ui::ImageViewState image_;
};

void AtlasPanel::ui(ui::Context& ctx, Session& s, SharedView& /*v*/) {
  what_is_this(ctx, "4", "the original's look baked onto the hull",
               "The original's normals (normal map) and colours (colour map), baked texel by texel\n"
                        "into the coarse hull's texture atlas: each texel's point on the hull shoots a ray\n"
                        "along its normal to the original and keeps what it meets. The hull drawn with them\n"
                        "shows the original's detail inside its clipped outline, with few faces.");
  if (!s.ready()) {
    ui::text_disabled(ctx, s.status());
    return;
  }
  const BakeResult* b = s.bake();
  char buf[220];
  if (b == nullptr) {
    if (s.bake_scheduled()) {
      ui::text_disabled(ctx, "the level shown is baked once it stays put");
    } else if (s.bake_running()) {
      std::snprintf(buf, sizeof buf, "baking the current hull level... %.0f s", s.bake_elapsed_s());
      ui::text_disabled(ctx, buf);
      ui::same_line(ctx);
      if (ui::button(ctx, "Cancel##bake")) s.cancel_bake();
    } else {
      ui::text_disabled(ctx, s.status());
      if (s.bake_cancelled() && ui::button(ctx, "Bake this level")) s.request_bake(true);
    }
    return;
  }
  ui::radio_button(ctx, "normal", &map_, 0);
  ui::same_line(ctx);
  if (!b->color_map.empty()) {
    ui::radio_button(ctx, "colour", &map_, 1);
    ui::same_line(ctx);
  } else if (map_ == 1) {
    map_ = 0;
  }
  ui::radio_button(ctx, "debug", &map_, 2);
  ui::same_line(ctx);
  if (ui::checkbox(ctx, "shade the hull with the maps", &shade_)) s.set_use_normal_map(shade_);
  ui::item_tooltip(ctx, "On: the coarse hull is drawn with the normal map (and the colour map)\nin every mode that draws it. Off: plain, faceted by its own normals.");
  if (map_ == 2) {  // the debug map's legend, its colours as bake_maps.h writes them
    static const struct {
      ui::Color c;
      const char* what;
    } kLegend[] = {{ui::rgba(150, 150, 150), "inside a face's tile##legend"},
                   {ui::rgba(40, 90, 220), "gutter (for filtering)##legend"},
                   {ui::rgba(230, 40, 30), "fallback: no ray hit, closest point##legend"},
                   {ui::rgba(250, 220, 30), "discontinuity##legend"}};
    for (std::size_t i = 0; i < 4; ++i) {
      if (i % 2 == 1) ui::same_line(ctx);
      ui::color_swatch(ctx, kLegend[i].what, kLegend[i].c);
    }
    ui::text_disabled(ctx, "discontinuity: neighbours sampled far apart (paper Fig. 4-5)");
  }

  const std::vector<std::uint8_t>& map = shown(*b);
  std::snprintf(buf, sizeof buf, "%d x %d atlas, %zu faces; fallback %.2f %%, %zu discontinuities; baked in %.2f s",
                b->layout.width, b->layout.height, b->layout.face_count(), 100.0 * b->fallback_fraction,
                b->discontinuities, s.bake_s);
  ui::text_disabled(ctx, buf);
  const float h = std::max(ctx.frame_height() * 4.0f,
                           ctx.current_window()->content_rect.y1 - ctx.current_window()->cursor_y - ctx.frame_height() - 8.0f);
  ui::ImageReadout px;
  // The texture is made by render_gl() after this frame's UI: until its first upload the frame
  // stays empty (texture 0 is the font's).
  if (texture_ != 0)
    ui::image_view(ctx, "atlas", ui::Gl3Renderer::texture_id(texture_), b->layout.width, b->layout.height, {0.0f, h},
                   &image_, &px);
  else
    ui::layout_item(ctx, {0.0f, h});
  if (px.valid) {
    const std::size_t i = static_cast<std::size_t>(px.y) * static_cast<std::size_t>(b->layout.width) + static_cast<std::size_t>(px.x);
    const std::uint8_t* p = &map[4 * i];
    if (b->normals[3 * i] != 0.0f || b->normals[3 * i + 1] != 0.0f || b->normals[3 * i + 2] != 0.0f)
      std::snprintf(buf, sizeof buf, "texel (%d, %d) = %u %u %u; normal (%.3f, %.3f, %.3f)", px.x, px.y, p[0], p[1], p[2],
                    static_cast<double>(b->normals[3 * i]), static_cast<double>(b->normals[3 * i + 1]),
                    static_cast<double>(b->normals[3 * i + 2]));
    else
      std::snprintf(buf, sizeof buf, "texel (%d, %d): between the tiles (the nearest tile's value, for mipmaps)", px.x, px.y);
  } else {
    std::snprintf(buf, sizeof buf, "wheel zooms, drag pans, double-click fits");
  }
  ui::text(ctx, buf);
}

void AtlasPanel::render_gl(Session& s, SharedView& /*v*/) {
  const BakeResult* b = s.ready() ? s.bake() : nullptr;
  if (b == nullptr) return;
  if (map_ == 1 && b->color_map.empty()) map_ = 0;
  if (uploaded_level_ == s.level() && uploaded_map_ == map_ && texture_ != 0) return;
  upload_rgba_texture(&texture_, b->layout.width, b->layout.height, shown(*b).data(), true);
  uploaded_level_ = s.level();
  uploaded_map_ = map_;
}

}  // namespace

std::unique_ptr<Panel> make_atlas_panel() { return std::make_unique<AtlasPanel>(); }

}  // namespace silclip
