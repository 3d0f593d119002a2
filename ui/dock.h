// Docking: panels arranged in a tree of dock nodes over one area of the display, or floating.
//
// The tree: a split node has two children side by side (axis X: child 0 left of child 1) or
// stacked (axis Y: child 0 above child 1) and the share `ratio` of child 0; a leaf holds
// panels as tabs, one selected. Invariants, restored by every edit (normalize()):
//   * node 0 is the root; every other node's parent is a split whose child it is;
//   * a leaf has no children; a split has two;
//   * only the root may be an empty leaf (a leaf emptied by undocking is removed and its
//     sibling takes its parent's place);
//   * each panel is in at most one leaf, once; `selected` indexes that leaf's tabs.
//
// A frame:
//   dock.begin(ctx, area);                      // splitters, the host window, drop preview
//   if (dock.begin_panel(ctx, "Hull")) { ...widgets...; }  dock.end_panel(ctx);
//   ...every panel...
//   dock.end(ctx);                              // drops a dragged panel, saves when due
// begin_panel returns false for a closed panel or a tab that is not selected: its widgets are
// not built at all. end_panel must be called either way.
//
// The mouse (the interactions of Dear ImGui's docking, written here):
//   * a press on a tab selects it; dragging it along its tab bar reorders; dragging it
//     further than ~one tab height out of the bar undocks it into a floating window that
//     follows the mouse;
//   * while a panel is dragged (a tab dragged out, or a floating panel by its title bar) the
//     leaf under the mouse shows five drop targets (centre, left, right, top, bottom) and the
//     area the panel would take; releasing on a target docks it there (centre: a new tab;
//     a side: the leaf splits). Releasing elsewhere leaves it floating;
//   * the gaps between nodes are splitters: drag to resize;
//   * the × on a tab or a floating title bar closes the panel; panels_menu() reopens it next
//     to a panel it shared a leaf with.
//
// Persistence: serialize()/deserialize() give a line-based text form (dock_layout_file.cpp);
// save_to()/load_from() write it atomically and read it back. Ratios are relative, so a
// layout survives a different display size. The layout is saved only after the user changed
// it (never the default over a saved one). The application may keep each panel's options in
// the same file (set_panel_options / panel_options): key=value pairs the dock stores, checks
// when read and saves with the layout, without knowing what they mean.
#pragma once

#include <functional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "ui/context.h"

namespace ui {

enum class DockAxis : int { X = 0, Y = 1 };
enum class DropSide : int { Center = 0, Left, Right, Top, Bottom, Count };

struct DockNode {
  int parent = -1;
  int child[2] = {-1, -1};
  DockAxis axis = DockAxis::X;
  float ratio = 0.5f;             // child 0's share of the split, in (0, 1)
  std::vector<std::string> tabs;  // a leaf's panels, in tab order
  int selected = 0;
  Rect rect;                      // this frame's rectangle (begin)
  bool is_leaf() const { return child[0] < 0; }
};

// A panel's options: key=value pairs in the order the application gives them. A key is 1 to 64
// characters of [A-Za-z0-9_.-]; a value at most 1024 characters, none a tab, CR or LF.
using DockOptions = std::vector<std::pair<std::string, std::string>>;

struct DockPanel {
  std::string name;   // the panel's title, also its window title and its key in the file
  bool open = true;
  Rect floating;      // where it floats when undocked (display pixels)
  std::string home;   // a panel it last shared a leaf with: where reopening docks it
  bool closed_floating = false;  // closed while floating: reopens floating
  std::uint64_t last_frame = 0;  // the frame begin_panel last saw it
};

class DockSpace {
 public:
  DockSpace();

  // --- the tree, edited by code (the default layout, tests) and by the mouse ---
  const std::vector<DockNode>& nodes() const { return nodes_; }
  const std::vector<DockPanel>& panels() const { return panels_; }
  // Empties the tree (one empty root leaf); panels stay registered, all floating.
  void clear();
  // Splits leaf `node`: its tabs move to one new child, an empty leaf is the other (on `side`
  // of it, taking `share` of the node). Returns the new empty leaf (or -1 for a bad node).
  int split(int node, DropSide side, float share = 0.5f);
  // Docks `panel` (registering it when new) as a tab of leaf `node`, selected. Undocks it from
  // wherever it was first.
  void dock(std::string_view panel, int node);
  // Docks `panel` on `side` of leaf `node` (Center: as a tab). What a drop does.
  void dock_at(std::string_view panel, int node, DropSide side);
  // Makes `panel` float at `rect`.
  void undock(std::string_view panel, const Rect& rect);
  void set_open(std::string_view panel, bool open);
  // Brings a docked panel's tab to the front of its leaf; false when it is not docked.
  bool select(std::string_view panel);
  bool is_open(std::string_view panel) const;
  // The leaf holding `panel`, or -1 when it floats (or is unknown).
  int leaf_of(std::string_view panel) const;
  DockPanel* find_panel(std::string_view panel);
  const DockPanel* find_panel(std::string_view panel) const;
  // A stable, readable form of the tree for tests and the debugger: "X0.50(A,B|C*)" — split
  // axis and ratio, leaves as tab lists with the selected tab starred.
  std::string describe() const;
  // Where everything is this frame, one record a line, for scripted input driving a real
  // window (tests/ui_demo_mouse.py): "tree <describe()>", then "leaf <i> x0 y0 x1 y1",
  // "target <leaf> <side 0-4> x0 y0 x1 y1", "splitter <node> x0 y0 x1 y1",
  // "tab <x0> <y0> <x1> <y1> <close x0 y0 x1 y1> <panel>" and, for each open floating panel,
  // "float <title x0 y0 x1 y1> <panel>". Coordinates are framebuffer pixels.
  std::string describe_geometry(const Context& ctx) const;

