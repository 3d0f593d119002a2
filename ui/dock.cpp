#include "ui/dock.h"

#include "ui/popup.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>

#include "ui/layout.h"
#include "ui/widgets.h"

namespace ui {
namespace {

// Tab and drag ids come from one seed, not from the window drawing the tab bar: the window
// changes when the selected tab does, and a press must stay active across that change.
constexpr Id kDockSeed = 0x646f636b;  // "dock"

float center_x(const Rect& r) { return (r.x0 + r.x1) * 0.5f; }
float center_y(const Rect& r) { return (r.y0 + r.y1) * 0.5f; }

Rect inflate(const Rect& r, float dx, float dy) { return {r.x0 - dx, r.y0 - dy, r.x1 + dx, r.y1 + dy}; }

void draw_cross(DrawList& dl, const Rect& r, Color c, float thickness) {
  const float inset = std::round(r.width() * 0.3f);
  dl.add_line({r.x0 + inset, r.y0 + inset}, {r.x1 - inset, r.y1 - inset}, c, thickness);
  dl.add_line({r.x1 - inset, r.y0 + inset}, {r.x0 + inset, r.y1 - inset}, c, thickness);
}

}  // namespace

DockSpace::DockSpace() { clear(); }

void DockSpace::clear() {
  nodes_.assign(1, DockNode{});
  tabs_.clear();
}

int DockSpace::new_node() {
  nodes_.emplace_back();
  return static_cast<int>(nodes_.size()) - 1;
}

int DockSpace::split(int node, DropSide side, float share) {
  if (node < 0 || node >= static_cast<int>(nodes_.size()) || !nodes_[static_cast<std::size_t>(node)].is_leaf() ||
      side == DropSide::Center || side == DropSide::Count)
    return -1;
  const int old_content = new_node();
  const int fresh = new_node();
  DockNode& n = nodes_[static_cast<std::size_t>(node)];
  DockNode& a = nodes_[static_cast<std::size_t>(old_content)];
  DockNode& b = nodes_[static_cast<std::size_t>(fresh)];
  a.tabs = std::move(n.tabs);
  a.selected = n.selected;
  a.parent = b.parent = node;
  a.rect = b.rect = n.rect;
  n.tabs.clear();
  n.selected = 0;
  n.axis = (side == DropSide::Left || side == DropSide::Right) ? DockAxis::X : DockAxis::Y;
  const bool fresh_first = side == DropSide::Left || side == DropSide::Top;
  share = std::clamp(share, 0.05f, 0.95f);
  n.child[0] = fresh_first ? fresh : old_content;
  n.child[1] = fresh_first ? old_content : fresh;
  n.ratio = fresh_first ? share : 1.0f - share;
  return fresh;
}

DockPanel& DockSpace::panel_entry(std::string_view name) {
  for (DockPanel& p : panels_)
    if (p.name == name) return p;
  DockPanel p;
  p.name.assign(name);  // p.floating stays empty until it first floats (then sized to the area)
  panels_.push_back(std::move(p));
  return panels_.back();
}

DockPanel* DockSpace::find_panel(std::string_view name) {
  for (DockPanel& p : panels_)
    if (p.name == name) return &p;
  return nullptr;
}

const DockPanel* DockSpace::find_panel(std::string_view name) const {
  for (const DockPanel& p : panels_)
    if (p.name == name) return &p;
  return nullptr;
}

int DockSpace::leaf_of(std::string_view panel) const {
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    const DockNode& n = nodes_[i];
    if (n.is_leaf() && std::find(n.tabs.begin(), n.tabs.end(), panel) != n.tabs.end()) return static_cast<int>(i);
  }
  return -1;
}

void DockSpace::remove_from_tree(const std::string& panel) {
  const int leaf = leaf_of(panel);
  if (leaf < 0) return;
  DockNode& n = nodes_[static_cast<std::size_t>(leaf)];
  const auto it = std::find(n.tabs.begin(), n.tabs.end(), panel);
  const int index = static_cast<int>(it - n.tabs.begin());
  n.tabs.erase(it);
  // Its neighbour in the leaf is where reopening it goes.
  if (DockPanel* p = find_panel(panel); p && !n.tabs.empty())
    p->home = n.tabs[static_cast<std::size_t>(std::min(index, static_cast<int>(n.tabs.size()) - 1))];
  if (n.selected > index || n.selected >= static_cast<int>(n.tabs.size())) n.selected = std::max(0, n.selected - 1);
}

