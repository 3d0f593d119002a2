// Collapsible sections: collapsing headers (full-width framed bars) and tree nodes (an arrow
// and a label; open nodes indent their children). A click toggles either; the open state is
// kept in the window's storage under the item's id, so it survives frames (and the node being
// scrolled out of view) and `default_open` only matters until the first toggle.
//
//   if (ui::tree_node(ctx, "Meshes")) {       // children indented, their ids scoped by "Meshes"
//     ui::text(ctx, "bunny");
//     ui::tree_pop(ctx);                      // only when tree_node returned true
//   }
#pragma once

#include <string_view>

#include "ui/context.h"

namespace ui {

enum TreeNodeFlags : unsigned {
  kTreeNodeNone = 0,
  kTreeNodeDefaultOpen = 1u << 0,
  kTreeNodeLeaf = 1u << 1,      // no arrow, never closes: returns true (pair with tree_pop)
  kTreeNodeSelected = 1u << 2,  // highlighted like a selected selectable
};

// A bar across the content width with an arrow and the label; true while open. Does not
// indent or push an id.
bool collapsing_header(Context& ctx, std::string_view label, bool default_open = false);

// A row with an arrow and the label, the whole content width clickable; true while open, and
// then it has indented the layout and pushed the label's id: call tree_pop after the children.
bool tree_node(Context& ctx, std::string_view label, bool default_open = false);
bool tree_node_ex(Context& ctx, std::string_view label, unsigned flags);
void tree_pop(Context& ctx);

}  // namespace ui