  // --- per frame ---
  void begin(Context& ctx, const Rect& area);
  bool begin_panel(Context& ctx, std::string_view panel);
  void end_panel(Context& ctx);
  void end(Context& ctx);
  // Checkboxes for every panel (open/closed) and "Reset layout": put it inside a menu.
  void panels_menu(Context& ctx);

  // Where things were drawn this frame (for tests and scripted input).
  Rect tab_rect(std::string_view panel) const;
  Rect tab_close_rect(std::string_view panel) const;
  Rect splitter_rect(int node) const;  // the gap between a split node's children
  Rect drop_target_rect(int node, DropSide side) const;
  // The area a panel dropped on `side` of `node` would take.
  Rect drop_preview_rect(int node, DropSide side) const;
  bool dragging() const { return !drag_panel_.empty(); }
  const std::string& dragged_panel() const { return drag_panel_; }

  // --- the application's per-panel options, saved with the layout ---
  // The options last set for `panel` or read from the layout file (empty when none).
  const DockOptions& panel_options(std::string_view panel) const;
  // Replaces `panel`'s options. When they differ from those held and `user_change` is set, the
  // layout counts as changed (autosaved like a moved splitter); `user_change` false records a
  // baseline (the options a program starts with) without saving. Returns false, changing
  // nothing, for a key or value the file could not hold (valid_option_key / _value).
  bool set_panel_options(std::string_view panel, DockOptions options, bool user_change = true);
  static bool valid_option_key(std::string_view key);
  static bool valid_option_value(std::string_view value);

  // --- persistence ---
  std::string serialize() const;
  // Replaces the tree and panels from `text`; on failure changes nothing and puts one line in
  // *error ("line 3: ...").
  bool deserialize(std::string_view text, std::string* error);
  // Writes serialize() to `path` atomically (a temporary file renamed over it; the folder is
  // created). Clears the changed flag on success.
  bool save_to(const std::string& path, std::string* error);
  bool load_from(const std::string& path, std::string* error);
  // $XDG_CONFIG_HOME/silclip/<file>, else $HOME/.config/silclip/<file>; "" when neither is set.
  static std::string config_path(std::string_view file = "ui-layout.txt");
  // Whether `path`'s first record (after blank and '#' lines) is the layout header: a file that
  // is not may be anything the user named by mistake and is never overwritten.
  static bool is_layout_file(const std::string& path);
  // The application's layout file: loaded unless `reset` (a damaged layout file: a note on
  // stderr, the default layout, the file replaced at the next change), then autosaved there.
  // A file that exists and is not a layout file is left alone: the default layout, a note, no
  // autosave (unless `reset`, the user's explicit request to replace it). `program` prefixes
  // the notes.
  void use_layout_file(const std::string& path, bool reset, const char* program);

  // The layout built in code for a first run and for "Reset layout".
  std::function<void(DockSpace&)> default_layout;
  // The user changed the layout since it was loaded or saved (code edits do not count).
  bool changed() const { return changed_; }
  // When set, end() saves here once the layout changed and the mouse is up (no file is
  // written while nothing changed: a saved layout is never replaced by the default).
  std::string autosave_path;
  std::string last_error;  // the last failed autosave

 private:
  int new_node();
  void normalize();              // restores the invariants (collapses empty leaves, compacts)
  void remove_from_tree(const std::string& panel);  // takes it out of its leaf (not normalized)
  void layout(int node, const Rect& r);
  DockPanel& panel_entry(std::string_view name);
  int leaf_at(Vec2 p) const;
  void draw_drop_overlay(Context& ctx);
  float gap() const { return gap_; }

  std::vector<DockNode> nodes_;
  std::vector<DockPanel> panels_;
  std::vector<std::pair<std::string, DockOptions>> options_;  // per panel name (dock_layout_file.cpp)
  Rect area_;
  float gap_ = 4.0f;          // splitter width, framebuffer pixels (content-scaled in begin)
  float tab_height_ = 20.0f;
  bool changed_ = false;

  // A drag in progress: the panel, the mouse's offset from its window's top-left, and where a
  // tab press started (to tell a reorder from a drag-out).
  std::string drag_panel_;
  Vec2 drag_offset_;
  Vec2 drag_press_pos_;
  bool drag_moved_ = false;  // a drop needs a drag: a click on a floating title docks nothing
  std::string tab_press_panel_;
  Vec2 tab_press_pos_;
  Vec2 tab_press_offset_;  // mouse − tab's top-left at the press
  int hover_leaf_ = -1;
  DropSide hover_side_ = DropSide::Count;
  int splitter_active_ = -1;

  struct TabPlace {
    std::string panel;
    Rect rect, close;
  };
  std::vector<TabPlace> tabs_;  // this frame's tabs
  std::vector<std::string> pending_close_;  // × clicked this frame, applied in end()
  std::string current_panel_;   // between begin_panel and end_panel
  bool current_began_ = false;
};

}  // namespace ui