void DockSpace::normalize() {
  // Collapse empty non-root leaves: the sibling takes the parent's place.
  std::vector<bool> dead(nodes_.size(), false);
  for (bool again = true; again;) {
    again = false;
    for (std::size_t i = 1; i < nodes_.size(); ++i) {
      DockNode& n = nodes_[i];
      if (dead[i] || !n.is_leaf() || !n.tabs.empty()) continue;
      const int p = n.parent;
      DockNode& parent = nodes_[static_cast<std::size_t>(p)];
      const int s = parent.child[0] == static_cast<int>(i) ? parent.child[1] : parent.child[0];
      DockNode sibling = nodes_[static_cast<std::size_t>(s)];
      sibling.parent = parent.parent;
      sibling.rect = parent.rect;
      for (int c : sibling.child)
        if (c >= 0) nodes_[static_cast<std::size_t>(c)].parent = p;
      parent = std::move(sibling);
      dead[i] = dead[static_cast<std::size_t>(s)] = true;
      again = true;
    }
  }
  // Compact in depth-first order from the root.
  std::vector<DockNode> out;
  out.reserve(nodes_.size());
  std::vector<int> stack{0};
  std::vector<int> remap(nodes_.size(), -1);
  std::vector<int> order;
  while (!stack.empty()) {
    const int i = stack.back();
    stack.pop_back();
    remap[static_cast<std::size_t>(i)] = static_cast<int>(order.size());
    order.push_back(i);
    const DockNode& n = nodes_[static_cast<std::size_t>(i)];
    if (!n.is_leaf()) {
      stack.push_back(n.child[1]);
      stack.push_back(n.child[0]);
    }
  }
  for (int i : order) {
    DockNode n = nodes_[static_cast<std::size_t>(i)];
    n.parent = n.parent < 0 ? -1 : remap[static_cast<std::size_t>(n.parent)];
    for (int& c : n.child)
      if (c >= 0) c = remap[static_cast<std::size_t>(c)];
    if (n.is_leaf()) n.selected = n.tabs.empty() ? 0 : std::clamp(n.selected, 0, static_cast<int>(n.tabs.size()) - 1);
    out.push_back(std::move(n));
  }
  nodes_ = std::move(out);
  nodes_[0].parent = -1;
}

void DockSpace::dock(std::string_view panel, int node) { dock_at(panel, node, DropSide::Center); }

void DockSpace::dock_at(std::string_view panel, int node, DropSide side) {
  if (node < 0 || node >= static_cast<int>(nodes_.size()) || !nodes_[static_cast<std::size_t>(node)].is_leaf()) return;
  const std::string name(panel);
  DockPanel& p = panel_entry(name);
  p.open = true;
  // Docking a panel next to itself (its own leaf's side, when it is that leaf's only tab) is
  // a no-op: taking it out would remove the very leaf.
  const int from = leaf_of(name);
  if (from == node && nodes_[static_cast<std::size_t>(node)].tabs.size() == 1) return;
  remove_from_tree(name);  // indices stay valid until normalize()
  int target = node;
  if (side != DropSide::Center && side != DropSide::Count) target = split(node, side, 0.5f);
  DockNode& t = nodes_[static_cast<std::size_t>(target)];
  t.tabs.push_back(name);
  t.selected = static_cast<int>(t.tabs.size()) - 1;
  normalize();
  layout(0, area_);
}

void DockSpace::undock(std::string_view panel, const Rect& rect) {
  DockPanel& p = panel_entry(panel);
  remove_from_tree(p.name);
  p.floating = rect;
  normalize();
  layout(0, area_);
}

