#include "ui/tree.h"

#include <algorithm>
#include <cmath>

#include "ui/layout.h"
#include "ui/widget_util.h"

namespace ui {
namespace {

// The row behind headers and tree nodes: lays it out, toggles and stores its open state,
// draws it. Returns whether it is open.
bool collapsible_row(Context& ctx, std::string_view label, unsigned flags, bool framed) {
  WindowState* w = ctx.current_window();
  if (!w) return false;
  const Id id = detail::item_id(ctx, label);
  const std::string_view shown = label_display_text(label);
  const Style& m = ctx.metrics();
  const bool leaf = (flags & kTreeNodeLeaf) != 0;
  const float line = ctx.font().line_height();
  const float h = framed ? ctx.frame_height() : line;
  const float pad = framed ? m.frame_padding_x : 0.0f;
  const float text_x = pad + line;  // the arrow's square, then the label (leaves align with it)
  const Rect bb = layout_item(ctx, {std::max(content_width(ctx), text_x + ctx.font().text_width(shown) + pad), h});
  detail::set_last_item(ctx, id, bb);
  const ItemInteraction it = ctx.interact(id, bb);
  bool open = leaf || w->storage.get_bool(id, (flags & kTreeNodeDefaultOpen) != 0);
  if (it.clicked && !leaf) {
    open = !open;
    w->storage.set_bool(id, open);
  }
  if (detail::visible(ctx, bb)) {
    DrawList& dl = w->draw_list;
    const bool selected = (flags & kTreeNodeSelected) != 0;
    if (framed || selected || it.hovered || it.held) {
      const Color bg = (it.held && it.hovered) ? m.header_active : it.hovered ? m.header_hovered : m.header;
      dl.add_rect_filled(bb, bg, framed ? m.frame_rounding : 0.0f);
    }
    const float y = bb.y0 + std::floor((h - line) * 0.5f);
    if (!leaf) detail::draw_arrow(ctx, {bb.x0 + pad, y}, line, open, m.text);
    dl.add_text(ctx.font(), {bb.x0 + text_x, y}, m.text, shown);
  }
  return open;
}

}  // namespace

bool collapsing_header(Context& ctx, std::string_view label, bool default_open) {
  return collapsible_row(ctx, label, default_open ? kTreeNodeDefaultOpen : kTreeNodeNone, true);
}

bool tree_node(Context& ctx, std::string_view label, bool default_open) {
  return tree_node_ex(ctx, label, default_open ? kTreeNodeDefaultOpen : kTreeNodeNone);
}

bool tree_node_ex(Context& ctx, std::string_view label, unsigned flags) {
  if (!collapsible_row(ctx, label, flags, false)) return false;
  indent(ctx);
  ctx.push_id(label);  // the node's own id: children are scoped by it
  return true;
}

void tree_pop(Context& ctx) {
  if (!ctx.current_window()) return;
  unindent(ctx);
  ctx.pop_id();
}

}  // namespace ui