void DockSpace::set_open(std::string_view panel, bool open) {
  DockPanel& p = panel_entry(panel);
  if (p.open == open) return;
  p.open = open;
  if (!open) {
    p.closed_floating = leaf_of(p.name) < 0;
    if (!p.closed_floating) {
      remove_from_tree(p.name);
      normalize();
      layout(0, area_);
    }
    return;
  }
  // Reopening: a panel closed while floating floats again; a docked one goes next to the
  // panel it last shared a leaf with, else into the largest leaf.
  if (p.closed_floating) return;
  int target = p.home.empty() ? -1 : leaf_of(p.home);
  if (target < 0) {
    float best = -1.0f;
    for (std::size_t i = 0; i < nodes_.size(); ++i) {
      const DockNode& n = nodes_[i];
      const float a = n.rect.width() * n.rect.height();
      if (n.is_leaf() && a > best) best = a, target = static_cast<int>(i);
    }
  }
  if (target >= 0) dock_at(p.name, target, DropSide::Center);
}

bool DockSpace::select(std::string_view panel) {
  const int leaf = leaf_of(panel);
  if (leaf < 0) return false;
  DockNode& n = nodes_[static_cast<std::size_t>(leaf)];
  n.selected = static_cast<int>(std::find(n.tabs.begin(), n.tabs.end(), panel) - n.tabs.begin());
  return true;
}

bool DockSpace::is_open(std::string_view panel) const {
  const DockPanel* p = find_panel(panel);
  return p != nullptr && p->open;
}

void DockSpace::layout(int node, const Rect& r) {
  DockNode& n = nodes_[static_cast<std::size_t>(node)];
  n.rect = r;
  if (n.is_leaf()) return;
  const bool x = n.axis == DockAxis::X;
  const float extent = (x ? r.width() : r.height()) - gap_;
  const float first = std::round(std::max(0.0f, extent) * n.ratio);
  Rect a = r, b = r;
  if (x) {
    a.x1 = r.x0 + first;
    b.x0 = std::min(r.x1, a.x1 + gap_);
  } else {
    a.y1 = r.y0 + first;
    b.y0 = std::min(r.y1, a.y1 + gap_);
  }
  const int c0 = n.child[0], c1 = n.child[1];
  layout(c0, a);
  layout(c1, b);
}

int DockSpace::leaf_at(Vec2 p) const {
  for (std::size_t i = 0; i < nodes_.size(); ++i)
    if (nodes_[i].is_leaf() && nodes_[i].rect.contains(p)) return static_cast<int>(i);
  return -1;
}

Rect DockSpace::splitter_rect(int node) const {
  if (node < 0 || node >= static_cast<int>(nodes_.size()) || nodes_[static_cast<std::size_t>(node)].is_leaf()) return {};
  const DockNode& n = nodes_[static_cast<std::size_t>(node)];
  const Rect& a = nodes_[static_cast<std::size_t>(n.child[0])].rect;
  return n.axis == DockAxis::X ? Rect{a.x1, n.rect.y0, a.x1 + gap_, n.rect.y1}
                               : Rect{n.rect.x0, a.y1, n.rect.x1, a.y1 + gap_};
}

Rect DockSpace::drop_target_rect(int node, DropSide side) const {
  if (node < 0 || node >= static_cast<int>(nodes_.size()) || side == DropSide::Count) return {};
  const DockNode& n = nodes_[static_cast<std::size_t>(node)];
  // Five squares in a cross at the leaf's centre, shrunk to fit small leaves.
  const float s = std::round(std::min(1.6f * tab_height_, std::min(n.rect.width(), n.rect.height()) / 3.5f));
  const float step = s + std::round(s * 0.25f);
  float cx = std::round(center_x(n.rect) - s * 0.5f), cy = std::round(center_y(n.rect) - s * 0.5f);
  switch (side) {
    case DropSide::Left: cx -= step; break;
    case DropSide::Right: cx += step; break;
    case DropSide::Top: cy -= step; break;
    case DropSide::Bottom: cy += step; break;
    default: break;
  }
  return {cx, cy, cx + s, cy + s};
}

Rect DockSpace::drop_preview_rect(int node, DropSide side) const {
  if (node < 0 || node >= static_cast<int>(nodes_.size())) return {};
  const Rect r = nodes_[static_cast<std::size_t>(node)].rect;
  const float hw = std::round(r.width() * 0.5f), hh = std::round(r.height() * 0.5f);
  switch (side) {
    case DropSide::Left: return {r.x0, r.y0, r.x0 + hw, r.y1};
    case DropSide::Right: return {r.x1 - hw, r.y0, r.x1, r.y1};
    case DropSide::Top: return {r.x0, r.y0, r.x1, r.y0 + hh};
    case DropSide::Bottom: return {r.x0, r.y1 - hh, r.x1, r.y1};
    default: return r;
  }
}

Rect DockSpace::tab_rect(std::string_view panel) const {
  for (const TabPlace& t : tabs_)
    if (t.panel == panel) return t.rect;
  return {};
}

Rect DockSpace::tab_close_rect(std::string_view panel) const {
  for (const TabPlace& t : tabs_)
    if (t.panel == panel) return t.close;
  return {};
}

void DockSpace::begin(Context& ctx, const Rect& area) {
  const float scale = ctx.input.content_scale > 0.0f ? ctx.input.content_scale : 1.0f;
  gap_ = std::max(2.0f, std::round(4.0f * scale));
  tab_height_ = std::round(ctx.frame_height());
  area_ = area;
  if (nodes_.empty()) clear();
  layout(0, area_);
  tabs_.clear();

  // The host: behind every panel, it shows through only in the gaps (the splitters) and in an
  // empty root.
  ctx.set_next_window_rect(area);
  begin_window(ctx, "##dockspace", {area.x0, area.y0}, {area.width(), area.height()},
               kWindowDocked | kWindowNoTitleBar | kWindowNoScrollbar | kWindowNoBringToFront);
  WindowState& host = *ctx.current_window();
  DrawList& dl = host.draw_list;
  const Style& m = ctx.metrics();
  dl.push_clip_rect(area, false);
  ctx.push_id_seed(kDockSeed);
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    if (nodes_[i].is_leaf()) continue;
    const Rect sr = splitter_rect(static_cast<int>(i));
    const Id id = ctx.get_id(static_cast<int>(i) + 1000000);
    const ItemInteraction it = ctx.interact(id, inflate(sr, 1.0f, 1.0f));
    DockNode& n = nodes_[i];
    const bool x = n.axis == DockAxis::X;
    if (it.pressed) {
      splitter_active_ = static_cast<int>(i);
      drag_offset_ = ctx.mouse_pos() - Vec2{sr.x0, sr.y0};
    }
    if (it.held && splitter_active_ == static_cast<int>(i)) {
      // Each side keeps at least two tab heights.
      const float extent = (x ? n.rect.width() : n.rect.height()) - gap_;
      const float min_side = std::min(2.0f * tab_height_, extent * 0.5f);
      const float pos = (x ? ctx.mouse_pos().x - drag_offset_.x - n.rect.x0 : ctx.mouse_pos().y - drag_offset_.y - n.rect.y0);
      const float first = std::clamp(pos, min_side, std::max(min_side, extent - min_side));
      if (extent > 0.0f) {
        const float ratio = first / extent;
        if (ratio != n.ratio) changed_ = true;
        n.ratio = ratio;
      }
      layout(static_cast<int>(i), n.rect);
    }
    if (it.released) splitter_active_ = -1;
    if (it.hovered || it.held) ctx.cursor = x ? Cursor::ResizeEW : Cursor::ResizeNS;
    if (it.hovered || it.held)
      dl.add_rect_filled(splitter_rect(static_cast<int>(i)), it.held ? m.slider_grab_active : m.slider_grab);
  }
  ctx.pop_id();
  if (nodes_.size() == 1 && nodes_[0].tabs.empty()) {
    const char* hint = "Drag a panel here";
    const Vec2 ts = ctx.font().text_size(hint);
    dl.add_text(ctx.font(), {std::round(center_x(area) - ts.x * 0.5f), std::round(center_y(area) - ts.y * 0.5f)},
                m.text_disabled, hint);
  }
  dl.pop_clip_rect();
  end_window(ctx);
}

bool DockSpace::begin_panel(Context& ctx, std::string_view name) {
  DockPanel& p = panel_entry(name);
  p.last_frame = ctx.frame();
  current_panel_ = p.name;
  current_began_ = false;
  if (!p.open) return false;
  const Style& m = ctx.metrics();
  const int leaf = leaf_of(p.name);
  if (leaf >= 0) {
    DockNode& n = nodes_[static_cast<std::size_t>(leaf)];
    n.selected = std::clamp(n.selected, 0, static_cast<int>(n.tabs.size()) - 1);
    if (n.tabs[static_cast<std::size_t>(n.selected)] != p.name) return false;

    // The selected panel's window fills the leaf; its title strip is the leaf's tab bar.
    ctx.set_next_window_rect(n.rect);
    begin_window(ctx, p.name, {n.rect.x0, n.rect.y0}, {n.rect.width(), n.rect.height()}, kWindowDocked);
    current_began_ = true;
    WindowState& w = *ctx.current_window();
    DrawList& dl = w.draw_list;
    dl.push_clip_rect(w.title_rect, false);
    dl.add_rect_filled(w.title_rect, m.title_bg);
    ctx.push_id_seed(kDockSeed);
    float x = w.title_rect.x0;
    const float close_w = std::round(tab_height_ * 0.8f);
    for (std::size_t t = 0; t < n.tabs.size(); ++t) {
      const std::string& tab = n.tabs[t];
      const std::string_view shown = label_display_text(tab);
      const float tw = std::round(ctx.font().text_width(shown) + 2.0f * m.frame_padding_x + m.inner_spacing_x * 0.5f + close_w);
      const Rect tr{x, w.title_rect.y0, x + tw, w.title_rect.y1};
      const Rect cr{tr.x1 - close_w - 2.0f, tr.y0 + std::round((tr.height() - close_w) * 0.5f), tr.x1 - 2.0f,
                    tr.y0 + std::round((tr.height() - close_w) * 0.5f) + close_w};
      tabs_.push_back({tab, tr, cr});
      x = tr.x1 + 1.0f;
      const bool selected = static_cast<int>(t) == n.selected;
      // The close button first, so that a press on it is not a press on the tab.
      const ItemInteraction close_it = ctx.interact(ctx.get_id(std::string("#close:") + tab), cr);
      const ItemInteraction it = ctx.interact(ctx.get_id(std::string("#tab:") + tab), tr);
      if (close_it.clicked) pending_close_.push_back(tab);
      if (it.pressed) {
        n.selected = static_cast<int>(t);
        tab_press_panel_ = tab;
        tab_press_pos_ = ctx.mouse_pos();
        tab_press_offset_ = ctx.mouse_pos() - Vec2{n.rect.x0, n.rect.y0};
      }
      const Color bg = selected ? m.title_bg_active : it.hovered ? m.frame_bg_hovered : m.frame_bg;
      dl.add_rect_filled({tr.x0, tr.y0 + 2.0f, tr.x1, tr.y1}, bg, m.frame_rounding);
      dl.add_text(ctx.font(), {tr.x0 + m.frame_padding_x, tr.y0 + m.frame_padding_y}, selected ? m.text : m.text_disabled,
                  shown);
      if (selected || it.hovered || close_it.hovered) {
        if (close_it.hovered) dl.add_rect_filled(cr, m.button_hovered, m.frame_rounding);
        draw_cross(dl, cr, m.text, std::max(1.0f, std::round(ctx.input.content_scale)));
      }
    }
    ctx.pop_id();
    dl.pop_clip_rect();
    // A press may have selected another tab: its panel draws from the next frame, this one
    // still shows this frame (its window is begun).
    return true;
  }

  // Floating. While dragged it follows the mouse; otherwise it stays where it was, kept
  // reachable on the display.
  const Rect display{0.0f, 0.0f, ctx.input.display_size.x, ctx.input.display_size.y};
  Rect r = p.floating;
  if (r.width() <= 0.0f || r.height() <= 0.0f) {
    // Never placed: a third of the area, in its middle.
    const float w = std::round(std::max(12.0f * tab_height_, area_.width() / 3.0f));
    const float h = std::round(std::max(8.0f * tab_height_, area_.height() / 3.0f));
    r = rect_from_size({std::round(center_x(area_) - w * 0.5f), std::round(center_y(area_) - h * 0.5f)}, {w, h});
  }
  if (drag_panel_ == p.name && ctx.mouse_down()) {
    const Vec2 pos = ctx.mouse_pos() - drag_offset_;
    r = rect_from_size(pos, {r.width(), r.height()});
  }
  const float keep = tab_height_ * 2.0f;
  const float lo_x = display.x0 - r.width() + keep, hi_x = std::max(lo_x, std::max(display.x0, display.x1 - keep));
  const float dx = std::clamp(r.x0, lo_x, hi_x) - r.x0;
  const float dy = std::clamp(r.y0, display.y0, std::max(display.y0, display.y1 - tab_height_)) - r.y0;
  r = {r.x0 + dx, r.y0 + dy, r.x1 + dx, r.y1 + dy};
  ctx.set_next_window_rect(r);
  begin_window(ctx, p.name, {r.x0, r.y0}, {r.width(), r.height()}, kWindowNoMove);
  current_began_ = true;
  WindowState& w = *ctx.current_window();
  // The grip may have resized it this frame.
  p.floating = w.rect;
  DrawList& dl = w.draw_list;
  dl.push_clip_rect(w.title_rect, false);
  ctx.push_id_seed(kDockSeed);
  const float close_w = std::round(tab_height_ * 0.8f);
  const Rect cr{w.title_rect.x1 - close_w - 4.0f, w.title_rect.y0 + std::round((w.title_rect.height() - close_w) * 0.5f),
                w.title_rect.x1 - 4.0f, w.title_rect.y0 + std::round((w.title_rect.height() - close_w) * 0.5f) + close_w};
  const ItemInteraction close_it = ctx.interact(ctx.get_id(std::string("#close:") + p.name), cr);
  const ItemInteraction it = ctx.interact(ctx.get_id(std::string("#drag:") + p.name), w.title_rect);
  if (close_it.clicked) pending_close_.push_back(p.name);
  if (it.pressed) {
    drag_panel_ = p.name;
    drag_offset_ = ctx.mouse_pos() - Vec2{w.rect.x0, w.rect.y0};
    drag_press_pos_ = ctx.mouse_pos();
    drag_moved_ = false;
  }
  if (close_it.hovered) dl.add_rect_filled(cr, m.button_hovered, m.frame_rounding);
  draw_cross(dl, cr, m.text, std::max(1.0f, std::round(ctx.input.content_scale)));
  ctx.pop_id();
  dl.pop_clip_rect();
  return true;
}

void DockSpace::end_panel(Context& ctx) {
  if (current_began_) end_window(ctx);
  current_began_ = false;
  current_panel_.clear();
}

void DockSpace::draw_drop_overlay(Context& ctx) {
  const Rect display{0.0f, 0.0f, ctx.input.display_size.x, ctx.input.display_size.y};
  ctx.set_next_window_rect(display);
  begin_window(ctx, "##dockdrop", {0, 0}, {display.width(), display.height()},
               kWindowTooltip | kWindowNoBackground | kWindowNoScrollbar | kWindowNoTitleBar);
  DrawList& dl = ctx.current_window()->draw_list;
  dl.push_clip_rect(display, false);
  const Style& m = ctx.metrics();
  if (hover_leaf_ >= 0) {
    if (hover_side_ != DropSide::Count)
      dl.add_rect_filled(drop_preview_rect(hover_leaf_, hover_side_), color_scale_alpha(m.button_hovered, 0.35f));
    const bool empty = nodes_[static_cast<std::size_t>(hover_leaf_)].tabs.empty();
    for (int s = 0; s < static_cast<int>(DropSide::Count); ++s) {
      const DropSide side = static_cast<DropSide>(s);
      if (empty && side != DropSide::Center) continue;
      const Rect t = drop_target_rect(hover_leaf_, side);
      const bool on = side == hover_side_;
      dl.add_rect_filled(t, on ? m.button_hovered : color_scale_alpha(m.button, 0.85f), m.frame_rounding);
      dl.add_rect(t, m.text, m.frame_rounding, 1.0f);
      // A glyph of what the target does: a filled half (side) or a whole inner square (centre).
      const float in = std::round(t.width() * 0.2f);
      Rect g{t.x0 + in, t.y0 + in, t.x1 - in, t.y1 - in};
      const float hw = std::round(g.width() * 0.5f), hh = std::round(g.height() * 0.5f);
      Rect half = g;
      if (side == DropSide::Left) half.x1 = g.x0 + hw;
      if (side == DropSide::Right) half.x0 = g.x1 - hw;
      if (side == DropSide::Top) half.y1 = g.y0 + hh;
      if (side == DropSide::Bottom) half.y0 = g.y1 - hh;
      dl.add_rect(g, m.text, 0.0f, 1.0f);
      dl.add_rect_filled(half, color_scale_alpha(m.text, 0.7f));
    }
  }
  dl.pop_clip_rect();
  end_window(ctx);
}

void DockSpace::end(Context& ctx) {
  // A tab held down: reorder along its bar, or undock once dragged out of it.
  if (!tab_press_panel_.empty()) {
    const int leaf = leaf_of(tab_press_panel_);
    if (!ctx.mouse_down() || leaf < 0) {
      tab_press_panel_.clear();
    } else {
      const DockNode& n = nodes_[static_cast<std::size_t>(leaf)];
      const Rect bar{n.rect.x0, n.rect.y0, n.rect.x1, n.rect.y0 + tab_height_};
      const Vec2 mp = ctx.mouse_pos();
      if (!inflate(bar, tab_height_, tab_height_).contains(mp)) {
        DockPanel& p = panel_entry(tab_press_panel_);
        // Its last floating size, else the leaf's (at most half the area's width, 60 % of its height).
        Vec2 size{std::min(n.rect.width(), std::round(area_.width() * 0.5f)),
                  std::min(n.rect.height(), std::round(area_.height() * 0.6f))};
        if (p.floating.width() > 0.0f && p.floating.height() > 0.0f) size = {p.floating.width(), p.floating.height()};
        // The grabbed point of the tab stays under the mouse: keep the offset inside the
        // floating window's title bar.
        const Vec2 offset{std::min(tab_press_offset_.x, size.x * 0.5f), std::min(tab_press_offset_.y, tab_height_ * 0.5f)};
        undock(tab_press_panel_, rect_from_size(mp - offset, size));
        drag_panel_ = tab_press_panel_;
        drag_offset_ = offset;
        drag_moved_ = true;
        tab_press_panel_.clear();
        changed_ = true;
      } else {
        const Rect dragged = tab_rect(tab_press_panel_);
        for (const TabPlace& t : tabs_) {
          if (t.panel == tab_press_panel_ || !t.rect.contains(mp)) continue;
          DockNode& node = nodes_[static_cast<std::size_t>(leaf)];
          auto from = std::find(node.tabs.begin(), node.tabs.end(), tab_press_panel_);
          auto to = std::find(node.tabs.begin(), node.tabs.end(), t.panel);
          if (from == node.tabs.end() || to == node.tabs.end()) break;
          // Swap only once the mouse would still be over the dragged tab in its new place
          // (a narrow tab over a wide one would otherwise swap back and forth every frame).
          const float w = dragged.width();
          if (to > from ? mp.x < t.rect.x1 - w : mp.x >= t.rect.x0 + w) break;
          std::iter_swap(from, to);
          node.selected = static_cast<int>(to - node.tabs.begin());
          changed_ = true;
          break;
        }
      }
    }
  }

  // A panel dragged: find the drop target under the mouse; drop it on release.
  if (!drag_panel_.empty()) {
    const Vec2 mp = ctx.mouse_pos();
    hover_leaf_ = area_.contains(mp) ? leaf_at(mp) : -1;
    hover_side_ = DropSide::Count;
    if (hover_leaf_ >= 0) {
      const bool empty = nodes_[static_cast<std::size_t>(hover_leaf_)].tabs.empty();
      for (int s = 0; s < static_cast<int>(DropSide::Count); ++s) {
        const DropSide side = static_cast<DropSide>(s);
        if (empty && side != DropSide::Center) continue;
        if (drop_target_rect(hover_leaf_, side).contains(mp)) hover_side_ = side;
      }
    }
    const Vec2 moved = mp - drag_press_pos_;
    if (std::fabs(moved.x) + std::fabs(moved.y) >= 4.0f) drag_moved_ = true;
    if (!drag_moved_) hover_leaf_ = -1, hover_side_ = DropSide::Count;
    if (ctx.mouse_down()) {
      if (drag_moved_) draw_drop_overlay(ctx);
      if (ctx.mouse_delta().x != 0.0f || ctx.mouse_delta().y != 0.0f) changed_ = true;
    } else {
      if (hover_leaf_ >= 0 && hover_side_ != DropSide::Count) {
        dock_at(drag_panel_, hover_leaf_, hover_side_);
        changed_ = true;
      }
      drag_panel_.clear();
      hover_leaf_ = -1;
      hover_side_ = DropSide::Count;
    }
  }

  // A leaf whose selected panel was not begun this frame (a layout naming a panel this program
  // does not have) would show nothing, tab bar included: select one that was.
  for (DockNode& n : nodes_) {
    if (!n.is_leaf() || n.tabs.empty()) continue;
    const DockPanel* sel = find_panel(n.tabs[static_cast<std::size_t>(n.selected)]);
    if (sel != nullptr && sel->last_frame == ctx.frame()) continue;
    for (std::size_t t = 0; t < n.tabs.size(); ++t) {
      const DockPanel* p = find_panel(n.tabs[t]);
      if (p != nullptr && p->last_frame == ctx.frame()) {
        n.selected = static_cast<int>(t);
        break;
      }
    }
  }

  for (const std::string& name : pending_close_) {
    set_open(name, false);
    changed_ = true;
  }
  pending_close_.clear();

  if (changed_ && !autosave_path.empty() && !ctx.mouse_down()) {
    std::string error;
    if (!save_to(autosave_path, &error)) {
      last_error = error;
      autosave_path.clear();  // one failure is reported, not one a frame
    }
  }
}

void DockSpace::panels_menu(Context& ctx) {
  for (DockPanel& p : panels_) {
    bool open = p.open;
    if (checkbox(ctx, p.name, &open)) {
      set_open(p.name, open);
      changed_ = true;
    }
  }
  separator(ctx);
  if (button(ctx, "Reset layout")) {
    clear();
    for (DockPanel& p : panels_) p.open = true;
    if (default_layout) default_layout(*this);
    normalize();
    layout(0, area_);
    changed_ = true;
    close_current_popup(ctx);  // the menu it was chosen from has done its work
  }
}

std::string DockSpace::describe() const {
  std::string out;
  auto leaf_text = [&](const DockNode& n) {
    std::string s = "[";
    for (std::size_t t = 0; t < n.tabs.size(); ++t) {
      if (t) s += ",";
      s += n.tabs[t];
      if (static_cast<int>(t) == n.selected) s += "*";
    }
    return s + "]";
  };
  std::function<void(int)> rec = [&](int i) {
    const DockNode& n = nodes_[static_cast<std::size_t>(i)];
    if (n.is_leaf()) {
      out += leaf_text(n);
      return;
    }
    char head[32];
    std::snprintf(head, sizeof head, "%c%.2f(", n.axis == DockAxis::X ? 'X' : 'Y', static_cast<double>(n.ratio));
    out += head;
    rec(n.child[0]);
    out += "|";
    rec(n.child[1]);
    out += ")";
  };
  rec(0);
  return out;
}

std::string DockSpace::describe_geometry(const Context& ctx) const {
  std::string out = "tree " + describe() + "\n";
  char buf[256];
  auto rect = [&](const Rect& r) {
    std::snprintf(buf, sizeof buf, "%.0f %.0f %.0f %.0f", static_cast<double>(r.x0), static_cast<double>(r.y0),
                  static_cast<double>(r.x1), static_cast<double>(r.y1));
    return std::string(buf);
  };
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    const DockNode& n = nodes_[i];
    if (n.is_leaf()) {
      out += "leaf " + std::to_string(i) + " " + rect(n.rect) + "\n";
      for (int s = 0; s < static_cast<int>(DropSide::Count); ++s)
        out += "target " + std::to_string(i) + " " + std::to_string(s) + " " +
               rect(drop_target_rect(static_cast<int>(i), static_cast<DropSide>(s))) + "\n";
    } else {
      out += "splitter " + std::to_string(i) + " " + rect(splitter_rect(static_cast<int>(i))) + "\n";
    }
  }
  for (const TabPlace& t : tabs_) out += "tab " + rect(t.rect) + " " + rect(t.close) + " " + t.panel + "\n";
  for (const DockPanel& p : panels_) {
    if (!p.open || leaf_of(p.name) >= 0) continue;
    const WindowState* w = ctx.find_window(hash_label(p.name, kIdRootSeed));
    if (w != nullptr) out += "float " + rect(w->title_rect) + " " + p.name + "\n";
  }
  return out;
}

}  // namespace ui
